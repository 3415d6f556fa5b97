add_library(hp_study STATIC study.cpp constraints.cpp infeasible.cpp sensitivity.cpp)
target_include_directories(hp_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hp_study PUBLIC hp_kinematics hp_genetic fmt::fmt NLopt::nlopt)
