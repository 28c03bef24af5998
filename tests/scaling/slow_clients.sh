#!/usr/bin/env bash
# Slow clients behind the nginx front: one milstol-server, nginx started from
# deploy/k8s/nginx-front.conf on loopback (only its listen port, the server's
# port and its /tmp paths differ), 200 clients dripping their requests into
# nginx while a fast client times /healthz and a takeoff through it.
#
#   tests/scaling/slow_clients.sh path/to/milstol-server path/to/milstol-slow-clients
#
# Fails when a fast request fails or takes longer than 100 ms (/healthz) or
# 250 ms (the sample takeoff). About 25 s.
set -euo pipefail
server=${1:?usage: tests/scaling/slow_clients.sh SERVER SLOW_CLIENTS}
tool=${2:?usage: tests/scaling/slow_clients.sh SERVER SLOW_CLIENTS}
root=$(cd "$(dirname "$0")/../.." && pwd)
nginx_bin=$(command -v nginx || echo /usr/sbin/nginx)
[ -x "$nginx_bin" ] || { echo "slow clients: nginx is not installed (.ci/scaling installs it)" >&2; exit 2; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/milstol-slow.XXXXXX")
pids=()
cleanup() {
  local rc=$?
  { for p in "${pids[@]}"; do kill -KILL "$p" || true; done; wait || true; } 2>/dev/null
  [ "$rc" -eq 0 ] && rm -rf "$tmp" || echo "slow clients: logs kept in $tmp"
}
trap cleanup EXIT
say() { echo "slow clients: $*"; }
fail() { echo "slow clients: FAILED: $*" >&2; exit 1; }
# shellcheck source=tests/scaling/common.sh
. "$root/tests/scaling/common.sh"

"$server" --host 127.0.0.1 --port 0 >"$tmp/server.log" 2>&1 &
pids+=($!)
server_port=
for _ in $(seq 100); do
  server_port=$(grep -o '"event":"listening".*' "$tmp/server.log" | grep -o '"port":[0-9]*' | cut -d: -f2 || true)
  [ -n "$server_port" ] && break
  sleep 0.05
done
[ -n "$server_port" ] || fail "the server did not start"

front_port=$(free_port) || fail "no free port"
mkdir -p "$tmp/nginx"
sed -e "s|listen 8080;|listen 127.0.0.1:$front_port;|" \
    -e "s|server 127.0.0.1:8081;|server 127.0.0.1:$server_port;|" \
    -e "s|/tmp/|$tmp/nginx/|g" \
    -e "s|access_log /dev/stdout;|access_log $tmp/nginx/access.log;|" \
    "$root/deploy/k8s/nginx-front.conf" >"$tmp/nginx/nginx.conf"
grep -q "listen 127.0.0.1:$front_port;" "$tmp/nginx/nginx.conf" || fail "deploy/k8s/nginx-front.conf has no 'listen 8080;'"
grep -q "server 127.0.0.1:$server_port;" "$tmp/nginx/nginx.conf" || fail "deploy/k8s/nginx-front.conf has no 'server 127.0.0.1:8081;'"
"$nginx_bin" -t -q -p "$tmp/nginx" -c "$tmp/nginx/nginx.conf" -e "$tmp/nginx/error.log" || fail "nginx -t"
"$nginx_bin" -p "$tmp/nginx" -c "$tmp/nginx/nginx.conf" -e "$tmp/nginx/error.log" -g 'daemon off;' \
  >"$tmp/nginx/stdout.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do
  curl -fsS -o /dev/null --max-time 1 "http://127.0.0.1:$front_port/nginx-health" 2>/dev/null && break
  sleep 0.05
done
say "server 127.0.0.1:$server_port behind nginx 127.0.0.1:$front_port"

# The slow clients come from another loopback address than the fast one, as
# one attacker would: nginx holds 64 of them (limit_conn) and turns the rest away.
"$tool" --port "$front_port" --slow 200 --slow-from 127.0.0.2 --seconds 12 --drip-ms 1000 --path /healthz --max-ms 100 \
  || fail "/healthz through the front"
"$tool" --port "$front_port" --slow 200 --slow-from 127.0.0.2 --seconds 8 --drip-ms 500 --path /v1/takeoff \
  --post "$root/tests/data/sample-takeoff.json" --max-ms 250 || fail "a takeoff through the front"
say "passed"
