file(GLOB ZS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(zsweep ${ZS_CLI_SOURCES})
target_link_libraries(zsweep PRIVATE zsweep_core zsweep_datasets zsweep_counters zsweep_reports)
set_target_properties(zsweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
