hardpoint_add_test(io_tests atomic_file_test.cpp exchange_test.cpp)
target_link_libraries(io_tests PRIVATE hp_io)
hardpoint_add_test(cli_exit_status_tests exit_status_test.cpp)
add_dependencies(cli_exit_status_tests hardpoint)
hardpoint_add_test(run_dir_tests run_dir_test.cpp)
target_link_libraries(run_dir_tests PRIVATE hp_io)
add_dependencies(run_dir_tests hardpoint)
add_dependencies(io_tests hardpoint)  # exchange_test runs `hardpoint import`
