# Integration tests: the real server binary, started on a free port, over HTTP.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(milstol_server_process STATIC server_process.cpp raw_connection.cpp)
target_include_directories(milstol_server_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(milstol_server_process PUBLIC PkgConfig::HTTPLIB Threads::Threads)
target_compile_definitions(milstol_server_process PUBLIC MILSTOL_SERVER_BINARY="$<TARGET_FILE:milstol-server>")
add_dependencies(milstol_server_process milstol-server)

add_executable(integration_tests http_test.cpp errors_test.cpp shutdown_test.cpp concurrency_test.cpp
  limits_test.cpp bad_input_catalogue_test.cpp analysis_http_test.cpp attacks_test.cpp compression_test.cpp)
target_link_libraries(integration_tests PRIVATE milstol_server_process milstol_test_decoders milstol::api
                                                GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE MILSTOL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
