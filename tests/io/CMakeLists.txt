hardpoint_add_test(io_tests atomic_file_test.cpp exchange_test.cpp)
target_link_libraries(io_tests PRIVATE hp_io)
hardpoint_add_test(cli_exit_status_tests exit_status_test.cpp)
add_dependencies(cli_exit_status_tests hardpoint)
hardpoint_add_test(run_dir_tests run_dir_test.cpp)
target_link_libraries(run_dir_tests PRIVATE hp_io)
add_dependencies(run_dir_tests hardpoint)
add_dependencies(io_tests hardpoint)  # exchange_test runs `hardpoint import`
hardpoint_add_test(read_input_tests read_input_test.cpp)
target_link_libraries(read_input_tests PRIVATE hp_io)
# io/ writes what the libraries computed and computes nothing itself (a link-level fact).
add_test(NAME io_computes_nothing
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBS=$<TARGET_FILE:hp_io>;$<TARGET_FILE:hp_model_file>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/computes_nothing.cmake)
