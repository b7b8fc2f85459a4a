# One Catch2 binary; every TEST_CASE becomes a ctest test. Tests tagged [slow] get the ctest
# label "slow" and are left out of the default presets and of .ci/run. Hidden tests ([.]) are
# not registered: run them by hand (a known renderer bug is kept as one, tagged [bug]).
# (Catch2 v2 lets a spec of exclusions alone match hidden tests, hence the explicit ~[.].)
file(GLOB ZS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(zsweep_tests ${ZS_TEST_SOURCES})
target_link_libraries(zsweep_tests PRIVATE zsweep_core zsweep_datasets zsweep_counters zsweep_reports zsweep_repro zsweep_cli_common zsweep_data_fetch Catch2::Catch2)
target_compile_definitions(zsweep_tests PRIVATE ZS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# test_malformed_cli.cpp runs the real binary on broken files; test_data_fetch.cpp runs `zsweep data`.
target_compile_definitions(zsweep_tests PRIVATE ZS_CLI_BINARY="$<TARGET_FILE:zsweep>")
add_dependencies(zsweep_tests zsweep)
include(Catch)
# Tests tagged [process-exact] count what the whole process does (page faults to the page, its
# threads to the thread). A sanitizer changes exactly that: ASan and TSan fault in shadow memory
# beside every page and TSan starts a thread of its own. Sanitizer builds leave them out; the
# plain builds run them. Tests tagged [valgrind] run the project's own binaries under valgrind,
# which cannot run an ASan build (its shadow memory reservation): ASan builds leave them out.
set(ZS_SANITIZER_EXCLUDE "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(ZS_SANITIZER_EXCLUDE "~[process-exact]")
endif()
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  string(APPEND ZS_SANITIZER_EXCLUDE "~[valgrind]")
endif()
catch_discover_tests(zsweep_tests TEST_SPEC "~[slow]~[.]${ZS_SANITIZER_EXCLUDE}" PROPERTIES TIMEOUT 600)
catch_discover_tests(zsweep_tests TEST_SPEC "[slow]~[.]${ZS_SANITIZER_EXCLUDE}" TEST_PREFIX "slow:" PROPERTIES LABELS slow TIMEOUT 3600)

# The README's tour, every command as written, in a fresh temporary folder (tests/readme_tour.sh).
# The longer, timed block after it runs only with the slow label.
add_test(NAME readme_tour
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_tour.sh ${PROJECT_SOURCE_DIR}/README.md
                 $<TARGET_FILE_DIR:zsweep> "## A short tour" 1)
set_tests_properties(readme_tour PROPERTIES TIMEOUT 600)
add_test(NAME slow:readme_longer_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_tour.sh ${PROJECT_SOURCE_DIR}/README.md
                 $<TARGET_FILE_DIR:zsweep> "## A short tour" 2)
set_tests_properties(slow:readme_longer_runs PROPERTIES LABELS slow TIMEOUT 3600)

# Files written by VTK itself (python3-vtk9's vtkXMLUnstructuredGridWriter) read back with the
# same points, cells and arrays. The script writes them and runs the hidden [vtk-written] cases
# on them; without VTK it exits 77, which ctest reports as skipped, with the script's message.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME vtk_written_files
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_written_files.py
                   $<TARGET_FILE:zsweep_tests> ${CMAKE_CURRENT_BINARY_DIR}/vtk-written)
  set_tests_properties(vtk_written_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "zsweep: no python3: the test of files written by VTK (vtk_written_files) is not registered")
endif()

# The distributed renderer's tests, labelled `mpi` (only where MPI was found).
if(ZS_HAVE_MPI)
  add_subdirectory(mpi)
endif()

# The synthetic access patterns that test_tlb_sim.cpp runs under zs-tlbgrind (its requests
# need only valgrind's header).
find_path(ZS_TESTS_VALGRIND_INCLUDE valgrind/valgrind.h)
if(ZS_TESTS_VALGRIND_INCLUDE)
  add_executable(zsweep_tlb_pattern tlb_pattern/main.cpp)
  # Its data accesses are the test's closed form: no sanitizer may add its own.
  target_compile_options(zsweep_tlb_pattern PRIVATE -fno-sanitize=all)
  target_link_options(zsweep_tlb_pattern PRIVATE -fno-sanitize=all)
  target_include_directories(zsweep_tlb_pattern PRIVATE ${PROJECT_SOURCE_DIR} ${ZS_TESTS_VALGRIND_INCLUDE})
  target_compile_definitions(zsweep_tests PRIVATE ZS_TLB_PATTERN_EXE="$<TARGET_FILE:zsweep_tlb_pattern>")
  add_dependencies(zsweep_tests zsweep_tlb_pattern)
endif()

# The committed fits of erfcx and Dawson's function regenerate byte for byte from the arguments
# their header records (Debian's python3-mpmath).
add_test(NAME special_function_fits_regenerate
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/gen/fit_special_functions.py
                 --check ${PROJECT_SOURCE_DIR}/zsweep/optics/special_function_fits.hpp)

# The simulated-profile tests run the cache-profile driver and the TLB tool: build them first.
foreach(tool zsweep_cachesim zsweep_tlbgrind)
  if(TARGET ${tool})
    add_dependencies(zsweep_tests ${tool})
  endif()
endforeach()

# scripts/first_touch.sh runs the first-touch probe (built with the benchmarks).
if(TARGET zsweep_first_touch)
  target_compile_definitions(zsweep_tests PRIVATE ZS_FIRST_TOUCH_EXE="$<TARGET_FILE:zsweep_first_touch>")
  add_dependencies(zsweep_tests zsweep_first_touch)
endif()
