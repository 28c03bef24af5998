cmake_minimum_required(VERSION 3.20)
project(milstol VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MILSTOL_BUILD_TESTS "Build the test suite" ON)
option(MILSTOL_BUILD_SERVER "Build the api library, the HTTP server and the CLI" ON)
option(MILSTOL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MILSTOL_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
option(MILSTOL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  # GCC 12 reports false array-bounds errors inside nlohmann::json's std::map,
  # a std::optional member as maybe uninitialized (GCC bug 80635: the field
  # lists' optional members) and overlapping copies in std::string's
  # concatenation (GCC bug 105329).
  add_compile_options(-Wno-array-bounds -Wno-stringop-overflow -Wno-maybe-uninitialized -Wno-restrict)
endif()
if(MILSTOL_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

add_subdirectory(core)
add_subdirectory(deck)
if(MILSTOL_BUILD_SERVER)
  add_subdirectory(api)
  add_subdirectory(cli)
  add_subdirectory(server)
endif()

if(MILSTOL_BUILD_BENCHMARKS AND MILSTOL_BUILD_SERVER)
  add_subdirectory(bench)
endif()

if(MILSTOL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(MILSTOL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
