# hardpoint-mpi under mpirun -np 2 (tests/mpi/mpi_test.sh says what is checked). Running as
# root (containers, CI) needs OpenMPI's explicit permission.
add_test(NAME mpi_optimize
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh ${MPIEXEC_EXECUTABLE} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(mpi_optimize PROPERTIES TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
hardpoint_test_scratch(mpi_optimize)
# Under scripts/check-sanitizers: OpenMPI is built without frame pointers, so the fast unwinder
# records only the first frame of its allocations (often in a plugin it has unloaded by exit);
# the full stack lets scripts/lsan-openmpi.supp match them by library name. No effect without ASan.
set_property(TEST mpi_optimize PROPERTY ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")

# Failure codes over MPI ranks (failure_codes_test.cpp), under mpirun -np 3; no test discovery,
# the binary only runs under mpirun.
add_executable(mpi_failure_codes_test failure_codes_test.cpp)
target_link_libraries(mpi_failure_codes_test PRIVATE hp_study hp_io GTest::gtest MPI::MPI_CXX)
target_include_directories(mpi_failure_codes_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(mpi_failure_codes_test PRIVATE HARDPOINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME mpi_failure_codes
         COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:mpi_failure_codes_test>)
set_tests_properties(mpi_failure_codes PROPERTIES TIMEOUT 120
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
hardpoint_test_scratch(mpi_failure_codes)
set_property(TEST mpi_failure_codes PROPERTY ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")

# Islands through the whole run (islands_test.sh says what is checked), under mpirun -np 2 and 4;
# Python's progress callback stops the run it resumes.
if(HARDPOINT_WITH_PYTHON)
add_test(NAME mpi_islands
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/islands_test.sh ${MPIEXEC_EXECUTABLE} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${Python_EXECUTABLE})
set_tests_properties(mpi_islands PROPERTIES TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
hardpoint_test_scratch(mpi_islands)
set_property(TEST mpi_islands PROPERTY ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
endif()
