include(GoogleTest)
# Scratch files go under <build>/test-tmp (TMPDIR), emptied by the `scratch_dir` setup test at
# the start of every ctest run, so that tests leave nothing in /tmp.
set(HARDPOINT_TEST_TMP ${PROJECT_BINARY_DIR}/test-tmp)
add_test(NAME scratch_dir COMMAND sh -c "rm -rf '${HARDPOINT_TEST_TMP}' && mkdir -p '${HARDPOINT_TEST_TMP}'")
set_tests_properties(scratch_dir PROPERTIES FIXTURES_SETUP scratch)
function(hardpoint_test_scratch)
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT "TMPDIR=${HARDPOINT_TEST_TMP}")
  set_property(TEST ${ARGN} PROPERTY FIXTURES_REQUIRED scratch)
endfunction()

# One folder per library; each defines its test executables with hardpoint_add_test. Every
# test target gets the same usage requirements (hp_test_support), so that one precompiled
# header (gtest, gmock, Eigen, fmt) serves them all, and their own TUs are compiled at
# HARDPOINT_TEST_OPTIMIZATION: the test code itself (assertions, fixtures, the genetic
# templates a test instantiates) needs no -O3, the libraries it links keep theirs. Both only
# make the build faster (docs/install.md).
add_library(hp_test_support INTERFACE)
target_link_libraries(hp_test_support INTERFACE GTest::gtest_main GTest::gmock Eigen3::Eigen fmt::fmt)
target_include_directories(hp_test_support INTERFACE ${PROJECT_SOURCE_DIR})  # tests/files.hpp
target_compile_definitions(hp_test_support INTERFACE
  HARDPOINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HARDPOINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
set(HARDPOINT_TEST_OPTIMIZATION -O1 CACHE STRING "Optimization of the test programs' own sources in Release builds")
target_compile_options(hp_test_support INTERFACE $<$<CONFIG:Release>:${HARDPOINT_TEST_OPTIMIZATION}>)
if(HARDPOINT_PCH)
  # The header is built with a target of its own, which has nothing but these usage
  # requirements: GCC uses it only in TUs with the same macros (a library's NLOPT_DLL in the
  # owner would make it unusable for the tests that do not link NLopt).
  # -Winvalid-pch: say so if a test cannot use it. With a precompiled header GCC 12 reports
  # -Warray-bounds inside libstdc++'s inlined std::string code (char_traits.h), which it keeps
  # quiet about without one: off for the tests while the header is used.
  target_compile_options(hp_test_support INTERFACE -Winvalid-pch -Wno-array-bounds)
  file(CONFIGURE OUTPUT test_pch.cpp CONTENT "// compiles tests/CMakeLists.txt's precompiled header\n")
  add_executable(hp_test_pch EXCLUDE_FROM_ALL ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  target_link_libraries(hp_test_pch PRIVATE hp_test_support)
  target_precompile_headers(hp_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Geometry>
                            <fmt/format.h> <string> <vector>)
endif()
function(hardpoint_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hp_test_support)
  if(HARDPOINT_PCH)
    target_precompile_headers(${name} REUSE_FROM hp_test_pch)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "TMPDIR=${HARDPOINT_TEST_TMP}" FIXTURES_REQUIRED scratch)
endfunction()
add_subdirectory(kinematics)
add_subdirectory(genetic)
add_subdirectory(tire)
add_subdirectory(report)
add_subdirectory(studio)
add_subdirectory(study)
add_subdirectory(io)
if(HARDPOINT_WITH_MPI)
  add_subdirectory(mpi)
endif()
if(HARDPOINT_WITH_PYTHON)
  add_subdirectory(python)
endif()

# The installed package, used by a project of its own (tests/consumer).
set(consumer_python)
if(HARDPOINT_WITH_PYTHON)
  set(consumer_python -DPYTHON=${Python_EXECUTABLE} -DPYTHONDIR=${HARDPOINT_INSTALL_PYTHONDIR})
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${PROJECT_BINARY_DIR}/consumer -DMODEL=${PROJECT_SOURCE_DIR}/examples/gt3/gt3.yaml
                 ${consumer_python} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
hardpoint_test_scratch(install_consumer)
