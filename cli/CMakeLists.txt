add_executable(milstol-cli main.cpp summary.cpp)
set_target_properties(milstol-cli PROPERTIES OUTPUT_NAME milstol)
target_link_libraries(milstol-cli PRIVATE milstol::api)
install(TARGETS milstol-cli RUNTIME DESTINATION bin)
