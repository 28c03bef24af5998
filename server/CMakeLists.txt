find_package(PkgConfig REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

# Files the binary carries, "served-path=source" joined by "|". The vendored
# libraries in web/vendor/ are served by their file names, like the page's own
# files (the route table serves one path segment).
file(GLOB MILSTOL_WEB_FILES LIST_DIRECTORIES false CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/web/* ${CMAKE_CURRENT_SOURCE_DIR}/web/vendor/*)
set(MILSTOL_EMBEDDED "/openapi.yaml=${PROJECT_SOURCE_DIR}/openapi.yaml")
set(MILSTOL_EMBED_SOURCES ${PROJECT_SOURCE_DIR}/openapi.yaml)
foreach(f IN LISTS MILSTOL_WEB_FILES)
  get_filename_component(name ${f} NAME)
  string(APPEND MILSTOL_EMBEDDED "|/${name}=${f}")
  list(APPEND MILSTOL_EMBED_SOURCES ${f})
endforeach()
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${MILSTOL_EMBEDDED}" -DOUTPUT=${embedded_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  VERBATIM
  DEPENDS ${MILSTOL_EMBED_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding openapi.yaml and the web page")

# Everything but main(): the server binary, the HTTP fuzz target and the
# framing tests link it.
add_library(milstol_http STATIC
  src/response_format.cpp
  src/compressor.cpp
  src/config.cpp
  src/connection_front.cpp
  src/http_request.cpp
  src/http_response.cpp
  src/http_server.cpp
  src/metrics.cpp
  src/request_framing.cpp
  src/request_log.cpp
  src/response_encoding.cpp
  src/route_table.cpp
  src/text_lists.cpp
  ${embedded_cpp}
)
target_include_directories(milstol_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
pkg_check_modules(BROTLIENC REQUIRED IMPORTED_TARGET libbrotlienc)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
target_link_libraries(milstol_http PUBLIC milstol::api spdlog::spdlog Threads::Threads
                                   PRIVATE PkgConfig::BROTLIENC PkgConfig::ISAL)

add_executable(milstol-server src/main.cpp)
target_link_libraries(milstol-server PRIVATE milstol_http)
install(TARGETS milstol-server RUNTIME DESTINATION bin)
