hardpoint_add_test(io_tests exchange_test.cpp)
target_link_libraries(io_tests PRIVATE hp_io)
