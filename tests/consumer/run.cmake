# cmake -DBUILD=<hardpoint build> -DSOURCE=<this folder> -DWORK=<scratch> -DMODEL=<gt3.yaml>
#       [-DPYTHON=<interpreter> -DPYTHONDIR=<site-packages under the prefix>] -P run.cmake
# Installs hardpoint into WORK/prefix, builds the consumer against it, and runs it on MODEL;
# with PYTHON, imports the installed Python module from the prefix and reads MODEL with it.
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix)
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/consumer ${MODEL})
if(PYTHON)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/prefix/${PYTHONDIR} ${PYTHON} -c
      "import hardpoint; assert hardpoint.__file__.startswith('${WORK}/prefix/'), hardpoint.__file__; print('installed module', hardpoint.__file__, hardpoint.Model.load('${MODEL}').name)")
endif()
