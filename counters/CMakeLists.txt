# Per-thread hardware counters (PAPI) behind one interface, with a null backend, and the
# simulated-cache profile (callgrind) for machines without counters.
file(GLOB ZS_COUNTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(zsweep_counters STATIC ${ZS_COUNTERS_SOURCES})
target_link_libraries(zsweep_counters PUBLIC zsweep_core nlohmann_json::nlohmann_json)
if(PAPI_FOUND)
  target_link_libraries(zsweep_counters PUBLIC PkgConfig::PAPI)
  target_compile_definitions(zsweep_counters PUBLIC ZS_HAVE_PAPI=1)
endif()

# The profile driver reuses the CLI's scene flags by compiling their sources (the CLI is an
# executable, not a library). Its client requests need only valgrind's header, never its library.
find_path(ZS_VALGRIND_INCLUDE valgrind/callgrind.h)
if(ZS_VALGRIND_INCLUDE)
  add_executable(zsweep_cachesim ${CMAKE_CURRENT_SOURCE_DIR}/tools/zsweep_cachesim.cpp
                                 ${PROJECT_SOURCE_DIR}/zsweep/cli/args.cpp
                                 ${PROJECT_SOURCE_DIR}/zsweep/cli/scene_args.cpp)
  target_include_directories(zsweep_cachesim PRIVATE ${ZS_VALGRIND_INCLUDE})
  target_link_libraries(zsweep_cachesim PRIVATE zsweep_core zsweep_datasets zsweep_counters)
  set_target_properties(zsweep_cachesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # Where the tests find the driver for the simulated-profile test.
  target_compile_definitions(zsweep_counters INTERFACE ZS_CACHESIM_EXE="${PROJECT_BINARY_DIR}/bin/zsweep_cachesim")
else()
  message(STATUS "valgrind/callgrind.h not found: zsweep_cachesim (simulated cache profile) is not built")
endif()
