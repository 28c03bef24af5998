#!/usr/bin/env bash
# The solver's figures of docs/performance.md ("Solver floor"): CPU time of
# the sample takeoff and landing, their equation-of-motion evaluations and
# the time per evaluation, from milstol_bench (Google Benchmark).
#   bench/solver_figures.sh [BENCH] [BASELINE_BENCH]
# With BASELINE_BENCH (milstol_bench built from other code, e.g. the commit
# before a change) the two run in turn, ROUNDS times (default 5), and each
# round prints both times and their ratio BENCH / BASELINE; the median ratio
# is the figure to quote on a machine whose speed drifts.
#   ROUNDS=5 MIN_TIME=0.5 (seconds per benchmark and round)
set -euo pipefail
cd "$(dirname "$0")/.."
bench=${1:-build/bench/milstol_bench}
baseline=${2:-}
rounds=${ROUNDS:-5}
min_time=${MIN_TIME:-0.5}

# name, CPU time in us and (when the binary counts them) evaluations, one line each.
measure() {
  "$1" --benchmark_filter='^Sample(Takeoff|Landing)$' --benchmark_min_time="$min_time" \
       --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR > 1 { gsub(/"/, "", $1); if ($5 != "us") exit 1; print $1, $4, ($11 == "" ? 0 : $11) }'
}

if [[ -z "$baseline" ]]; then
  echo "benchmark      cpu_us  evaluations  ns_per_evaluation"
  measure "$bench" | awk '{ printf "%-13s %7.1f %12d %18.1f\n", $1, $2, $3, ($3 > 0 ? 1000 * $2 / $3 : 0) }'
  exit 0
fi

results=$(mktemp)
trap 'rm -f "$results"' EXIT
for round in $(seq "$rounds"); do
  measure "$baseline" | sed "s/^/$round baseline /" >>"$results"
  measure "$bench" | sed "s/^/$round bench /" >>"$results"
done
awk '
  function median(values, n,    i, j, v) {  # insertion sort (mawk has no asort)
    for (i = 2; i <= n; ++i) {
      v = values[i]
      for (j = i - 1; j >= 1 && values[j] > v; --j) values[j + 1] = values[j]
      values[j + 1] = v
    }
    return values[int((n + 1) / 2)]
  }
  {
    time[$1, $2, $3] = $4; last = $1
    if ($2 == "bench") evaluations[$3] = $5
    if (!($3 in seen)) { seen[$3] = 1; order[++names] = $3 }
  }
  END {
    print "round  benchmark      baseline_us  bench_us  ratio"
    for (k = 1; k <= names; ++k) {
      name = order[k]
      for (r = 1; r <= last; ++r) {
        ratio[r] = time[r, "bench", name] / time[r, "baseline", name]
        bench_us[r] = time[r, "bench", name]
        printf "%5d  %-13s %11.1f %9.1f  %5.3f\n", r, name, time[r, "baseline", name], bench_us[r], ratio[r]
      }
      m_ratio = median(ratio, last); m_us = median(bench_us, last); e = evaluations[name]
      printf "median %-13s ratio %5.3f, bench %.1f us, %d evaluations, %.1f ns per evaluation\n", name, m_ratio,
             m_us, e, (e > 0 ? 1000 * m_us / e : 0)
    }
  }' "$results"
