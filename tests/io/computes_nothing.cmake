# Script mode (tests/io/CMakeLists.txt): fails when io/'s libraries (LIBS, ";"-separated) call
# any of the entry points that compute (sweeps and solves, forces, the K&C rig, a drawing's
# geometry, a study's evaluations, sensitivities, the best design): io/ reads and writes what
# the libraries computed (README, "Layout"). NM is the toolchain's nm.
set(computing
    "hardpoint::(run_sweep|static_geometry|geometry_at|car_forces|axle_forces|corner_forces|kc_rig|corner_geometry)\\("
    "hardpoint::(solve_[a-z_]+|SolveReport::solve[a-z_]*)\\("
    "hardpoint::study::(sensitivity|best_design|run_results|run)\\("
    "hardpoint::study::StudyProblem::(evaluate|curves|constraint_values|constraint_value|sweep_all|fitness|failure|violated_most|design|packaging_violations)\\(")
if(NOT LIBS)
  message(FATAL_ERROR "give -DLIBS=the libraries to check")
endif()
set(found "")
foreach(lib ${LIBS})
  execute_process(COMMAND ${NM} -C -u ${lib} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} -C -u ${lib} failed (${rc})")
  endif()
  string(REPLACE "\n" ";" lines "${symbols}")
  foreach(line ${lines})
    foreach(pattern ${computing})
      if(line MATCHES "${pattern}")
        string(STRIP "${line}" line)
        string(APPEND found "\n  ${lib}: ${line}")
      endif()
    endforeach()
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "io/ calls the libraries that compute; hand it the results instead:${found}")
endif()
message(STATUS "io/ computes nothing: none of its undefined symbols is a computing entry point")
