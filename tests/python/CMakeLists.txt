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
# Study for outside optimizers and the Model's edges; a Model swept in threads while another
# assigns its points (scripts/check-sanitizers runs it under ASan); scipy's differential
# evolution example, briefly.
add_test(NAME python_study COMMAND ${Python_EXECUTABLE} -m unittest -v test_study WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_threads COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/threads_race.py)
add_test(NAME python_differential_evolution
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/differential_evolution.py
                 ${PROJECT_SOURCE_DIR}/examples/parametric/run01.yaml ${HARDPOINT_TEST_TMP}/best-de.yaml 5)
set_tests_properties(python_module python_example python_study python_threads python_differential_evolution
                     PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 120)
hardpoint_test_scratch(python_module python_example python_study python_threads python_differential_evolution)
# pip install . into a fresh venv (pip_install.sh), reusing this build.
add_test(NAME python_pip COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                 ${Python_EXECUTABLE})
set_tests_properties(python_pip PROPERTIES TIMEOUT 300)
hardpoint_test_scratch(python_pip)
