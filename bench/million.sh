#!/usr/bin/env bash
# Peak RSS after a million distinct takeoff requests (every one a cache miss
# until the result cache is full, then every one an eviction).
#   bench/million.sh [SERVER_BINARY]   REQUESTS=1000000 CACHE_MIB=64
set -euo pipefail
cd "$(dirname "$0")/.."
server=${1:-build/server/milstol-server}
requests=${REQUESTS:-1000000}
cache_mib=${CACHE_MIB:-64}
port=$(( 20000 + RANDOM % 20000 ))
work=$(mktemp -d)
"$server" --port "$port" --host 127.0.0.1 --log-level warn --result-cache-bytes $((cache_mib << 20)) >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.05; done
echo "idle RSS $(awk '/VmRSS/ {print $2}' /proc/$pid/status) KiB"
start=$(date +%s)
done_requests=0
while [ "$done_requests" -lt "$requests" ]; do
  out=$(OFFSET=$(( done_requests / 100 + 1 )) wrk -t2 -c64 -d20s -s bench/wrk/distinct_takeoffs.lua "http://127.0.0.1:$port")
  n=$(awk '/requests in/ {print $1}' <<<"$out")
  done_requests=$(( done_requests + n ))
  echo "$done_requests requests, RSS $(awk '/VmRSS/ {print $2}' /proc/$pid/status) KiB"
done
echo "after $done_requests requests in $(( $(date +%s) - start )) s: RSS $(awk '/VmRSS/ {print $2}' /proc/$pid/status) KiB, peak $(awk '/VmHWM/ {print $2}' /proc/$pid/status) KiB (cache limit ${cache_mib} MiB)"
curl -s "http://127.0.0.1:$port/metrics" | grep -E "^milstol_result_cache_(entries|bytes|evictions_total)"
