# Runner of a tutorial's ctest (cmake -P): runs the program, fails when it
# exits non-zero or prints FAILED, and checks its results page against the
# run: the block of doc/results.md that follows the line
#   <!-- ctest output -->
# must be the program's own output (the lines from the block's first line
# on, as many as the block has), compared number by number with numdiff
# (relative 1e-6: the page's digits are the run's, not a retyped
# approximation; the ctest runs are deterministic).
#   cmake -DPROGRAM=<exe> -DPAGE=<results.md> -DNUMDIFF=<numdiff>
#         -DWORKDIR=<dir> [-DARGS=<arg>|<arg>|...] -P run_tutorial_test.cmake
# (ARGS: the program's arguments, separated by '|': a page about an input
# runs pfem on it, doc/howto-cutting.md.)
cmake_minimum_required(VERSION 3.16)
foreach(_v PROGRAM PAGE NUMDIFF WORKDIR)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "run_tutorial_test.cmake: -D${_v}= is missing")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORKDIR})
set(_args "")
if(DEFINED ARGS)
  string(REPLACE "|" ";" _args "${ARGS}")
endif()
execute_process(COMMAND ${PROGRAM} ${_args}
  WORKING_DIRECTORY ${WORKDIR}
  OUTPUT_VARIABLE _out ERROR_VARIABLE _err RESULT_VARIABLE _rc)
message("${_out}")
if(NOT _rc EQUAL 0 OR _out MATCHES "FAILED")
  message(FATAL_ERROR "the program failed (exit ${_rc}):\n${_err}")
endif()

# the page's block
file(STRINGS ${PAGE} _page)
set(_in_block FALSE)
set(_seen_mark FALSE)
set(_block "")
foreach(_line IN LISTS _page)
  if(_in_block)
    if(_line MATCHES "^```")
      break()
    endif()
    list(APPEND _block "${_line}")
  elseif(_seen_mark AND _line MATCHES "^```")
    set(_in_block TRUE)
  elseif(_line MATCHES "<!-- ctest output -->")
    set(_seen_mark TRUE)
  endif()
endforeach()
list(LENGTH _block _n)
if(_n EQUAL 0)
  message(FATAL_ERROR "${PAGE} has no block after '<!-- ctest output -->'")
endif()
list(GET _block 0 _first)

# the same lines of the run
string(REPLACE ";" "\\;" _out "${_out}")
string(REPLACE "\n" ";" _lines "${_out}")
set(_run "")
set(_taking FALSE)
foreach(_line IN LISTS _lines)
  if(NOT _taking AND _line STREQUAL _first)
    set(_taking TRUE)
  endif()
  if(_taking)
    list(LENGTH _run _k)
    if(_k EQUAL _n)
      break()
    endif()
    list(APPEND _run "${_line}")
  endif()
endforeach()
if(NOT _taking)
  message(FATAL_ERROR "the run did not print the page's first line\n  "
    "${_first}\nso ${PAGE} is stale: replace its block with the run's output")
endif()
string(REPLACE ";" "\n" _block_text "${_block}")
string(REPLACE ";" "\n" _run_text "${_run}")
file(WRITE ${WORKDIR}/page.txt "${_block_text}\n")
file(WRITE ${WORKDIR}/run.txt "${_run_text}\n")
execute_process(COMMAND ${NUMDIFF} -q -a 1e-12 -r 1e-6 -s " \t\n,()=:/"
  ${WORKDIR}/page.txt ${WORKDIR}/run.txt
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _d ERROR_VARIABLE _d)
if(NOT _rc EQUAL 0)
  execute_process(COMMAND ${NUMDIFF} -a 1e-12 -r 1e-6 -s " \t\n,()=:/"
    ${WORKDIR}/page.txt ${WORKDIR}/run.txt OUTPUT_VARIABLE _d ERROR_VARIABLE _d)
  message(FATAL_ERROR "${PAGE} is stale: its block differs from the run "
    "(${WORKDIR}/page.txt, run.txt):\n${_d}")
endif()
message(STATUS "${PAGE}: its ${_n} lines are the run's")
