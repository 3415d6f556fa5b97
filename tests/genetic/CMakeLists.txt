hardpoint_add_test(genetic_tests
  region_test.cpp operators_test.cpp ranking_test.cpp run_test.cpp problems_test.cpp nsga3_test.cpp islands_test.cpp
  constraints_test.cpp)
target_link_libraries(genetic_tests PRIVATE hp_genetic)
