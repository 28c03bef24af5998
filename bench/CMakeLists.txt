# Google Benchmark figures for docs/performance.md. Built by the normal build;
# CI runs each once briefly (.ci/run), the figures come from .ci/benchmarks.
find_package(benchmark REQUIRED)
add_executable(milstol_bench solver_bench.cpp service_bench.cpp)
target_include_directories(milstol_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(milstol_bench PRIVATE milstol::api benchmark::benchmark_main)

# The discretization error table of docs/method.md ("Converged accuracy").
add_executable(milstol_accuracy_report accuracy_report.cpp)
target_link_libraries(milstol_accuracy_report PRIVATE milstol::core)
