# The Python module's unittest suite and the plotting example, on the interpreter the module
# was built for.
set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "HARDPOINT_BINARY_DIR=${PROJECT_BINARY_DIR}"
               "HARDPOINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg")
add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m unittest -v test_hardpoint
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set(figure ${PROJECT_BINARY_DIR}/python-example/camber_toe.png)
add_test(NAME python_example
         COMMAND sh -c "rm -f '${figure}' && mkdir -p '${PROJECT_BINARY_DIR}/python-example' && \
                       '${Python_EXECUTABLE}' '${PROJECT_SOURCE_DIR}/examples/python/camber_toe.py' '${figure}' && test -s '${figure}'")
set_tests_properties(python_module python_example PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 120)
hardpoint_test_scratch(python_module python_example)
