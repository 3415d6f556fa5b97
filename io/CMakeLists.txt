add_library(hp_io STATIC forces_table.cpp kc_table.cpp load_case_file.cpp model_file.cpp study_file.cpp run_dir.cpp run_dir_read.cpp geometry.cpp table.cpp atomic_file.cpp
            exchange.cpp chrono_file.cpp adams_file.cpp point_table.cpp)
target_include_directories(hp_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hp_io PUBLIC hp_kinematics hp_study hp_tire yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
