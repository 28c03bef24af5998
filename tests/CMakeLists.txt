find_package(GTest REQUIRED)
include(GoogleTest)

add_library(milstol_test_support STATIC support/test_aircraft.cpp)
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
)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(core_tests PRIVATE milstol_test_support GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

if(MILSTOL_BUILD_SERVER)
  add_subdirectory(api)
  add_subdirectory(integration)
endif()
