# The hardpoint Python module, build/python/hardpoint*.so (docs/python.md): import it with
# PYTHONPATH=build/python. It runs optimize through the study library's run (study/run.hpp).
pybind11_add_module(hardpoint_python MODULE NO_EXTRAS module.cpp)
set_target_properties(hardpoint_python PROPERTIES OUTPUT_NAME hardpoint LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(hardpoint_python PRIVATE hp_run)
target_compile_definitions(hardpoint_python PRIVATE HARDPOINT_VERSION="${PROJECT_VERSION}")
