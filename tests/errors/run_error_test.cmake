# Runs pfem on one bad-input case and checks how it fails (CMake script mode,
# no other interpreter needed):
#
#   cmake -DPFEM=<pfem> -DCASE=<dir>/<name>.expected -DWORKDIR=<scratch>
#         [-DMPIEXEC=<mpirun>] -P run_error_test.cmake
#
# <name>.expected holds one directive a line ('#' starts a comment line):
#   args: <arguments>    pfem's command line (default: <dir>/<name>.prm);
#                        @DIR@ stands for <dir>
#   mpirun: N            run under MPIEXEC -np N
#   exit: N              the exit status pfem must return
#   stderr: <regex>      stderr must match (CMake regex; every such line)
#   stdout: <regex>      stdout must match
#   not-stderr: <regex>  stderr must not match
#   not-stdout: <regex>  stdout must not match
#   link: <path> <target>  before the run, <path> (in the scratch directory)
#                        is a symbolic link to <target> (e.g. /dev/full)
#   write: <path> <text> before the run, <path> holds <text> (\\n: a new
#                        line; @HOST@ and @PID@: this host and a live pid)
#   absent: <path>       after the run, <path> must not exist
#   present: <path>      after the run, <path> must exist
# The scratch directory is emptied before every run.
# Whatever the case, stderr must show no crash and no raw deal.II exception
# text (stack trace, "An error occurred", std::terminate, signals), and pfem
# must end within 60 s (a hang fails).
foreach(_v PFEM CASE WORKDIR)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "run_error_test.cmake: -D${_v}=... is missing")
  endif()
endforeach()

get_filename_component(_dir ${CASE} DIRECTORY)
get_filename_component(_name ${CASE} NAME_WE)
set(_args "${_dir}/${_name}.prm")
set(_mpirun 0)
set(_exit "")
set(_stderr_regexes)
set(_stdout_regexes)
set(_links)
set(_writes)
set(_absent)
set(_present)
set(_not_stdout_regexes)
set(_not_stderr_regexes
  "Stacktrace" "An error occurred in line" "terminate called"
  "Segmentation fault" "Aborted" "signal [0-9]+")

file(STRINGS ${CASE} _lines)
foreach(_line IN LISTS _lines)
  if(_line MATCHES "^[ \t]*#" OR _line MATCHES "^[ \t]*$")
    continue()
  elseif(_line MATCHES "^args:(.*)$")
    string(STRIP "${CMAKE_MATCH_1}" _a)
    separate_arguments(_args UNIX_COMMAND "${_a}")
  elseif(_line MATCHES "^mpirun:[ \t]*([0-9]+)[ \t]*$")
    set(_mpirun ${CMAKE_MATCH_1})
  elseif(_line MATCHES "^exit:[ \t]*([0-9]+)[ \t]*$")
    set(_exit ${CMAKE_MATCH_1})
  elseif(_line MATCHES "^stderr:[ \t]*(.*)$")
    list(APPEND _stderr_regexes "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^stdout:[ \t]*(.*)$")
    list(APPEND _stdout_regexes "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^not-stderr:[ \t]*(.*)$")
    list(APPEND _not_stderr_regexes "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^not-stdout:[ \t]*(.*)$")
    list(APPEND _not_stdout_regexes "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^link:[ \t]*([^ \t]+)[ \t]+([^ \t]+)[ \t]*$")
    list(APPEND _links "${CMAKE_MATCH_1}|${CMAKE_MATCH_2}")
  elseif(_line MATCHES "^write:[ \t]*([^ \t]+)[ \t]+(.*)$")
    list(APPEND _writes "${CMAKE_MATCH_1}|${CMAKE_MATCH_2}")
  elseif(_line MATCHES "^absent:[ \t]*([^ \t]+)[ \t]*$")
    list(APPEND _absent "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^present:[ \t]*([^ \t]+)[ \t]*$")
    list(APPEND _present "${CMAKE_MATCH_1}")
  else()
    message(FATAL_ERROR "${CASE}: cannot read the line '${_line}'")
  endif()
endforeach()
if(_exit STREQUAL "")
  message(FATAL_ERROR "${CASE}: no 'exit:' line")
endif()

string(REPLACE "@DIR@" "${_dir}" _args "${_args}")
set(_command ${PFEM} ${_args})
if(_mpirun GREATER 0)
  if(NOT MPIEXEC)
    message(FATAL_ERROR "${CASE}: needs mpirun, but -DMPIEXEC is not set")
  endif()
  set(_command ${MPIEXEC} -np ${_mpirun} ${_command})
endif()

file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
foreach(_l IN LISTS _links)
  string(REPLACE "|" ";" _pair "${_l}")
  list(GET _pair 0 _path)
  list(GET _pair 1 _target)
  get_filename_component(_parent ${WORKDIR}/${_path} DIRECTORY)
  file(MAKE_DIRECTORY ${_parent})
  file(CREATE_LINK ${_target} ${WORKDIR}/${_path} SYMBOLIC)
endforeach()
cmake_host_system_information(RESULT _host QUERY HOSTNAME)
foreach(_w IN LISTS _writes)
  string(FIND "${_w}" "|" _bar)
  string(SUBSTRING "${_w}" 0 ${_bar} _path)
  math(EXPR _bar "${_bar} + 1")
  string(SUBSTRING "${_w}" ${_bar} -1 _text)
  string(REPLACE "\\n" "\n" _text "${_text}")
  string(REPLACE "@HOST@" "${_host}" _text "${_text}")
  # a process that lives as long as the test: the CMake running it
  if(_text MATCHES "@PID@")
    execute_process(COMMAND sh -c "echo $PPID" OUTPUT_VARIABLE _pid
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(REPLACE "@PID@" "${_pid}" _text "${_text}")
  endif()
  file(WRITE ${WORKDIR}/${_path} "${_text}")
endforeach()
execute_process(COMMAND ${_command}
  WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE _rc
  OUTPUT_VARIABLE _out
  ERROR_VARIABLE _err
  TIMEOUT 60)

set(_failures "")
if(NOT "${_rc}" STREQUAL "${_exit}")
  string(APPEND _failures "  exit status '${_rc}', expected ${_exit}\n")
endif()
foreach(_re IN LISTS _stderr_regexes)
  if(NOT _err MATCHES "${_re}")
    string(APPEND _failures "  stderr does not match '${_re}'\n")
  endif()
endforeach()
foreach(_re IN LISTS _stdout_regexes)
  if(NOT _out MATCHES "${_re}")
    string(APPEND _failures "  stdout does not match '${_re}'\n")
  endif()
endforeach()
foreach(_re IN LISTS _not_stderr_regexes)
  if(_err MATCHES "${_re}")
    string(APPEND _failures "  stderr matches '${_re}', which it must not\n")
  endif()
endforeach()
foreach(_re IN LISTS _not_stdout_regexes)
  if(_out MATCHES "${_re}")
    string(APPEND _failures "  stdout matches '${_re}', which it must not\n")
  endif()
endforeach()

foreach(_p IN LISTS _absent)
  if(EXISTS ${WORKDIR}/${_p})
    string(APPEND _failures "  ${_p} exists after the run, and must not\n")
  endif()
endforeach()
foreach(_p IN LISTS _present)
  if(NOT EXISTS ${WORKDIR}/${_p})
    string(APPEND _failures "  ${_p} does not exist after the run\n")
  endif()
endforeach()

string(REPLACE ";" " " _shown "${_command}")
if(NOT _failures STREQUAL "")
  message(FATAL_ERROR "${_name}: ${_shown}\n${_failures}"
    "--- stderr:\n${_err}--- stdout (first 2000 characters):\n"
    "${_out}")
endif()
message(STATUS "${_name}: exit ${_rc} as expected; stderr:\n${_err}")
