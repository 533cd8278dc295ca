# Nothing a run writes can be committed by accident (issue 32, item 4):
# runs pfem on an input with checkpoints and a rerun (so that .previous,
# the lock's absence, .finished, .run, .input.prm, .log, .columns.json,
# the CSV, VTU, PVD and checkpoints all exist), then asks git whether each
# file would be ignored had the run been started inside prm/ (where the
# root's "/*/" rule does not reach).
#   cmake -DPFEM=<pfem> -DINPUT=<prm> -DSOURCE=<repo> -DWORKDIR=<scratch>
#         -P run_files_ignored_test.cmake
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
foreach(_run 1 2)
  execute_process(COMMAND ${PFEM} ${INPUT}
    --set "Output/Directory=out" --set "Checkpoint/Interval=1"
    WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE _rc
    OUTPUT_QUIET ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "pfem failed (${_rc}):\n${_err}")
  endif()
endforeach()
file(GLOB_RECURSE _files RELATIVE ${WORKDIR} ${WORKDIR}/out/*)
list(LENGTH _files _n)
if(_n LESS 10)
  message(FATAL_ERROR "the run wrote only ${_n} files: ${_files}")
endif()
set(_exposed "")
foreach(_f IN LISTS _files)
  string(REGEX REPLACE "^out/" "prm/results/" _in_prm "${_f}")
  string(REGEX REPLACE "^out/" "prm/" _bare "${_f}")
  foreach(_path ${_in_prm} ${_bare})
    execute_process(COMMAND git -C ${SOURCE} check-ignore -q --no-index
      ${_path} RESULT_VARIABLE _ignored)
    if(NOT _ignored EQUAL 0)
      list(APPEND _exposed ${_path})
    endif()
  endforeach()
endforeach()
if(_exposed)
  message(FATAL_ERROR "files a run writes that git would commit: ${_exposed}")
endif()
message(STATUS "${_n} files of a run, all ignored: ${_files}")
