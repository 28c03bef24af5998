#!/usr/bin/env bash
# Drives the real server with wrk on loopback and prints requests/s, latency
# percentiles, errors and the server's peak RSS for each scenario.
#   bench/load.sh [SERVER_BINARY] ; DURATION=30s CONNECTIONS=64 THREADS=2
set -euo pipefail
cd "$(dirname "$0")/.."
server=${1:-build/server/milstol-server}
duration=${DURATION:-30s}
connections=${CONNECTIONS:-64}
threads=${THREADS:-2}
command -v wrk >/dev/null || { echo "load.sh: wrk is missing (apt-get install wrk)" >&2; exit 1; }

work=$(mktemp -d)
log="$work/server.log"
"$server" --port 0 --host 127.0.0.1 >"$log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do grep -q '"event":"listening"' "$log" && break; sleep 0.05; done
port=$(grep -o '"port":[0-9]*' "$log" | head -1 | cut -d: -f2)
base="http://127.0.0.1:$port"

cat >"$work/takeoff.json" <<'JSON'
{"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000,"runway_altitude_ft":2500,"atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}}
JSON
cat >"$work/landing.json" <<'JSON'
{"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000,"runway_altitude_ft":2500,"atmosphere":{"day":"hot"}},"rules":{"flap_deg":50,"max_sink_rate_fps":12}}
JSON
python_free_matrix() {
  local w="" h=""
  for i in $(seq 0 9); do w+="${w:+,}$((110000 + 4000 * i))"; h+="${h:+,}$((800 * i))"; done
  echo "{\"aircraft_id\":\"milstol-1973-sample\",\"weights_lb\":[$w],\"runway_altitudes_ft\":[$h],\"atmospheres\":[{\"day\":\"hot\"}],\"takeoff_rules\":{\"vmcg_kt\":65,\"vmca_kt\":85},\"landing_rules\":{\"flap_deg\":50,\"max_sink_rate_fps\":12}}"
}
python_free_matrix >"$work/matrix.json"

rss_kib() { awk '/VmHWM/ {print $2}' /proc/$pid/status; }
printf "%-22s %10s %9s %9s %9s %8s\n" scenario "req/s" "p50" "p99" "errors" "peakRSS"
echo "idle RSS: $(awk '/VmRSS/ {print $2}' /proc/$pid/status) KiB"
run() {
  local name=$1; shift
  local out
  out=$(wrk --latency -t"$threads" -c"$connections" -d"$duration" "$@")
  local rps p50 p99 non2xx socket
  rps=$(awk '/Requests\/sec/ {print $2}' <<<"$out")
  p50=$(awk '$1 == "50%" {print $2}' <<<"$out")
  p99=$(awk '$1 == "99%" {print $2}' <<<"$out")
  non2xx=$(awk '/Non-2xx/ {print $5}' <<<"$out"); non2xx=${non2xx:-0}
  socket=$(awk '/Socket errors/ {gsub(",", ""); print $4 + $6 + $8 + $10}' <<<"$out"); socket=${socket:-0}
  printf "%-22s %10s %9s %9s %9s %7sK\n" "$name" "$rps" "$p50" "$p99" "$((non2xx + socket))" "$(rss_kib)"
}
BODY="$work/takeoff.json" TARGET=/v1/takeoff run "cached takeoff" -s bench/wrk/post.lua "$base"
run "uncached takeoff" -s bench/wrk/distinct_takeoffs.lua "$base"
BODY="$work/landing.json" TARGET=/v1/landing run "landing (cached)" -s bench/wrk/post.lua "$base"
BODY="$work/matrix.json" TARGET=/v1/performance/matrix run "100-point matrix" -s bench/wrk/post.lua "$base"
run "healthz" "$base/healthz"
echo "peak RSS after all scenarios: $(rss_kib) KiB"
