# Google Benchmark figures for docs/performance.md. Built by the normal build;
# CI runs each once briefly (.ci/run) and does not time them. The figures in
# the docs come from runs of milstol_bench on a quiet machine; the solver's
# ("Solver floor") are printed by solver_figures.sh, which also compares two
# builds side by side. The benchmarks use the public headers only, but for
# compressor_bench.cpp, which times the server's coders (milstol_http).
find_package(benchmark REQUIRED)
add_executable(milstol_bench solver_bench.cpp service_bench.cpp deck_bench.cpp compressor_bench.cpp)
target_link_libraries(milstol_bench PRIVATE milstol::api milstol::deck milstol_http benchmark::benchmark_main)
target_compile_definitions(milstol_bench PRIVATE MILSTOL_BENCH_DECKS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/decks")

# The CLI's baseline in compare.sh: a deck's cases solved by a whole process, no JSON.
add_executable(milstol-deck-solve-only deck_solve_only.cpp)
target_link_libraries(milstol-deck-solve-only PRIVATE milstol::deck milstol::core)

# The discretization error table of docs/method.md ("Converged accuracy").
add_executable(milstol_accuracy_report accuracy_report.cpp)
target_link_libraries(milstol_accuracy_report PRIVATE milstol::core)

# An open-loop load generator (constant arrival rate, latency from the due
# time): bench/compare.sh and docs/performance.md.
add_executable(milstol-open-loop open_loop.cpp)
