#!/usr/bin/env bash
# The side-by-side figures of docs/performance.md, each a ratio against its
# baseline measured in the same run, printed as one table:
#   - the deck path's marginal cost per case (through the service, Google
#     Benchmark; through the CLI, whole processes) against the solver alone on
#     the same 100 cases (a warm loop; for the CLI also a whole process that
#     only solves them), and against SampleTakeoff;
#   - a compressed answer (gzip, br) against the plain one, small and large,
#     each request a new case so that nothing comes from a cache;
#   - a cached takeoff against an uncached one (wrk, closed loop), then the
#     open-loop latency (milstol-open-loop) at 50 % and 80 % of the uncached
#     capacity just measured.
#   bench/compare.sh [BUILD_DIR]   REPS=5 RUNS=21 DURATION=10s SECONDS_OPEN=10
# Needs wrk, curl and jq (.ci/setup --load). Takes about 2 minutes.
set -euo pipefail
trap 'echo "compare.sh: failed at line $LINENO" >&2' ERR
cd "$(dirname "$0")/.."
build=${1:-build}
reps=${REPS:-5}
runs=${RUNS:-21}
duration=${DURATION:-10s}
open_seconds=${SECONDS_OPEN:-10}
for tool in wrk curl jq; do
  command -v "$tool" >/dev/null || { echo "compare.sh: $tool is missing (.ci/setup --load)" >&2; exit 1; }
done

work=$(mktemp -d)
server_pid=
stop_server() {
  if [[ -n $server_pid ]]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  server_pid=
}
trap 'stop_server; rm -rf "$work"' EXIT

rows=()
row() {  # comparison, figure, baseline, ratio (bold when there is one), target
  local ratio=${4:+**$4**}
  rows+=("$(printf '| %s | %s | %s | %s | %s |' "$1" "$2" "$3" "$ratio" "$5")")
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }

echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) at the start" >&2

# 1. The deck path through the service against the solver (CPU time, medians).
"$build/bench/milstol_bench" --benchmark_filter='^(SampleTakeoff|DeckThroughTheService/(1|100)|DeckCasesSolvedAlone)$' \
  --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
  --benchmark_format=json >"$work/bench.json" 2>/dev/null
median_us() {  # the median CPU time of a benchmark, in microseconds
  jq -r --arg n "$1" '[.benchmarks[] | select(.run_name == $n and (.aggregate_name == "median" or .run_type == "iteration"))]
    | last | .cpu_time * (if .time_unit == "ms" then 1000 elif .time_unit == "ns" then 0.001 else 1 end)' "$work/bench.json"
}
sample_us=$(median_us SampleTakeoff)
alone_us=$(awk -v t="$(median_us DeckCasesSolvedAlone)" 'BEGIN { print t / 100 }')
deck1_us=$(median_us DeckThroughTheService/1)
deck100_us=$(median_us DeckThroughTheService/100)
service_case_us=$(awk -v a="$deck100_us" -v b="$deck1_us" 'BEGIN { print (a - b) / 99 }')
row "deck through the service, marginal per case / the same cases solved alone" \
  "$(printf '%.1f us' "$service_case_us")" "$(printf '%.1f us' "$alone_us")" "$(ratio "$service_case_us" "$alone_us")" "<= 1.15"
row "the same, against SampleTakeoff" \
  "$(printf '%.1f us' "$service_case_us")" "$(printf '%.1f us' "$sample_us")" "$(ratio "$service_case_us" "$sample_us")" ""

# 2. The deck path through the CLI (whole processes, wall time, the 1- and
# 100-case decks in turn): the marginal cost per case, against the warm
# loop above and against a whole process that only solves the same cases
# (milstol-deck-solve-only: the same deck reader and core, no JSON), timed
# the same way in the same loop.
wall_us() {
  local start=$EPOCHREALTIME
  "$@" >/dev/null
  awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.0f\n", (b - a) * 1e6 }'
}
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
: >"$work/cli1"; : >"$work/cli100"; : >"$work/solve1"; : >"$work/solve100"
for _ in $(seq "$runs"); do
  wall_us "$build/cli/milstol" deck bench/decks/takeoff-1-case.txt --json >>"$work/cli1"
  wall_us "$build/cli/milstol" deck bench/decks/takeoff-100-cases.txt --json >>"$work/cli100"
  wall_us "$build/bench/milstol-deck-solve-only" bench/decks/takeoff-1-case.txt >>"$work/solve1"
  wall_us "$build/bench/milstol-deck-solve-only" bench/decks/takeoff-100-cases.txt >>"$work/solve100"
done
marginal_us() { awk -v a="$(median <"$1")" -v b="$(median <"$2")" 'BEGIN { print (a - b) / 99 }'; }
cli_case_us=$(marginal_us "$work/cli100" "$work/cli1")
solve_case_us=$(marginal_us "$work/solve100" "$work/solve1")
row "milstol deck --json, marginal per case / the same cases solved by a process alone" \
  "$(printf '%.1f us' "$cli_case_us")" "$(printf '%.1f us' "$solve_case_us")" "$(ratio "$cli_case_us" "$solve_case_us")" "<= 1.15"
row "the same, against the cases solved alone in the warm loop" \
  "$(printf '%.1f us' "$cli_case_us")" "$(printf '%.1f us' "$alone_us")" "$(ratio "$cli_case_us" "$alone_us")" ""

# The server, on loopback, with the request log on at info (the default).
start_server() {
  "$build/server/milstol-server" --port 0 --host 127.0.0.1 --log-level info >"$work/server.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do grep -q '"event":"listening"' "$work/server.log" && break; sleep 0.05; done
  port=$(grep -o '"port":[0-9]*' "$work/server.log" | head -1 | cut -d: -f2)
}
takeoff_body() {  # weight, vmcg, history (none when empty)
  local options=""
  [[ -n $3 ]] && options=",\"options\":{\"history\":\"$3\"}"
  printf '{"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":%s,"runway_altitude_ft":2500,"atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":%s,"vmca_kt":85}%s}' \
    "$1" "$2" "$options"
}
request_s() {  # encoding, body: the time to the last byte, as curl counts it
  local out
  out=$(curl -s -o /dev/null -w '%{http_code} %{time_total}' -H "Accept-Encoding: $1" -H 'Content-Type: application/json' \
    -d "$2" "http://127.0.0.1:$port/v1/takeoff")
  [[ ${out%% *} == 200 ]] || { echo "compare.sh: the server answered ${out%% *}" >&2; exit 1; }
  echo "${out#* }"
}

# 3. Compressed against plain, each request a new weight (solved, then
# compressed: neither cache has it), the three encodings in turn.
start_server
compare_encodings() {  # label, vmcg, history, first weight, requests
  local label=$1 vmcg=$2 history=$3 weight=$4 n=$5
  : >"$work/identity"; : >"$work/gzip"; : >"$work/br"
  for i in $(seq "$n"); do
    for enc in identity gzip br; do
      weight=$(awk -v w="$weight" 'BEGIN { printf "%.3f", w + 0.125 }')
      request_s "$enc" "$(takeoff_body "$weight" "$vmcg" "$history")" >>"$work/$enc"
    done
  done
  local plain gz br
  plain=$(median <"$work/identity"); gz=$(median <"$work/gzip"); br=$(median <"$work/br")
  local bytes
  bytes=$(curl -s -o /dev/null -w '%{size_download}' -H 'Content-Type: application/json' \
    -d "$(takeoff_body "$weight" "$vmcg" "$history")" "http://127.0.0.1:$port/v1/takeoff")
  row "uncached $label ($bytes bytes), gzip / plain" "$(printf '%.2f ms' "$(awk -v s="$gz" 'BEGIN { print s * 1000 }')")" \
    "$(printf '%.2f ms' "$(awk -v s="$plain" 'BEGIN { print s * 1000 }')")" "$(ratio "$gz" "$plain")" "<= 1.10"
  row "uncached $label ($bytes bytes), br / plain" "$(printf '%.2f ms' "$(awk -v s="$br" 'BEGIN { print s * 1000 }')")" \
    "$(printf '%.2f ms' "$(awk -v s="$plain" 'BEGIN { print s * 1000 }')")" "$(ratio "$br" "$plain")" "<= 1.10"
  last_br_s=$br
}
compare_encodings "takeoff" 65 "" 120000 "$runs"
compare_encodings "takeoff with full history" 65 all 125000 "$runs"
compare_encodings "takeoff at VMCG 200 kt with full history" 200 all 130000 5
row "the VMCG 200 kt case with br, time to the last byte" "$(printf '%.3f s' "$last_br_s")" "" "" "< 0.5 s"
stop_server

# 4. Cached against uncached (wrk, 64 connections, 2 threads, closed loop),
# then the open-loop latency at 50 % and 80 % of the uncached capacity.
takeoff_body 135000 65 "" >"$work/takeoff.json"
wrk_rps() { wrk -t2 -c64 -d"$duration" "$@" | awk '/Requests\/sec/ { printf "%.0f\n", $2 }'; }
start_server
cached=$(BODY="$work/takeoff.json" TARGET=/v1/takeoff wrk_rps -s bench/wrk/post.lua "http://127.0.0.1:$port")
uncached=$(OFFSET=$RANDOM wrk_rps -s bench/wrk/distinct_takeoffs.lua "http://127.0.0.1:$port")
stop_server
row "cached / uncached takeoff, req/s (wrk, 64 connections)" "$cached" "$uncached" "$(ratio "$cached" "$uncached")" \
  "cached >= 25,000"
for share in 50 80; do
  rate=$(awk -v u="$uncached" -v s="$share" 'BEGIN { printf "%.0f", u * s / 100 }')
  start_server  # a fresh result cache: every request is solved
  out=$("$build/bench/milstol-open-loop" --port "$port" --rate "$rate" --seconds "$open_seconds" --connections 64 \
    --body "$work/takeoff.json" --distinct)
  stop_server
  p99=$(grep -o 'p99 [0-9.]* ms' <<<"$out" | awk '{ print $2 }')
  p50=$(grep -o 'p50 [0-9.]* ms' <<<"$out" | awk '{ print $2 }')
  row "uncached open loop at ${share} % of capacity ($rate req/s), p99 / p50" "$p99 ms" "$p50 ms" "$(ratio "$p99" "$p50")" \
    "$([[ $share == 80 ]] && echo 'p99 <= 10 ms' || echo '')"
done

echo "| Comparison | Figure | Baseline (same run) | Ratio | Target |"
echo "|---|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
echo "machine: load average $(cut -d' ' -f1-3 /proc/loadavg) at the end" >&2
