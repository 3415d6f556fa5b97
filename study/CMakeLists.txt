add_library(hp_study STATIC study.cpp constraints.cpp infeasible.cpp sensitivity.cpp)
target_include_directories(hp_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hp_study PUBLIC hp_kinematics hp_genetic hp_tire fmt::fmt NLopt::nlopt)
# hp_run: the run's life cycle (study/run.hpp) over the study library and the run directory's
# files (io/), and the load cases (a file or a named case), for the CLI, hardpoint-mpi and the
# Python module.
add_library(hp_run STATIC run.cpp load_cases.cpp)
target_link_libraries(hp_run PUBLIC hp_study hp_io)
target_compile_definitions(hp_run PRIVATE HARDPOINT_VERSION="${PROJECT_VERSION}")
