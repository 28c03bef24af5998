# libFuzzer targets. .ci/fuzz configures the whole build with clang and
# -fsanitize=fuzzer-no-link,address,undefined so the libraries under test are
# instrumented too; the targets add libFuzzer's main at link time.
foreach(target request aircraft)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE milstol::api)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# The legacy deck reader, on its own library.
add_executable(fuzz_deck fuzz_deck.cpp)
target_link_libraries(fuzz_deck PRIVATE milstol::deck)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer,address,undefined)
# The HTTP layer on raw request bytes.
add_executable(fuzz_http fuzz_http.cpp)
target_link_libraries(fuzz_http PRIVATE milstol_http)
target_link_options(fuzz_http PRIVATE -fsanitize=fuzzer,address,undefined)
