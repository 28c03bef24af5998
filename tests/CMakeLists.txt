find_package(GTest REQUIRED)
include(GoogleTest)

add_library(milstol_test_support STATIC support/test_aircraft.cpp support/summary_figures.cpp support/told_sample.cpp)
target_include_directories(milstol_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(milstol_test_support PUBLIC milstol::core)

# Unit tests of the core's internals see its private headers.
add_executable(core_tests
  core/atmosphere_test.cpp
  core/tables_test.cpp
  core/gill_test.cpp
  core/trim_test.cpp
  core/propulsion_aero_test.cpp
  core/sample_case_test.cpp
  core/behaviour_test.cpp
  core/configurations_test.cpp
  core/invalid_input_test.cpp
  core/property_test.cpp
  core/converged_test.cpp
  core/planner_test.cpp
  core/summary_figures_test.cpp
  core/evaluation_count_test.cpp
  core/runway_inputs_test.cpp
  core/slope_test.cpp
  core/climb_test.cpp
  core/surface_test.cpp
  core/far25_takeoff_test.cpp
  core/far25_landing_test.cpp
  core/runway_analyses_test.cpp
  core/told_card_test.cpp
  core/told_brake_energy_test.cpp
  core/told_rules_test.cpp
  core/told_weight_limit_test.cpp
)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(core_tests PRIVATE milstol_test_support GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE MILSTOL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# Prints tests/data/summary-figures.txt (built against the code whose figures it is to hold).
add_executable(milstol_print_summary_figures tools/print_summary_figures.cpp)
target_link_libraries(milstol_print_summary_figures PRIVATE milstol_test_support)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The deck reader on its own: it links the core and nothing else.
add_executable(deck_tests deck/deck_reader_test.cpp)
target_link_libraries(deck_tests PRIVATE milstol::deck GTest::gtest_main)
target_compile_definitions(deck_tests PRIVATE MILSTOL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(deck_tests DISCOVERY_TIMEOUT 60)

if(MILSTOL_BUILD_SERVER)
  # Slow clients against a running server (tests/scaling/slow_clients.sh, docs/reliability.md).
  find_package(Threads REQUIRED)
  add_executable(milstol-slow-clients load/slow_clients.cpp)
  target_link_libraries(milstol-slow-clients PRIVATE Threads::Threads)
  # zlib's and brotli's decoders, for the tests of compressed answers.
  find_package(PkgConfig REQUIRED)
  find_package(ZLIB REQUIRED)
  pkg_check_modules(BROTLIDEC REQUIRED IMPORTED_TARGET libbrotlidec)
  add_library(milstol_test_decoders STATIC support/decoders.cpp)
  target_include_directories(milstol_test_decoders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(milstol_test_decoders PRIVATE ZLIB::ZLIB PkgConfig::BROTLIDEC)
  add_subdirectory(api)
  add_subdirectory(integration)
  add_subdirectory(server)
endif()

# The command-line program on the sample case.
if(MILSTOL_BUILD_SERVER)
  add_test(NAME cli_sample_takeoff COMMAND milstol-cli takeoff ${CMAKE_CURRENT_SOURCE_DIR}/data/sample-takeoff.json)
  set_tests_properties(cli_sample_takeoff PROPERTIES
    PASS_REGULAR_EXPRESSION "ENGINE FAILURE SPEED =   82\\.49 KTS.*BALANCED FIELD LENGTH =  2405\\.4")
  add_test(NAME cli_sample_landing COMMAND milstol-cli landing ${CMAKE_CURRENT_SOURCE_DIR}/data/sample-landing.json)
  set_tests_properties(cli_sample_landing PROPERTIES PASS_REGULAR_EXPRESSION "TOTAL DISTANCE  =   1293\\.6 FT")
  add_test(NAME cli_sample_deck COMMAND milstol-cli deck ${CMAKE_CURRENT_SOURCE_DIR}/data/sample-deck.txt)
  set_tests_properties(cli_sample_deck PROPERTIES PASS_REGULAR_EXPRESSION "ENGINE FAILURE SPEED =   82\\.49.*TOTAL DISTANCE  =   1293\\.6")
  add_test(NAME cli_history_table COMMAND milstol-cli takeoff ${CMAKE_CURRENT_SOURCE_DIR}/data/sample-takeoff.json --history conditions)
  set_tests_properties(cli_history_table PROPERTIES PASS_REGULAR_EXPRESSION "SEG IT +TIME\\(S\\).*\n +9  0 +11\\.150 +717\\.122")
  add_test(NAME cli_sample_takeoff_converged COMMAND milstol-cli takeoff
           ${CMAKE_CURRENT_SOURCE_DIR}/data/sample-takeoff.json --accuracy converged)
  set_tests_properties(cli_sample_takeoff_converged PROPERTIES
    PASS_REGULAR_EXPRESSION "ENGINE FAILURE SPEED =   82\\.48 KTS.*BALANCED FIELD LENGTH =  2405\\.3")
  # The TOLD card as text, and the far-25 figures of a civil takeoff.
  add_test(NAME cli_told_card COMMAND milstol-cli told ${CMAKE_SOURCE_DIR}/docs/examples/sample-told.json)
  set_tests_properties(cli_told_card PROPERTIES
    PASS_REGULAR_EXPRESSION "S1 DECISION SPEED +84 KT.*CRITICAL FIELD LENGTH +2,410 FT")
  add_test(NAME cli_far25_takeoff COMMAND milstol-cli takeoff ${CMAKE_CURRENT_SOURCE_DIR}/data/far25-takeoff.json)
  set_tests_properties(cli_far25_takeoff PROPERTIES
    PASS_REGULAR_EXPRESSION "FAR 25\n  TAKEOFF DISTANCE += +[0-9.]+ FT.*V1 += +[0-9.]+ KTS  \\(RANGE")
  # A deck where a JSON case belongs: the message says why, and the exit status is 1.
  add_test(NAME cli_bad_input COMMAND sh -c "\"$0\" takeoff \"$1\" 2>&1; echo \"exit status $?\""
           $<TARGET_FILE:milstol-cli> ${CMAKE_CURRENT_SOURCE_DIR}/data/sample-deck.txt)
  set_tests_properties(cli_bad_input PROPERTIES
    PASS_REGULAR_EXPRESSION "^milstol: The body is not valid JSON: byte 1: syntax error[^\n]*\nexit status 1\n")
endif()
