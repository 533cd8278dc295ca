# The files that say what a run was: its log (<base>.log) is its screen
# output, and the re-runnable copy of its input (<base>.input.prm): run INPUT with
# a --set into WORKDIR/first, run the copy it wrote into WORKDIR/second, and
# require the same fingerprint of the inputs (<base>.run: every entry that
# defines the results, and the content of each mesh file, which the copy
# names by absolute path) and the same end-of-run report (steps, energies,
# reactions, monitors: printed to 8 digits).
#   cmake -DPFEM=<pfem> -DINPUT=<prm> -DBASE=<base name> -DWORKDIR=<dir> -P ...
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
function(run_pfem _out)
  execute_process(COMMAND ${PFEM} ${ARGN}
    WORKING_DIRECTORY "${WORKDIR}"
    OUTPUT_VARIABLE _stdout ERROR_VARIABLE _stderr RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "FAILED: pfem ${ARGN} exited with ${_rc}:\n${_stderr}")
  endif()
  set(${_out}_stdout "${_stdout}" PARENT_SCOPE)
  # the report: the lines after "done:" (the step lines carry timings)
  string(FIND "${_stdout}" "done:" _at)
  if(_at LESS 0)
    message(FATAL_ERROR "FAILED: pfem ${ARGN} printed no 'done:' line")
  endif()
  string(SUBSTRING "${_stdout}" ${_at} -1 _report)
  # the output line names the directory
  string(REGEX REPLACE "output: [^\n]*" "" _report "${_report}")
  set(${_out} "${_report}" PARENT_SCOPE)
endfunction()

run_pfem(_first "${INPUT}" --set "Time/End time=0.4"
  --set "Output/Directory=first" --set "Output/Write VTU=false")
# the run's log is what it printed
file(READ "${WORKDIR}/first/${BASE}.log" _log)
if(NOT _log STREQUAL _first_stdout)
  message(FATAL_ERROR "FAILED: ${BASE}.log is not the run's screen output")
endif()
set(_copy "${WORKDIR}/first/${BASE}.input.prm")
if(NOT EXISTS "${_copy}")
  message(FATAL_ERROR "FAILED: the run wrote no ${_copy}")
endif()
file(READ "${_copy}" _text)
if(NOT _text MATCHES "set End time *= 0.4")
  message(FATAL_ERROR "FAILED: the copy does not hold the --set value")
endif()
run_pfem(_second "${_copy}" --set "Output/Directory=second")
file(READ "${WORKDIR}/first/${BASE}.run" _run1)
file(READ "${WORKDIR}/second/${BASE}.run" _run2)
# the mesh files' names differ (relative there, absolute in the copy); their
# contents (the "(content)" lines) must not
foreach(_r _run1 _run2)
  string(REGEX REPLACE "[^\n]*/Mesh file = [^\n]*\n" "" ${_r} "${${_r}}")
endforeach()
if(NOT _run1 MATCHES "Mesh file \\(content\\)")
  message(FATAL_ERROR "FAILED: the fingerprint has no mesh file content")
endif()
if(NOT _run1 STREQUAL _run2)
  message(FATAL_ERROR "FAILED: the copy's run has another fingerprint")
endif()
if(NOT _first STREQUAL _second)
  message(FATAL_ERROR "FAILED: the reports differ:\n${_first}\n---\n${_second}")
endif()
message(STATUS "input copy: same fingerprint and report\n${_first}")
