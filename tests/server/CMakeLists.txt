# The HTTP layer without sockets: request framing, the request and response
# messages, the coders, the route table against openapi.yaml, and the whole
# server on raw request bytes.
add_executable(server_tests framing_test.cpp http_message_test.cpp compressor_test.cpp route_table_test.cpp
                            raw_bytes_test.cpp)
target_link_libraries(server_tests PRIVATE milstol_http GTest::gtest_main milstol_test_decoders)
target_compile_definitions(server_tests PRIVATE MILSTOL_OPENAPI="${PROJECT_SOURCE_DIR}/openapi.yaml")
gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60)
