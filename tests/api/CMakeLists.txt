add_executable(api_tests wire_test.cpp service_test.cpp concurrency_test.cpp analysis_routes_test.cpp
  history_wire_test.cpp spliced_json_test.cpp indented_json_test.cpp json_text_test.cpp conditions_text_test.cpp)
# The tests of the service's internals (spliced_json) see its private headers.
target_include_directories(api_tests PRIVATE ${PROJECT_SOURCE_DIR}/api/src)
target_link_libraries(api_tests PRIVATE milstol::api milstol_test_support GTest::gtest_main)
target_compile_definitions(api_tests PRIVATE MILSTOL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60)
