# hp_tire: .tir reader, Magic Formula pure lateral force, peak searches and targets, and the
# steady-state load transfer. Knows nothing of the kinematics or of model files.
add_library(hp_tire
  tir_file.cpp
  magic_formula.cpp
  peaks.cpp
  load_transfer.cpp)
target_include_directories(hp_tire PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hp_tire PUBLIC hp_base PRIVATE fmt::fmt)
