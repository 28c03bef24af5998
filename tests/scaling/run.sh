#!/usr/bin/env bash
# Scale-out test on loopback: two milstol-server replicas behind nginx, with
# the upstream logic of docker/nginx.conf (consistent hashing on the aircraft
# id in the path, passive health, proxy_next_upstream).
#
#   tests/scaling/run.sh path/to/milstol-server
#
# Clients (bash + curl, in parallel) post aircraft definitions, then send
# takeoffs by id through nginx. The test checks that
#   - requests without an id in the path are spread over both replicas;
#   - all requests for one id are answered by one replica;
#   - after one replica is killed (SIGKILL, mid-run) every request still gets
#     an answer: the ids of the dead replica move to the live one, which
#     answers 404 for the ids it does not hold; the client then posts the
#     definition again (with the X-Aircraft-Id hint, so it lands where the id
#     hashes to) and retries;
#   - the ids of the live replica did not move;
#   - no request finally failed.
# Prints a summary; exits non-zero on any failure. Bounded: about 10 s, at
# most 60 s. Environment: SCALING_CLIENTS (4), SCALING_AIRCRAFT_PER_CLIENT (2),
# SCALING_ROUNDS (25), SCALING_KEEP=1 keeps the temp folder, SCALING_NGINX_CONF
# another nginx.conf to generate from (docker/nginx.conf).
set -euo pipefail

server=${1:?usage: tests/scaling/run.sh path/to/milstol-server}
[ -x "$server" ] || { echo "scaling: $server is not an executable" >&2; exit 2; }
server=$(cd "$(dirname "$server")" && pwd)/$(basename "$server")
root=$(cd "$(dirname "$0")/../.." && pwd)
conf_src=${SCALING_NGINX_CONF:-$root/docker/nginx.conf}
nginx_bin=$(command -v nginx || echo /usr/sbin/nginx)
[ -x "$nginx_bin" ] || { echo "scaling: nginx is not installed (.ci/scaling installs it)" >&2; exit 2; }

clients=${SCALING_CLIENTS:-4}
per_client=${SCALING_AIRCRAFT_PER_CLIENT:-2}
rounds=${SCALING_ROUNDS:-25}
limit_s=60
started=$EPOCHREALTIME
tmp=$(mktemp -d "${TMPDIR:-/tmp}/milstol-scaling.XXXXXX")
mkdir -p "$tmp/nginx/logs" "$tmp/nginx/temp" "$tmp/clients" "$tmp/defs"

pids=()          # every process started here, stopped by id at the end
r1_pid='' r2_pid='' r1_port='' r2_port='' nginx_pid=''
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ "${SCALING_KEEP:-0}" = 1 ] || [ "$rc" -ne 0 ]; then
    echo "scaling: logs kept in $tmp"
  else
    rm -rf "$tmp"
  fi
}
trap cleanup EXIT
say() { echo "scaling: $*"; }
fail() { echo "scaling: FAILED: $*" >&2; exit 1; }
elapsed() { awk -v a="$started" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; }
over_time() { awk -v a="$started" -v b="$EPOCHREALTIME" -v l="$1" 'BEGIN { exit !(b - a > l) }'; }

# shellcheck source=tests/scaling/common.sh
. "$root/tests/scaling/common.sh"

# ---- two replicas ------------------------------------------------------------
start_replica() {  # name -> sets ${name}_pid, ${name}_port
  local name=$1 log=$tmp/$1.log port=
  "$server" --host 127.0.0.1 --port 0 --threads 16 >"$log" 2>&1 &
  local pid=$!
  pids+=("$pid")
  for _ in $(seq 100); do
    port=$(grep -o '"event":"listening".*' "$log" 2>/dev/null | grep -o '"port":[0-9]*' | cut -d: -f2 || true)
    [ -n "$port" ] && break
    kill -0 "$pid" 2>/dev/null || { cat "$log" >&2; fail "$name exited at start"; }
    sleep 0.05
  done
  [ -n "$port" ] || fail "$name did not say it was listening"
  printf -v "${name}_pid" %s "$pid"
  printf -v "${name}_port" %s "$port"
}
start_replica r1
start_replica r2
say "replicas r1 127.0.0.1:$r1_port (pid $r1_pid), r2 127.0.0.1:$r2_port (pid $r2_pid)"

# ---- nginx, its config made from docker/nginx.conf ----------------------------
# Same map, hash, upstream parameters, proxy settings; only the replica
# addresses, the listen address and the file paths differ.
nginx_conf=$tmp/nginx/nginx.conf
gen_conf() {
  awk -v r1="127.0.0.1:$r1_port" -v r2="127.0.0.1:$r2_port" -v listen="127.0.0.1:$1" -v dir="$tmp/nginx" '
    /# replicas: begin/ { print; inside = 1; next }
    /# replicas: end/   { print "        server " r1 params ";"; print "        server " r2 params ";"; print; inside = 0; seen = 1; next }
    inside {
      if (params == "" && $1 == "server") { params = $0; sub(/^[ \t]*server[ \t]+[^ \t;]+/, "", params); sub(/;[ \t]*$/, "", params) }
      next
    }
    /^[ \t]*worker_processes / { print "worker_processes 2;"; next }
    /^[ \t]*error_log /        { print "error_log " dir "/logs/error.log warn;"; print "pid " dir "/nginx.pid;"; next }
    /^[ \t]*access_log .*milstol;/ {
      print "    access_log " dir "/logs/access.log milstol;"
      print "    client_body_temp_path " dir "/temp/body;"
      print "    proxy_temp_path " dir "/temp/proxy;"
      print "    fastcgi_temp_path " dir "/temp/fastcgi;"
      print "    uwsgi_temp_path " dir "/temp/uwsgi;"
      print "    scgi_temp_path " dir "/temp/scgi;"
      next
    }
    /^[ \t]*listen 8080;/ { print "        listen " listen ";"; next }
    { print }
    END { if (!seen) exit 3 }
  ' "$conf_src" >"$nginx_conf" || fail "docker/nginx.conf has no '# replicas: begin/end' block"
  grep -q "listen 127.0.0.1:$1;" "$nginx_conf" || fail "docker/nginx.conf has no 'listen 8080;' line"
}
nginx_port=
for _ in 1 2 3; do
  port=$(free_port) || fail "no free port"
  gen_conf "$port"
  "$nginx_bin" -t -q -p "$tmp/nginx" -c "$nginx_conf" -e "$tmp/nginx/logs/error.log" \
    || { cat "$tmp/nginx/logs/error.log" >&2; fail "nginx -t rejects the generated config"; }
  "$nginx_bin" -p "$tmp/nginx" -c "$nginx_conf" -e "$tmp/nginx/logs/error.log" -g 'daemon off;' \
    >"$tmp/nginx/logs/stdout.log" 2>&1 &
  nginx_pid=$!
  pids+=("$nginx_pid")
  for _ in $(seq 50); do
    if curl -fsS -o /dev/null --max-time 1 "http://127.0.0.1:$port/nginx-health" 2>/dev/null; then nginx_port=$port; break; fi
    kill -0 "$nginx_pid" 2>/dev/null || break
    sleep 0.05
  done
  [ -n "$nginx_port" ] && break
  kill -KILL "$nginx_pid" 2>/dev/null || true
done
[ -n "$nginx_port" ] || { cat "$tmp/nginx/logs/error.log" >&2; fail "nginx did not start"; }
lb=http://127.0.0.1:$nginx_port
say "nginx $lb (pid $nginx_pid), upstream:"
sed -n '/upstream milstol {/,/}/p' "$nginx_conf" | grep -v '^ *#' | sed 's/^/    /'

# X-Upstream "127.0.0.1:A, 127.0.0.1:B" (every replica nginx tried) -> the
# replica that answered (the last) in $rep: r1, r2 or none. No subshell: the
# clients run this for every request.
replica_of() {
  case "${1##*, }" in
    "127.0.0.1:$r1_port") rep=r1 ;;
    "127.0.0.1:$r2_port") rep=r2 ;;
    *) rep=none ;;
  esac
}

# ---- requests without an id in the path are spread ----------------------------
sample_body='{"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000,"runway_altitude_ft":2500,"atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}}'
spread_r1=0 spread_r2=0
for i in $(seq 20); do
  up=$(curl -sS -o "$tmp/spread.json" -w '%header{x-upstream}' --max-time 5 -X POST \
        -H 'Content-Type: application/json' -d "$sample_body" "$lb/v1/takeoff")
  grep -q '"v1_kt":82.49' "$tmp/spread.json" || fail "POST /v1/takeoff through nginx: $(head -c 300 "$tmp/spread.json")"
  replica_of "$up"
  case $rep in r1) spread_r1=$((spread_r1 + 1)) ;; r2) spread_r2=$((spread_r2 + 1)) ;; *) fail "no X-Upstream header" ;; esac
done
say "20 x POST /v1/takeoff (id in the body, none in the path): r1 $spread_r1, r2 $spread_r2"
[ "$spread_r1" -gt 0 ] && [ "$spread_r2" -gt 0 ] || fail "requests without an id in the path all went to one replica"

# ---- aircraft definitions: the sample, renamed per client ---------------------
curl -fsS --max-time 5 "$lb/v1/aircraft/milstol-1973-sample" >"$tmp/defs/sample.json" \
  || fail "GET /v1/aircraft/milstol-1973-sample"
grep -q '"name":"' "$tmp/defs/sample.json" || fail "the sample definition has no name"
for c in $(seq "$clients"); do
  for a in $(seq "$per_client"); do
    sed "s/\"name\":\"[^\"]*\"/\"name\":\"scaling test client $c aircraft $a\"/" \
      "$tmp/defs/sample.json" >"$tmp/defs/c$c-a$a.json"
  done
done

# ---- clients ------------------------------------------------------------------
# Log lines (space separated; t in seconds since the epoch, with decimals):
#   post   t0 t1 client id status replica            first POST /v1/aircraft
#   resend t0 t1 client id status replica            POST again after a 404
#   try    t0 t1 client round id status replica      every takeoff attempt
#   ok     t0 t1 client round id replica attempts    a takeoff that succeeded
#   fail   t0 t1 client round id last-status         a takeoff that finally failed
post_definition() {  # kind client file [id hint] -> prints the id
  local kind=$1 c=$2 file=$3 hint=${4:-} t0=$EPOCHREALTIME out code up id='' body='' rep
  local headers=(-H 'Content-Type: application/json')
  [ -n "$hint" ] && headers+=(-H "X-Aircraft-Id: $hint")
  out=$(curl -sS -o "$tmp/clients/$c.post" -w '%{http_code} %header{x-upstream}' --max-time 5 \
          -X POST "${headers[@]}" --data-binary "@$file" "$lb/v1/aircraft" 2>/dev/null) || out=000
  code=${out%% *}; up=${out#"$code"}; up=${up# }
  read -r -d '' body <"$tmp/clients/$c.post" 2>/dev/null || true
  [[ $body =~ \"id\":\"([^\"]+)\" ]] && id=${BASH_REMATCH[1]}
  replica_of "$up"
  echo "$kind $t0 $EPOCHREALTIME $c ${id:-${hint:--}} $code $rep" >>"$tmp/clients/$c.log"
  case "$code" in 200|201) echo "$id" ;; *) return 1 ;; esac
}

takeoff() {  # client round id definition-file
  local c=$1 round=$2 id=$3 file=$4 attempt out code up rep t0 last=000 answer
  local body="{\"conditions\":{\"weight_lb\":$((125000 + (round % 5) * 2500)),\"runway_altitude_ft\":2500,\"atmosphere\":{\"day\":\"hot\"}},\"rules\":{\"vmcg_kt\":65,\"vmca_kt\":85}}"
  local first=$EPOCHREALTIME
  for attempt in 1 2 3 4 5; do
    t0=$EPOCHREALTIME
    out=$(curl -sS -o "$tmp/clients/$c.body" -w '%{http_code} %header{x-upstream}' --max-time 5 \
            -X POST -H 'Content-Type: application/json' -d "$body" "$lb/v1/aircraft/$id/takeoff" 2>/dev/null) || out=000
    code=${out%% *}; up=${out#"$code"}; up=${up# }
    replica_of "$up"
    echo "try $t0 $EPOCHREALTIME $c $round $id $code $rep" >>"$tmp/clients/$c.log"
    last=$code
    case "$code" in
      200)
        answer=
        read -r -d '' answer <"$tmp/clients/$c.body" || true
        [[ $answer == *'"v1_kt":'* ]] || { last=bad-body; break; }
        echo "ok $first $EPOCHREALTIME $c $round $id $rep $attempt" >>"$tmp/clients/$c.log"
        return 0 ;;
      404)  # this replica does not hold the id: send the definition again, retry
        post_definition resend "$c" "$file" "$id" >/dev/null || sleep 0.1 ;;
      *)    # 000 (no answer), 502, 503, ...: retry after a moment
        sleep 0.1 ;;
    esac
  done
  echo "fail $first $EPOCHREALTIME $c $round $id $last" >>"$tmp/clients/$c.log"
  return 0
}

client() {  # client number
  local c=$1 a id ids=() files=()
  for a in $(seq "$per_client"); do
    local file=$tmp/defs/c$c-a$a.json
    id=$(post_definition post "$c" "$file") || { echo "fail 0 0 $c 0 post-$a 000" >>"$tmp/clients/$c.log"; continue; }
    ids+=("$id"); files+=("$file")
  done
  local round i
  for round in $(seq "$rounds"); do
    for i in "${!ids[@]}"; do takeoff "$c" "$round" "${ids[$i]}" "${files[$i]}"; done
    [ -e "$tmp/stop" ] && break
  done
  touch "$tmp/clients/$c.done"
}

total=$((clients * per_client * rounds))
say "$clients clients x $per_client aircraft x $rounds rounds = $total takeoffs by id through nginx"
client_pids=()
for c in $(seq "$clients"); do
  : >"$tmp/clients/$c.log"
  client "$c" &
  client_pids+=("$!")
  pids+=("$!")
done

count() { cat "$tmp"/clients/*.log 2>/dev/null | grep -c "^$1 " || true; }
all_done() { [ "$(ls "$tmp"/clients/*.done 2>/dev/null | wc -l)" -eq "$clients" ]; }

# ---- kill a replica mid-run ---------------------------------------------------
while [ "$(count ok)" -lt $((total * 2 / 5)) ]; do
  all_done && fail "clients ended before the kill ($(count ok) ok of $total)"
  over_time 40 && { touch "$tmp/stop"; fail "too slow: $(count ok) takeoffs in $(elapsed) s"; }
  sleep 0.1
done
# The replica to kill: the one with the most ids (by where their takeoffs
# were answered) whose definition the other replica does not hold, so that
# the clients must post those again; on a tie the one with more answers.
victim=$(cat "$tmp"/clients/*.log | awk '
  $1 == "ok" { home[$6] = $7; answers[$7]++ }
  ($1 == "post" || $1 == "resend") && ($6 == 200 || $6 == 201) { held[$5, $7] = 1 }
  END {
    for (id in home) { r = home[id]; o = (r == "r1") ? "r2" : "r1"; if (!((id, o) in held)) only[r]++ }
    s1 = only["r1"] * 100000 + answers["r1"]; s2 = only["r2"] * 100000 + answers["r2"]
    print (s1 >= s2) ? "r1" : "r2"
  }')
survivor=$([ "$victim" = r1 ] && echo r2 || echo r1)
victim_pid=$([ "$victim" = r1 ] && echo "$r1_pid" || echo "$r2_pid")
kill_t=$EPOCHREALTIME
kill -KILL "$victim_pid"
wait "$victim_pid" 2>/dev/null || true
say "after $(count ok) of $total takeoffs ($(elapsed) s): killed $victim (pid $victim_pid, SIGKILL)"

while ! all_done; do
  over_time 50 && { touch "$tmp/stop"; fail "clients did not finish within 50 s"; }
  sleep 0.1
done
for p in "${client_pids[@]}"; do wait "$p" || true; done

# ---- nginx stops, then the survivor, cleanly ----------------------------------
# nginx first: an idle keep-alive connection holds the server's graceful stop
# for up to its keep-alive timeout (5 s).
kill -QUIT "$nginx_pid" 2>/dev/null || true
wait "$nginx_pid" 2>/dev/null || true
survivor_pid=$([ "$survivor" = r1 ] && echo "$r1_pid" || echo "$r2_pid")
stop_t=$EPOCHREALTIME
kill -TERM "$survivor_pid"
survivor_rc=0
wait "$survivor_pid" || survivor_rc=$?
stop_s=$(awk -v a="$stop_t" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }')

# ---- summary and checks -------------------------------------------------------
cat "$tmp"/clients/*.log >"$tmp/all.log"
awk -v kill_t="$kill_t" -v victim="$victim" -v survivor="$survivor" -v total="$total" \
    -v survivor_rc="$survivor_rc" -v stop_s="$stop_s" -v spread="r1 $spread_r1, r2 $spread_r2" '
  $1 == "post"   { posts++; if ($6 != 200 && $6 != 201) post_fail++ }
  $1 == "resend" { resends++; if ($2 > kill_t) resends_after++; if ($6 != 200 && $6 != 201) resend_fail++ }
  $1 == "try"    { tries++; st[$7]++; if ($7 == 404) { n404++; if ($2 > kill_t) n404_after++ } }
  $1 == "ok" {
    ok++; id = $6; r = $7
    if ($2 < kill_t && $3 < kill_t) { before[id] = before[id] (index(before[id], r) ? "" : r " "); nb[r]++ }
    else if ($2 > kill_t) { after[id] = after[id] (index(after[id], r) ? "" : r " "); na[r]++; if (r == victim) dead_answer++ }
    if ($8 > 1) retried++
  }
  $1 == "fail" { failed++; print "  failed: client " $4 " round " $5 " id " $6 " last status " $7 }
  END {
    printf "scaling: ---- summary ----\n"
    printf "  takeoffs: %d of %d succeeded, %d finally failed; %d HTTP attempts (", ok, total, failed, tries
    sep = ""; for (s in st) { printf "%s%s x%d", sep, s, st[s]; sep = ", " } ; printf ")\n"
    printf "  definitions: %d first posts, %d resends after a 404 (%d after the kill); 404s %d (%d after the kill)\n", \
      posts, resends, resends_after, n404, n404_after
    printf "  takeoffs that needed more than one attempt: %d\n", retried
    printf "  without an id in the path: %s\n", spread
    printf "  answers before the kill: r1 %d, r2 %d; after: %s %d, %s %d\n", nb["r1"], nb["r2"], survivor, na[survivor], victim, na[victim]
    printf "  %-34s %-14s %s\n", "aircraft id", "before kill", "after kill"
    bad = 0; moved = 0; stayed = 0; on_victim = 0
    for (id in before) {
      b = before[id]; a = after[id]; sub(/ $/, "", b); sub(/ $/, "", a)
      printf "  %-34s %-14s %s\n", id, b, (a == "" ? "-" : a)
      if (split(b, x, " ") != 1) { bad++; print "  ^ answered by two replicas before the kill" }
      if (b == survivor && a != "" && a != survivor) { moved++; print "  ^ moved although its replica lived" }
      if (b == survivor) stayed++
      if (b == victim) on_victim++
    }
    printf "  ids on %s (killed): %d, moved to %s; ids on %s: %d, stayed\n", victim, on_victim, survivor, survivor, stayed
    printf "  %s stopped on SIGTERM in %s s with exit code %d\n", survivor, stop_s, survivor_rc
    err = 0
    if (failed > 0)       { print "scaling: FAILED: " failed " takeoffs finally failed"; err = 1 }
    if (ok != total)      { print "scaling: FAILED: " ok " of " total " takeoffs succeeded"; err = 1 }
    if (post_fail > 0)    { print "scaling: FAILED: " post_fail " first posts failed"; err = 1 }
    if (bad > 0)          { print "scaling: FAILED: " bad " ids answered by two replicas before the kill"; err = 1 }
    if (moved > 0)        { print "scaling: FAILED: " moved " ids of the live replica moved"; err = 1 }
    if (dead_answer > 0)  { print "scaling: FAILED: the killed replica answered"; err = 1 }
    if (on_victim == 0)   { print "scaling: FAILED: the killed replica held no ids"; err = 1 }
    if (na[survivor] == 0) { print "scaling: FAILED: no answers after the kill"; err = 1 }
    if (survivor_rc != 0) { print "scaling: FAILED: the live replica exited " survivor_rc " on SIGTERM"; err = 1 }
    exit err
  }' "$tmp/all.log" || fail "see above"
over_time "$limit_s" && fail "took $(elapsed) s, more than $limit_s s"
say "passed in $(elapsed) s"
