# Report schema and writer, metrics, the scheduling simulator and the paper's experiments.
file(GLOB ZS_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(ZS_REPORTS_SOURCES)
  add_library(zsweep_reports STATIC ${ZS_REPORTS_SOURCES})
  target_link_libraries(zsweep_reports PUBLIC zsweep_core zsweep_datasets zsweep_counters nlohmann_json::nlohmann_json)
  # Build facts for each report's context block (the git revision is read at run time).
  target_compile_definitions(zsweep_reports PRIVATE ZS_REPORTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ZS_REPORTS_BUILD_TYPE="${CMAKE_BUILD_TYPE}" ZS_REPORTS_VERSION="${PROJECT_VERSION}")
else()
  add_library(zsweep_reports INTERFACE)
endif()
