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

# One folder per library; each defines its test executables with hardpoint_add_test.
function(hardpoint_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/files.hpp
  target_compile_definitions(${name} PRIVATE
    HARDPOINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HARDPOINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "TMPDIR=${HARDPOINT_TEST_TMP}" FIXTURES_REQUIRED scratch)
endfunction()
add_subdirectory(kinematics)
add_subdirectory(genetic)
add_subdirectory(tire)
add_subdirectory(report)
add_subdirectory(study)
add_subdirectory(io)
if(HARDPOINT_WITH_MPI)
  add_subdirectory(mpi)
endif()
if(HARDPOINT_WITH_PYTHON)
  add_subdirectory(python)
endif()

# The installed package, used by a project of its own (tests/consumer).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${PROJECT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
hardpoint_test_scratch(install_consumer)
