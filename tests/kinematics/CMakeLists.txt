hardpoint_add_test(kinematics_tests closed_form_test.cpp invariants_test.cpp conventions_test.cpp
  linkage_test.cpp registry_test.cpp symmetry_test.cpp instant_axis_test.cpp rates_test.cpp rocker_test.cpp
  steering_ratio_test.cpp pitman_arm_test.cpp forces_test.cpp compliance_test.cpp packaging_test.cpp five_link_test.cpp solid_axle_test.cpp)
target_link_libraries(kinematics_tests PRIVATE hp_kinematics hp_io)
hardpoint_add_test(cli_bad_input_tests bad_input_test.cpp forces_cli_test.cpp)
add_dependencies(cli_bad_input_tests hardpoint)
