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
cleanup() { kill "$(cat "$work/pid")" "${client_pids[@]}" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
client_pids=()
start
base="http://127.0.0.1:$port"
curl -sf "$base/v1/aircraft/milstol-1973-sample" | sed 's/"name":"[^"]*"/"name":"restart test copy"/' >"$work/aircraft.json"

client() {  # $1: client number; prints "ok resent failed"
  local ok=0 resent=0 failed=0 id="" code
  for i in $(seq 1 "$per_client"); do
    local done=0
    for attempt in 1 2 3 4 5 6 7 8 9 10; do
      if [ -z "$id" ]; then
        id=$(curl -s -m 5 -X POST "$base/v1/aircraft" -H 'Content-Type: application/json' --data-binary @"$work/aircraft.json" | sed -n 's/.*"id":"\([0-9a-f]*\)".*/\1/p') || true
        [ -n "$id" ] || { sleep 0.1; continue; }
      fi
      code=$(curl -s -m 5 -o /dev/null -w '%{http_code}' -X POST "$base/v1/aircraft/$id/takeoff" -H 'Content-Type: application/json' \
        -d "{\"conditions\":{\"weight_lb\":$((120000 + 100 * i + $1))},\"rules\":{\"vmcg_kt\":65,\"vmca_kt\":85}}") || code=000
      case "$code" in
        200) ok=$((ok + 1)); done=1; echo >>"$work/progress$1"; break ;;
        404) id=""; resent=$((resent + 1)) ;;      # the new process does not know it: resend
        000) sleep 0.1 ;;                          # refused while the server is down
        *) sleep 0.1 ;;
      esac
    done
    [ $done -eq 1 ] || failed=$((failed + 1))
  done
  echo "$ok $resent $failed"
}
per_client=100
client_pids=()
for c in 1 2 3 4; do client $c >"$work/client$c" & client_pids+=($!); done
# Kill once a tenth of the requests are answered, not after a fixed sleep: on
# a fast machine the clients could otherwise be done before the kill.
until [ "$(cat "$work"/progress* 2>/dev/null | wc -l)" -ge $((4 * per_client / 10)) ]; do sleep 0.02; done
kill -9 "$(cat "$work/pid")"
echo "killed the server mid-load"
sleep 0.5
start
echo "restarted it on port $port"
# Wait for the clients by their pids: a bare `wait` would also wait for the
# restarted server, which never exits on its own.
for pid in "${client_pids[@]}"; do wait "$pid"; done
read -r ok resent failed < <(cat "$work"/client* | awk '{o+=$1; r+=$2; f+=$3} END {print o, r, f}')
echo "requests answered $ok of $((4 * per_client)), definitions resent $resent, failed $failed"
[ "$failed" -eq 0 ] && [ "$ok" -eq $((4 * per_client)) ] && [ "$resent" -gt 0 ]
