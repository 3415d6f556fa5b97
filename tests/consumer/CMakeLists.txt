# A project outside hardpoint's build: finds the installed package and links its libraries. It
# sets no C++ standard of its own: the targets bring C++20.
cmake_minimum_required(VERSION 3.25)
project(hardpoint_consumer LANGUAGES CXX)
find_package(hardpoint 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hardpoint::kinematics hardpoint::genetic hardpoint::tire hardpoint::model_file)
