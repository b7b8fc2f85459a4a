file(GLOB ZS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(ZS_BENCH_SOURCES)
  add_executable(zsweep_bench ${ZS_BENCH_SOURCES})
  target_link_libraries(zsweep_bench PRIVATE zsweep_core zsweep_datasets zsweep_counters zsweep_reports zsweep_repro benchmark::benchmark)
  set_target_properties(zsweep_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # PAPI's version as pkg-config found it, for a context line when it was not linked.
  target_compile_definitions(zsweep_bench PRIVATE ZS_BENCH_PAPI_PKG_VERSION="${PAPI_VERSION}")
endif()

# A smoke run, not a timing: the CI-scale matrix renders and checks every case's image hash
# against the 1-thread original; a mismatch makes the binary exit non-zero.
if(ZS_BUILD_TESTS AND TARGET zsweep_bench)
  add_test(NAME bench_quick_image_check
           COMMAND zsweep_bench --zs-quick --benchmark_repetitions=1 --benchmark_min_time=0.01)
endif()

# What first-touch page faults cost here, for fresh and for recently freed memory (no zsweep code).
add_executable(zsweep_first_touch first_touch/main.cpp)
set_target_properties(zsweep_first_touch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
