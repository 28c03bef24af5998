find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(milstol_core
  src/adaptive.cpp
  src/aerodynamics.cpp
  src/aircraft.cpp
  src/planner/chart.cpp
  src/planner/names.cpp
  src/planner/sensitivities.cpp
  src/planner/told_weight_limit.cpp
  src/planner/weight_limit.cpp
  src/atmosphere.cpp
  src/conditions.cpp
  src/environment.cpp
  src/equations_of_motion.cpp
  src/executive.cpp
  src/far25_landing.cpp
  src/far25_takeoff.cpp
  src/flight_state.cpp
  src/input_fields.cpp
  src/integration.cpp
  src/landing.cpp
  src/propulsion.cpp
  src/reference_case.cpp
  src/results.cpp
  src/run_log.cpp
  src/runway.cpp
  src/stall_speed.cpp
  src/surface_friction.cpp
  src/tables.cpp
  src/takeoff.cpp
  src/takeoff_segments.cpp
  src/told/brake_energy.cpp
  src/told/card_rounding.cpp
  src/told/decision_speed.cpp
  src/told/told_card.cpp
  src/told/told_landing.cpp
  src/told/told_names.cpp
  src/told/told_rules.cpp
  src/told/told_runs.cpp
  src/told/told_speeds.cpp
  src/trim.cpp
)
add_library(milstol::core ALIAS milstol_core)
target_include_directories(milstol_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Eigen stays private: the public headers do not need it (httplib.h and
# Eigen clash over the macro _res).
target_link_libraries(milstol_core PRIVATE Eigen3::Eigen)
set_target_properties(milstol_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
