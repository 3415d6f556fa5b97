add_library(hp_kinematics STATIC compliance.cpp forces.cpp kc_rig.cpp linkage.cpp suspension.cpp five_link.cpp semi_trailing_arm.cpp solid_axle.cpp solid_axle_forces.cpp rocker.cpp tbar.cpp pitman_arm.cpp model.cpp solver.cpp motion.cpp channels.cpp registry.cpp sweep.cpp packaging.cpp symmetry.cpp drawing.cpp)
target_include_directories(hp_kinematics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hp_kinematics PUBLIC hp_base Eigen3::Eigen fmt::fmt)
