cmake_minimum_required(VERSION 3.25)
project(hardpoint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# The CLI lands at build/hardpoint, the GA test-problem runner at build/ga-problems.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)   # the polish stage (study/polish.hpp), its C API
find_package(Threads REQUIRED)

# A consumer building hardpoint needs neither GoogleTest nor Google Benchmark. MPI and Python
# are on by default (scripts/setup installs them) and can be turned off; the hardpoint binary
# itself never links either.
option(HARDPOINT_BUILD_TESTS "Build the test suite (needs GoogleTest)" ${PROJECT_IS_TOP_LEVEL})
option(HARDPOINT_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(HARDPOINT_WITH_MPI "Build hardpoint-mpi, the optimizer over MPI ranks (needs an MPI, e.g. OpenMPI)" ON)
option(HARDPOINT_WITH_PYTHON "Build the hardpoint Python module (needs pybind11, Python 3 and numpy)" ON)
if(HARDPOINT_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
if(HARDPOINT_WITH_PYTHON)
  # Debian's interpreter, which has numpy and matches pybind11-dev, unless one is named: a
  # python3 earlier on PATH (pyenv, a venv) may have neither.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries go into the module
endif()
# Fuzzing (scripts/fuzz, clang): every library instrumented for libFuzzer, ASan and UBSan; the
# fuzz/ targets then link libFuzzer. Without it they are built with a replay main (fuzz/).
option(HARDPOINT_FUZZ "Build the fuzz targets with libFuzzer (clang only)" OFF)
if(HARDPOINT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Embed.cmake)     # hardpoint_embed: page scripts compiled into a library

# Libraries, innermost first: base (the error vocabulary) is below them all; kinematics and
# genetic know nothing of files or of each other.
add_subdirectory(base)         # the error vocabulary and the check of every number read
add_subdirectory(kinematics)   # compiled kinematics core
add_subdirectory(genetic)      # header-only genetic algorithm library
add_subdirectory(tire)         # Magic Formula tire model and load transfer
add_subdirectory(study)        # suspension optimization: kinematics + genetic; hp_run above io/
add_subdirectory(io)           # model, study and tire files; CSV and JSON output
add_subdirectory(report)       # SVG plots and HTML reports
add_subdirectory(studio)       # the design studio: a local web server and its page
add_subdirectory(cli)          # the hardpoint command
add_subdirectory(tools)        # ga-problems: the GA library on standard test problems
if(HARDPOINT_WITH_MPI)
  add_subdirectory(mpi)        # hardpoint-mpi: optimize with evaluations over MPI ranks
endif()
if(HARDPOINT_WITH_PYTHON)
  add_subdirectory(python)     # the hardpoint Python module: build/python/hardpoint*.so
endif()

# The same names inside the build as from find_package(hardpoint).
foreach(lib base kinematics genetic tire model_file io study run report)
  add_library(hardpoint::${lib} ALIAS hp_${lib})
endforeach()
# Their headers need C++20 (std::span, concepts): a consumer gets it with the targets, whatever
# its own CMAKE_CXX_STANDARD.
target_compile_features(hp_base INTERFACE cxx_std_20)
target_compile_features(hp_genetic INTERFACE cxx_std_20)
foreach(lib kinematics tire model_file)
  target_compile_features(hp_${lib} PUBLIC cxx_std_20)
endforeach()

# Install: the CLI and the libraries a C++ consumer builds on (kinematics, genetic, tire, the
# model-file reader), their headers under include/<library>/ (with base/, which they include),
# a CMake package (find_package(hardpoint)) and the Python module.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
foreach(lib base kinematics genetic tire model_file)
  set_target_properties(hp_${lib} PROPERTIES EXPORT_NAME ${lib})
endforeach()
install(TARGETS hardpoint)
install(TARGETS hp_base hp_kinematics hp_genetic hp_tire hp_model_file EXPORT hardpointTargets)
foreach(dir base kinematics genetic tire)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES io/model_file.hpp io/atomic_file.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/io)
if(HARDPOINT_WITH_PYTHON)
  # lib/python3.X/site-packages under the prefix: PYTHONPATH=<prefix>/lib/python3.X/site-packages.
  set(HARDPOINT_INSTALL_PYTHONDIR
      ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
      CACHE STRING "Where cmake --install puts the Python module, under the prefix")
  install(TARGETS hardpoint_python LIBRARY DESTINATION ${HARDPOINT_INSTALL_PYTHONDIR})
endif()
set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hardpoint)
install(EXPORT hardpointTargets NAMESPACE hardpoint:: DESTINATION ${package_dir})
configure_package_config_file(cmake/hardpointConfig.cmake.in hardpointConfig.cmake INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(hardpointConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hardpointConfig.cmake ${PROJECT_BINARY_DIR}/hardpointConfigVersion.cmake
        DESTINATION ${package_dir})

# Precompiled headers for the test programs (tests/CMakeLists.txt) speed up a build from
# scratch, as in CI; ccache, without extra settings, cannot cache what uses them, so they are
# off by default when a compiler launcher (ccache) is set (docs/install.md).
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(pch_default OFF)
else()
  set(pch_default ON)
endif()
option(HARDPOINT_PCH "Precompiled headers for the test programs" ${pch_default})
if(HARDPOINT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)   # fuzz targets for the model, study, .tir and run-directory readers
if(HARDPOINT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
