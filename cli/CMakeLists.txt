# The thin command line: each subcommand parses its options and calls the libraries. The
# commands are one object library; hardpoint evaluates on threads, hardpoint-mpi (mpi/) over
# MPI ranks (cli/evaluation.hpp); the Python module (python/) runs optimize from it.
add_library(hp_cli OBJECT simulate_command.cpp optimize_command.cpp evaluate_command.cpp report_command.cpp tire_commands.cpp
            exchange_commands.cpp studio_command.cpp forces_command.cpp pick_command.cpp)
# One translation unit for them all: each includes CLI11 (header-only), whose code generation
# is most of their compile time.
set_target_properties(hp_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(hp_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hp_cli PUBLIC HARDPOINT_VERSION="${PROJECT_VERSION}")
target_link_libraries(hp_cli PUBLIC hp_run hp_io hp_study hp_report hp_studio hp_tire CLI11::CLI11 fmt::fmt Threads::Threads)
# main(), compiled once for both executables.
add_library(hp_cli_main OBJECT main.cpp)
target_link_libraries(hp_cli_main PRIVATE hp_cli)
add_executable(hardpoint thread_evaluation.cpp)
target_link_libraries(hardpoint PRIVATE hp_cli_main hp_cli)
