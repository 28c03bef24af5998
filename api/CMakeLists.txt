find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

add_library(milstol_api
  # the service, a file per resource
  src/service.cpp
  src/aircraft_routes.cpp
  src/solve_routes.cpp
  src/grid_routes.cpp
  src/deck_routes.cpp
  src/analysis_routes.cpp
  src/chart_routes.cpp
  src/told_routes.cpp
  # what the routes share
  src/aircraft_store.cpp
  src/analysis_fields.cpp
  src/case_results.cpp
  src/conditions_text.cpp
  src/grid_axes.cpp
  src/grid_cases.cpp
  src/parallel_for.cpp
  src/responses.cpp
  src/result_cache.cpp
  src/solver_counters.cpp
  src/spliced_json.cpp
  # the wire format
  src/analysis_json.cpp
  src/chart_csv.cpp
  src/field_schema.cpp
  src/hashing.cpp
  src/history_wire.cpp
  src/indented_json.cpp
  src/json_reader.cpp
  src/json_text.cpp
  src/request_body.cpp
  src/result_text.cpp
  src/runway_wire.cpp
  src/text.cpp
  src/told_text.cpp
  src/told_wire.cpp
  src/wire.cpp
)
add_library(milstol::api ALIAS milstol_api)
target_include_directories(milstol_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(milstol_api PUBLIC milstol::core nlohmann_json::nlohmann_json PRIVATE milstol::deck OpenSSL::Crypto Threads::Threads)
target_compile_definitions(milstol_api PUBLIC JSON_DIAGNOSTICS=1)
