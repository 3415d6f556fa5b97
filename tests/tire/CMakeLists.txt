hardpoint_add_test(tire_tests
  tir_file_test.cpp
  magic_formula_test.cpp
  peaks_test.cpp
  load_transfer_test.cpp)
target_link_libraries(tire_tests PRIVATE hp_tire)

# The commands, built from the CLI's source file as the hardpoint executable builds them.
hardpoint_add_test(tire_cli_tests cli_test.cpp ${PROJECT_SOURCE_DIR}/cli/tire_commands.cpp)
target_link_libraries(tire_cli_tests PRIVATE hp_tire hp_io hp_run hp_report CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
