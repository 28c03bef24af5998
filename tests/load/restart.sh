#!/usr/bin/env bash
# Kills the server (SIGKILL) in the middle of a load and starts it again on
# the same port: clients that keep going see refused connections, then 404s
# for the ids the new process never saw; they resend the definition and every
# request is finally answered. The service keeps no state a client cannot resend.
#   tests/load/restart.sh [SERVER_BINARY]
set -euo pipefail
cd "$(dirname "$0")/../.."
server=${1:-build/server/milstol-server}
work=$(mktemp -d)
port=$(( 20000 + RANDOM % 20000 ))
start() { "$server" --port "$port" --host 127.0.0.1 >>"$work/log" 2>&1 & echo $! >"$work/pid"; for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && return; sleep 0.05; done; }
cleanup() { kill "$(cat "$work/pid")" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
start
base="http://127.0.0.1:$port"
curl -sf "$base/v1/aircraft/milstol-1973-sample" | sed 's/"name":"[^"]*"/"name":"restart test copy"/' >"$work/aircraft.json"

client() {  # $1: client number; prints "ok resent failed"
  local ok=0 resent=0 failed=0 id="" code
  for i in $(seq 1 40); do
    local done=0
    for attempt in 1 2 3 4 5 6 7 8 9 10; do
      if [ -z "$id" ]; then
        id=$(curl -s -m 5 -X POST "$base/v1/aircraft" -H 'Content-Type: application/json' --data-binary @"$work/aircraft.json" | sed -n 's/.*"id":"\([0-9a-f]*\)".*/\1/p') || true
        [ -n "$id" ] || { sleep 0.1; continue; }
      fi
      code=$(curl -s -m 5 -o /dev/null -w '%{http_code}' -X POST "$base/v1/aircraft/$id/takeoff" -H 'Content-Type: application/json' \
        -d "{\"conditions\":{\"weight_lb\":$((120000 + 100 * i + $1))},\"rules\":{\"vmcg_kt\":65,\"vmca_kt\":85}}") || code=000
      case "$code" in
        200) ok=$((ok + 1)); done=1; break ;;
        404) id=""; resent=$((resent + 1)) ;;      # the new process does not know it: resend
        000) sleep 0.1 ;;                          # refused while the server is down
        *) sleep 0.1 ;;
      esac
    done
    [ $done -eq 1 ] || failed=$((failed + 1))
  done
  echo "$ok $resent $failed"
}
for c in 1 2 3 4; do client $c >"$work/client$c" & done
sleep 1
kill -9 "$(cat "$work/pid")"
echo "killed the server mid-load"
sleep 0.5
start
echo "restarted it on port $port"
wait $(jobs -p | grep -v "^$(cat "$work/pid")$") 2>/dev/null || true
for c in 1 2 3 4; do while [ ! -s "$work/client$c" ]; do sleep 0.1; done; done
read -r ok resent failed < <(cat "$work"/client* | awk '{o+=$1; r+=$2; f+=$3} END {print o, r, f}')
echo "requests answered $ok of 160, definitions resent $resent, failed $failed"
[ "$failed" -eq 0 ] && [ "$ok" -eq 160 ] && [ "$resent" -gt 0 ]
