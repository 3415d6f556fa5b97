include(GoogleTest)
# One folder per library; each defines its test executables with hardpoint_add_test.
function(hardpoint_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    HARDPOINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HARDPOINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
add_subdirectory(kinematics)
add_subdirectory(genetic)
add_subdirectory(tire)
add_subdirectory(report)
add_subdirectory(study)
add_subdirectory(io)
