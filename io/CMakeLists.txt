# hp_model_file: the model file's reader and writer (and the one output writer it uses), a
# library of its own so that an installed hardpoint gives it to C++ consumers (docs/install.md).
add_library(hp_model_file STATIC model_file.cpp atomic_file.cpp)
target_include_directories(hp_model_file PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hp_model_file PUBLIC hp_base hp_kinematics yaml-cpp PRIVATE fmt::fmt)
add_library(hp_io STATIC forces_table.cpp kc_table.cpp load_case_file.cpp study_file.cpp run_dir.cpp run_dir_read.cpp table.cpp json_file.cpp
            exchange.cpp chrono_file.cpp adams_file.cpp point_table.cpp)
target_include_directories(hp_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hp_io PUBLIC hp_model_file hp_kinematics hp_study hp_tire yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
