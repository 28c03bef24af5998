#!/usr/bin/env bash
# A bounded wrk soak on loopback: mixed valid and invalid, cached and not.
# Fails on any 5xx, any socket error, or RSS growth past (cache limits +
# 64 MiB) or by more than 10% over the second half of the run.
#   tests/load/soak.sh [SERVER_BINARY]   SOAK_SECONDS=600 (CI uses 60)
set -euo pipefail
cd "$(dirname "$0")/../.."
server=${1:-build/server/milstol-server}
seconds=${SOAK_SECONDS:-600}
cache_mib=${CACHE_MIB:-8}
command -v wrk >/dev/null || { echo "soak.sh: wrk is missing (apt-get install wrk)" >&2; exit 1; }
work=$(mktemp -d)
port=$(( 20000 + RANDOM % 20000 ))
"$server" --port "$port" --host 127.0.0.1 --threads 96 --log-level warn \
  --result-cache-bytes $((cache_mib << 20)) --aircraft-cache-bytes $((8 << 20)) >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.05; done

rss() { awk '/VmRSS/ {print $2}' /proc/$pid/status; }
samples="$work/rss"
( while kill -0 $pid 2>/dev/null; do echo "$(date +%s) $(rss)" >>"$samples"; sleep 5; done ) &
sampler=$!
wrk -t2 -c32 -d"${seconds}s" --timeout 5s -s tests/load/mixed.lua "http://127.0.0.1:$port" | tee "$work/wrk"
kill $sampler 2>/dev/null || true

answers=$(grep '^answers:' "$work/wrk")
server_errors=$(sed -E 's/.*server_errors=([0-9]+).*/\1/' <<<"$answers")
socket_errors=$(sed -E 's/.*socket_errors=([0-9]+).*/\1/' <<<"$answers")
count=$(wc -l <"$samples")
half=$(( count / 2 > 0 ? count / 2 : 1 ))
mid=$(sed -n "${half}p" "$samples" | cut -d' ' -f2)
last=$(tail -1 "$samples" | cut -d' ' -f2)
peak=$(awk '/VmHWM/ {print $2}' /proc/$pid/status)
limit=$(( (cache_mib + 8 + 64) * 1024 ))
echo "rss KiB: mid-run $mid, end $last, peak $peak (limit $limit); samples $count"
status=0
[ "$server_errors" -eq 0 ] || { echo "soak: $server_errors 5xx answers" >&2; status=1; }
[ "$socket_errors" -eq 0 ] || { echo "soak: $socket_errors socket errors" >&2; status=1; }
[ "$peak" -le "$limit" ] || { echo "soak: peak RSS $peak KiB above $limit KiB" >&2; status=1; }
[ "$last" -le $(( mid + mid / 10 )) ] || { echo "soak: RSS grew from $mid to $last KiB in the second half" >&2; status=1; }
exit $status
