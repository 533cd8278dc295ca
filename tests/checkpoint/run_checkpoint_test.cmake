# Runner of one checkpoint test (cmake -P; no Python in CI):
#   -DPFEM=... -DMPIEXEC=... -DNUMDIFF=... -DPRM=<input> -DWORKDIR=<scratch>
#   -DCASE=<case> [-DEND=<s>] [-DHALF=<s>]
# Every pfem run gets its own working directory under WORKDIR (the input's
# Output/Directory is relative to it). The cases:
#   exact_rest         exact_1 with rest_contact_2d.prm (two bodies held at
#                      the rest distance taken at t = 0: Contact/Initial
#                      closure = rest, a part of the run state).
#   exact_carry        exact_1 with restart_carry_2d.prm (Meshing/Carry
#                      states of an unchanged mesh = true).
#   exact_1, exact_2   run to END uninterrupted; run to HALF, then --resume
#                      to END, on 1 (2) ranks: the final checkpoints must be
#                      byte-identical (the whole state: every particle
#                      field, the mesh, the counters), and the summary lines
#                      and the CSV (less its wall-time columns: every row,
#                      so no duplicate and no gap) identical text; the PVD
#                      lists the records of both parts.
#   ranks_2_1, ranks_1_2  the checkpoint is written on 2 (1) ranks and
#                      resumed on 1 (2); compared with the uninterrupted
#                      run on the resuming rank count by numdiff with
#                      -a 1e-6 -r 1e-8 (the 1- and 2-rank solves differ
#                      within the Newton tolerance, 1e-8 of the residual:
#                      a reaction component of 0.65 N beside 23025 N
#                      differs in its 8th digit; the app tests' expected
#                      outputs are compared more strictly, tests/numdiff.in).
#   truncated          a checkpoint cut to half its length is refused
#                      ("is unreadable"), exit status 1, no step taken.
#   corrupt            a checkpoint with overwritten bytes in its middle is
#                      refused ("is unreadable": the datasets carry
#                      Fletcher-32 checksums).
#   incompatible       a checkpoint of another model (other body name) is
#                      refused ("is incompatible").
#   another_run        a checkpoint of the same model written by a run
#                      with another Young's modulus (or spacing) is refused
#                      ("was written by another run: entry ... Young's
#                      modulus"), naming the entry, exit status 1.
#   staged             the same with Checkpoint/Resume with changed input =
#                      true: resumed, and the header names the difference.
#   end_before         --resume with an End time before the checkpoint's
#                      time: refused (exit 2, the entry and its line).
#   smaller_step       --resume with a smaller Time step: the run continues
#                      with it (10 more steps of half the size).
#   leftover_tmp       a checkpoint.tmp.h5 left by a run killed while
#                      writing is ignored: the previous checkpoint resumes
#                      and the result is that of the uninterrupted run.
#   no_checkpoint      --resume with no checkpoint: a clear error, exit 1.
#   mid_run            resume a finished run of LAST_STEP steps from its
#                      checkpoint of step RESUME_STEP, with the CSV rows of
#                      the later steps present: they are dropped, and the
#                      run ends as the uninterrupted one (byte-identical
#                      final checkpoint). Inputs time_step_cut_2d.prm (cut
#                      time steps) and plain_fem_2d.prm (Remesh = false).
#   wall_time          'Interval = 0', 'Wall time interval' tiny: a
#                      checkpoint after every step, of which only the two
#                      newest (steps 9 and 10) are kept.
#   signal             SIGTERM during the run: a checkpoint, exit status 3,
#                      and the resumed run ends as the uninterrupted one.
#   signal_mpi         the same on 2 ranks, with SIGUSR1 sent to mpirun.
#   signal_mpi_term    the same with SIGTERM sent to scripts/pfem-mpirun
#                      (-DPFEM_MPIRUN), which forwards it to mpirun as
#                      SIGUSR1: exit status 3.
#   signal_mid_step    SIGTERM during the first step of a slow run: the
#                      step is abandoned and step 0 checkpointed at once
#                      (Stop at a signal = at once); resumed, the run ends
#                      as the uninterrupted one (byte-identical).
#   signal_after_step  the same with Stop at a signal = after the step:
#                      step 1 is finished and checkpointed.
#   excavation_1, excavation_2  on 1 (2) ranks, pick_groove_2d.prm
#                      (LAST_STEP steps): the run stops where particles
#                      are flagged for removal (the wear and excavation
#                      module's state between two steps); summary (with
#                      the wear and excavation report) and CSV compared
#                      by numdiff as for ranks_2_1 (see the case).
cmake_minimum_required(VERSION 3.16)
foreach(_v PFEM MPIEXEC NUMDIFF PRM WORKDIR CASE)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "run_checkpoint_test.cmake: -D${_v}= is missing")
  endif()
endforeach()
if(NOT DEFINED END)
  set(END 0.05)
endif()
if(NOT DEFINED HALF)
  set(HALF 0.025)
endif()

file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
file(READ ${PRM} _input)

# write <WORKDIR>/<name>.prm: the input with End time = <end>
function(make_input _name _end)
  string(REGEX REPLACE "set End time *= *[^\n]*" "set End time = ${_end}"
         _text "${_input}")
  if(ARGN)
    string(REPLACE "= block" "= ${ARGN}" _text "${_text}")
  endif()
  file(WRITE ${WORKDIR}/${_name}.prm "${_text}")
endfunction()

# write <WORKDIR>/<name>.prm: <base>.prm with the regex <from> replaced
function(edit_input _name _base _from _to)
  file(READ ${WORKDIR}/${_base}.prm _text)
  string(REGEX REPLACE "${_from}" "${_to}" _text "${_text}")
  file(WRITE ${WORKDIR}/${_name}.prm "${_text}")
endfunction()

# run pfem on <np> ranks (0: without mpirun) in <WORKDIR>/<dir>; sets
# <dir>_out, <dir>_err, <dir>_rc in the caller
function(run_pfem _dir _np _input)
  file(MAKE_DIRECTORY ${WORKDIR}/${_dir})
  if(_np GREATER 0)
    set(_cmd ${MPIEXEC} -np ${_np} ${PFEM})
  else()
    set(_cmd ${PFEM})
  endif()
  execute_process(COMMAND ${_cmd} ${WORKDIR}/${_input}.prm ${ARGN}
    WORKING_DIRECTORY ${WORKDIR}/${_dir}
    OUTPUT_VARIABLE _out ERROR_VARIABLE _err RESULT_VARIABLE _rc
    TIMEOUT 60)
  file(WRITE ${WORKDIR}/${_dir}/stdout.txt "${_out}")
  set(${_dir}_out "${_out}" PARENT_SCOPE)
  set(${_dir}_err "${_err}" PARENT_SCOPE)
  set(${_dir}_rc "${_rc}" PARENT_SCOPE)
endfunction()

function(expect_rc _dir _rc)
  if(NOT "${${_dir}_rc}" STREQUAL "${_rc}")
    message(FATAL_ERROR "run '${_dir}' exited with '${${_dir}_rc}', "
      "expected ${_rc}\nstdout:\n${${_dir}_out}\nstderr:\n${${_dir}_err}")
  endif()
endfunction()

# the summary printed at the end (lines done/energy/reaction/monitor)
function(summary_of _dir _var)
  string(REGEX MATCHALL
         "(done|energy|reaction|monitor|wear and|  volume|tool)[^\n]*\n"
         _lines
         "${${_dir}_out}")
  string(REPLACE ";" "" _lines "${_lines}")
  if(_lines STREQUAL "")
    message(FATAL_ERROR "run '${_dir}' printed no summary:\n${${_dir}_out}")
  endif()
  set(${_var} "${_lines}" PARENT_SCOPE)
endfunction()

# the CSV without its last six (wall-time) columns
# The CSV less the columns that describe how the run went rather than its
# result: the wall times (*_time) and fe_space_reused (a resumed run builds
# its first FE space anew where the uninterrupted one moved the last one;
# the space, and so the result, is the same).
function(csv_of _dir _var)
  file(STRINGS ${WORKDIR}/${_dir}/results/solution.csv _rows)
  set(_text "")
  set(_keep "")
  foreach(_row IN LISTS _rows)
    string(REPLACE "," ";" _fields "${_row}")
    if(NOT _keep)
      set(_i 0)
      foreach(_name IN LISTS _fields)
        if(NOT _name MATCHES "_time$" AND NOT _name STREQUAL "fe_space_reused")
          list(APPEND _keep ${_i})
        endif()
        math(EXPR _i "${_i} + 1")
      endforeach()
    endif()
    list(GET _fields ${_keep} _fields)
    string(REPLACE ";" "," _row "${_fields}")
    string(APPEND _text "${_row}\n")
  endforeach()
  set(${_var} "${_text}" PARENT_SCOPE)
endfunction()

function(expect_same_text _what _a _b)
  if(NOT "${_a}" STREQUAL "${_b}")
    message(FATAL_ERROR "${_what} differ:\n--- uninterrupted\n${_a}\n"
      "--- resumed\n${_b}")
  endif()
endfunction()

function(expect_numdiff _what _a _b)
  file(WRITE ${WORKDIR}/${_what}.a "${_a}")
  file(WRITE ${WORKDIR}/${_what}.b "${_b}")
  execute_process(COMMAND ${NUMDIFF} -q -a 1e-6 -r 1e-8 -s " \t\n,()"
    ${WORKDIR}/${_what}.a ${WORKDIR}/${_what}.b RESULT_VARIABLE _rc
    OUTPUT_VARIABLE _o ERROR_VARIABLE _o)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${_what} differ beyond round-off:\n--- "
      "uninterrupted\n${_a}\n--- resumed\n${_b}\n${_o}")
  endif()
endfunction()

# full: uninterrupted; part: stopped at HALF, then resumed to END
function(full_and_resumed _np_full _np_half _np_resume)
  make_input(full ${END})
  make_input(half ${HALF})
  run_pfem(full ${_np_full} full)
  expect_rc(full 0)
  run_pfem(part ${_np_half} half)
  expect_rc(part 0)
  set(part_half_out "${part_out}" PARENT_SCOPE)
  run_pfem(part ${_np_resume} full --resume)
  expect_rc(part 0)
  foreach(_v full_out part_out)
    set(${_v} "${${_v}}" PARENT_SCOPE)
  endforeach()
endfunction()

function(check_equivalence _exact _last_step)
  summary_of(full _a)
  summary_of(part _b)
  csv_of(full _ca)
  csv_of(part _cb)
  if(_exact)
    expect_same_text("the summaries" "${_a}" "${_b}")
    expect_same_text("the CSV time series" "${_ca}" "${_cb}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
      ${WORKDIR}/full/results/checkpoint-${_last_step}.h5
      ${WORKDIR}/part/results/checkpoint-${_last_step}.h5
      RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "the final checkpoints (the whole state) differ")
    endif()
    if(EXISTS ${WORKDIR}/full/results/solution.pvd)
      file(READ ${WORKDIR}/full/results/solution.pvd _pa)
      file(READ ${WORKDIR}/part/results/solution.pvd _pb)
      expect_same_text("the PVD indexes" "${_pa}" "${_pb}")
    endif()
  else()
    expect_numdiff(summary "${_a}" "${_b}")
    expect_numdiff(csv "${_ca}" "${_cb}")
  endif()
  message(STATUS "resumed run = uninterrupted run:\n${_b}")
endfunction()

if(CASE STREQUAL "exact_1" OR CASE STREQUAL "exact_carry" OR
   CASE STREQUAL "exact_rest")
  full_and_resumed(0 0 0)
  check_equivalence(TRUE 10)
elseif(CASE STREQUAL "exact_2")
  full_and_resumed(2 2 2)
  check_equivalence(TRUE 10)
elseif(CASE MATCHES "^excavation_")
  # The pick case resumed is not bit-identical to the uninterrupted run,
  # with the excavation module on or off: its state differs in the last
  # digits after the resume (contact with friction on damaged rock; seen
  # in cloud.stress and the contact tractions of the first resumed step),
  # where the elastic inputs of exact_1 agree to the bit. Compared, as
  # across rank counts, to 8 digits: the wear and excavation report and
  # every CSV column, the removal in the first resumed step included.
  if(CASE STREQUAL "excavation_1")
    full_and_resumed(0 0 0)
  else()
    full_and_resumed(2 2 2)
  endif()
  check_equivalence(FALSE ${LAST_STEP})
elseif(CASE STREQUAL "ranks_2_1")
  full_and_resumed(0 2 0)
  check_equivalence(FALSE 10)
elseif(CASE STREQUAL "ranks_1_2")
  full_and_resumed(2 0 2)
  check_equivalence(FALSE 10)
elseif(CASE STREQUAL "truncated" OR CASE STREQUAL "corrupt" OR
       CASE STREQUAL "incompatible" OR
       CASE STREQUAL "no_checkpoint")
  make_input(half ${HALF})
  make_input(other ${END} other_block)
  if(NOT CASE STREQUAL "no_checkpoint")
    run_pfem(part 0 half)
    expect_rc(part 0)
  endif()
  set(_file ${WORKDIR}/part/results/checkpoint-5.h5)
  if(CASE STREQUAL "truncated")
    file(SIZE ${_file} _size)
    math(EXPR _size "${_size} / 2")
    execute_process(COMMAND head -c ${_size} ${_file}
      OUTPUT_FILE ${_file}.cut)
    file(RENAME ${_file}.cut ${_file})
    run_pfem(part 0 half --resume)
    set(_expected "pfem: the run failed: checkpoint [^\n]*/checkpoint-5.h5 is unreadable: ")
  elseif(CASE STREQUAL "corrupt")
    file(SIZE ${_file} _size)
    math(EXPR _at "${_size} / 2")
    execute_process(COMMAND sh -c
      "printf 'garbage!' | dd of='${_file}' bs=1 seek=${_at} conv=notrunc"
      OUTPUT_QUIET ERROR_QUIET)
    run_pfem(part 0 half --resume)
    set(_expected "pfem: the run failed: checkpoint [^\n]*/checkpoint-5.h5 is unreadable: ")
  elseif(CASE STREQUAL "incompatible")
    run_pfem(part 0 other --resume)
    set(_expected "pfem: the run failed: checkpoint [^\n]*/checkpoint-5.h5 is incompatible: it was written for dimension 2, 1 body \\('block'\\)")
  else()
    run_pfem(part 0 half --resume)
    set(_expected "pfem: the run failed: --resume: there is no checkpoint-<step>.h5 in 'results'")
  endif()
  expect_rc(part 1)
  if(NOT part_err MATCHES "${_expected}")
    message(FATAL_ERROR "expected the message\n  ${_expected}\non stderr, "
      "got:\n${part_err}")
  endif()
  if(part_out MATCHES "step +[0-9]")
    message(FATAL_ERROR "a step was taken from a refused checkpoint:\n"
      "${part_out}")
  endif()
  message(STATUS "refused: ${part_err}")
elseif(CASE STREQUAL "another_run" OR CASE STREQUAL "staged")
  make_input(half ${HALF})
  make_input(full ${END})
  edit_input(other_e full "Young's modulus = 1e7" "Young's modulus = 2e7")
  if(CASE STREQUAL "staged")
    edit_input(other_e other_e "subsection Checkpoint"
      "subsection Checkpoint\n  set Resume with changed input = true")
  endif()
  run_pfem(part 0 half)
  expect_rc(part 0)
  run_pfem(part 0 other_e --resume)
  if(CASE STREQUAL "another_run")
    expect_rc(part 1)
    set(_expected "checkpoint [^\n]*/checkpoint-5.h5 was written by another run: entry 'Body 1/Material/Young's modulus' is '1e7' there and '2e7' in this input")
    if(NOT part_err MATCHES "${_expected}")
      message(FATAL_ERROR "expected\n  ${_expected}\ngot:\n${part_err}")
    endif()
    if(part_out MATCHES "step +[0-9]")
      message(FATAL_ERROR "a step was taken:\n${part_out}")
    endif()
    # and another spacing
    edit_input(other_h full "Spacing   = 0.1" "Spacing   = 0.05")
    run_pfem(part 0 other_h --resume)
    expect_rc(part 1)
    if(NOT part_err MATCHES "was written by another run: entry 'Body 1/Spacing'")
      message(FATAL_ERROR "another spacing was not refused:\n${part_err}")
    endif()
  else()
    expect_rc(part 0)
    if(NOT part_out MATCHES "with a changed input \\(Checkpoint/Resume with changed input = true\\): entry 'Body 1/Material/Young's modulus' is '1e7' there and '2e7' in this input")
      message(FATAL_ERROR "the staged resume did not say so:\n${part_out}")
    endif()
  endif()
  message(STATUS "${part_err}${part_out}")
elseif(CASE STREQUAL "end_before")
  make_input(half ${HALF})
  make_input(early 0.01)
  run_pfem(part 0 half)
  expect_rc(part 0)
  run_pfem(part 0 early --resume)
  expect_rc(part 2)
  if(NOT part_err MATCHES "line 12: entry 'Time/End time': is 0.01 s, before the time of the checkpoint [^\n]*checkpoint-5.h5 \\(t = 0.025 s, step 5\\)")
    message(FATAL_ERROR "End time before the checkpoint:\n${part_err}")
  endif()
  message(STATUS "${part_err}")
elseif(CASE STREQUAL "smaller_step")
  make_input(half ${HALF})
  make_input(full ${END})
  edit_input(fine full "Time step = 0.005" "Time step = 0.0025")
  run_pfem(part 0 half)
  expect_rc(part 0)
  run_pfem(part 0 fine --resume)
  expect_rc(part 0)
  # 5 steps of 0.005 s, then 10 of 0.0025 s to 0.05 s
  if(NOT part_out MATCHES "done: 15 steps to t = 0.05 s")
    message(FATAL_ERROR "the smaller Time step was not taken:\n${part_out}")
  endif()
  message(STATUS "${part_out}")
elseif(CASE STREQUAL "unfinished")
  # A run that did not finish (a finished run's files without its
  # solution.finished: as a killed run leaves them) is not set aside by a
  # fresh run that forgot --resume: refused, exit 2, naming the checkpoint
  # and the three ways on. --restart moves it aside; the next fresh run
  # keeps that .previous (it holds an unfinished run's checkpoint) as
  # .previous-2 instead of deleting it, and rotates a finished run out.
  make_input(full ${END})
  run_pfem(full 0 full)
  expect_rc(full 0)
  if(NOT EXISTS ${WORKDIR}/full/results/solution.finished)
    message(FATAL_ERROR "a finished run wrote no solution.finished")
  endif()
  file(COPY ${WORKDIR}/full/results DESTINATION ${WORKDIR}/part)
  file(REMOVE ${WORKDIR}/part/results/solution.finished)
  run_pfem(part 0 full)
  expect_rc(part 2)
  set(_expected "entry 'Output/Directory': 'results' holds checkpoint-10.h5, the checkpoint of a run that did not finish.*Continue it with --resume, or start anew with --restart")
  if(NOT part_err MATCHES "${_expected}")
    message(FATAL_ERROR "expected\n  ${_expected}\ngot:\n${part_err}")
  endif()
  if(NOT EXISTS ${WORKDIR}/part/results/checkpoint-10.h5)
    message(FATAL_ERROR "the refused run moved the checkpoint")
  endif()
  run_pfem(part 0 full --restart)
  expect_rc(part 0)
  if(NOT EXISTS ${WORKDIR}/part/results/solution.previous/checkpoint-10.h5)
    message(FATAL_ERROR "--restart did not move the unfinished run aside")
  endif()
  run_pfem(part 0 full)
  expect_rc(part 0)
  if(NOT EXISTS ${WORKDIR}/part/results/solution.previous-2/checkpoint-10.h5
     OR NOT part_out MATCHES "kept the files of an even earlier run, which did not finish and hold its checkpoint, in results/solution.previous-2/")
    message(FATAL_ERROR "the unfinished run's checkpoint was not kept:\n${part_out}")
  endif()
  # the finished run in .previous is rotated out by the next one
  run_pfem(part 0 full)
  expect_rc(part 0)
  if(EXISTS ${WORKDIR}/part/results/solution.previous-3)
    message(FATAL_ERROR "a finished run's files were kept as .previous-3")
  endif()
  # a run of another base name into the directory of a finished run (whose
  # checkpoints carry no base name) is not refused
  run_pfem(part 0 full --set "Output/Base name=other")
  expect_rc(part 0)
  message(STATUS "${part_out}")
elseif(CASE STREQUAL "leftover_tmp")
  make_input(full ${END})
  make_input(half ${HALF})
  run_pfem(full 0 full)
  expect_rc(full 0)
  run_pfem(part 0 half)
  expect_rc(part 0)
  # a run killed while writing the next checkpoint leaves a partial
  # checkpoint.tmp.h5 beside the previous checkpoint
  execute_process(COMMAND head -c 3000
    ${WORKDIR}/part/results/checkpoint-5.h5
    OUTPUT_FILE ${WORKDIR}/part/results/checkpoint.tmp.h5)
  run_pfem(part 0 full --resume)
  expect_rc(part 0)
  if(NOT part_out MATCHES "resumed from results/checkpoint-5.h5 at step 5")
    message(FATAL_ERROR "did not resume from checkpoint-5.h5:\n${part_out}")
  endif()
  check_equivalence(TRUE 10)
elseif(CASE MATCHES "^mid_run")
  make_input(full ${END})
  run_pfem(full 0 full)
  expect_rc(full 0)
  file(COPY ${WORKDIR}/full/results DESTINATION ${WORKDIR}/part)
  file(REMOVE ${WORKDIR}/part/results/checkpoint-${LAST_STEP}.h5)
  run_pfem(part 0 full --resume)
  expect_rc(part 0)
  if(NOT part_out MATCHES
     "resumed from results/checkpoint-${RESUME_STEP}.h5 at step ${RESUME_STEP}")
    message(FATAL_ERROR "did not resume from checkpoint-${RESUME_STEP}.h5:"
      "\n${part_out}")
  endif()
  check_equivalence(TRUE ${LAST_STEP})
elseif(CASE STREQUAL "wall_time")
  string(REPLACE "set Interval = 5\nend"
    "set Interval = 0\n  set Wall time interval = 1e-9\nend" _input "${_input}")
  make_input(full ${END})
  run_pfem(full 0 full)
  expect_rc(full 0)
  string(REGEX MATCHALL "checkpoint: step [0-9]+" _written "${full_out}")
  list(LENGTH _written _n)
  file(GLOB _kept RELATIVE ${WORKDIR}/full/results
    ${WORKDIR}/full/results/checkpoint*)
  if(NOT _n EQUAL 10 OR NOT _kept STREQUAL "checkpoint-10.h5;checkpoint-9.h5")
    message(FATAL_ERROR "expected 10 checkpoints written and the last two "
      "kept, got ${_n} written and kept: ${_kept}\n${full_out}")
  endif()
  message(STATUS "${_n} checkpoints written, kept: ${_kept}")
elseif(CASE STREQUAL "signal" OR CASE STREQUAL "signal_mpi" OR
       CASE STREQUAL "signal_mpi_term")
  # signal: SIGTERM to pfem. signal_mpi: SIGUSR1 to mpirun on 2 ranks,
  # which forwards it to the ranks and exits with their status (SIGTERM
  # makes Open MPI's mpirun abort the job with status 1 although the ranks
  # checkpoint). Either way: a checkpoint, exit status 3, and the resumed
  # run ends as the uninterrupted one.
  if(CASE STREQUAL "signal")
    set(_np 0)
    set(_launch "'${PFEM}'")
    set(_signal TERM)
    set(_number 15)
  elseif(CASE STREQUAL "signal_mpi_term")
    # SIGTERM to scripts/pfem-mpirun, which sends SIGUSR1 to mpirun
    set(_np 2)
    set(_launch "MPIEXEC='${MPIEXEC}' '${PFEM_MPIRUN}' -np 2 '${PFEM}'")
    set(_signal TERM)
    set(_number 10)
  else()
    set(_np 2)
    set(_launch "'${MPIEXEC}' -np 2 '${PFEM}'")
    set(_signal USR1)
    set(_number 10)
  endif()
  make_input(full ${END})
  run_pfem(full ${_np} full)
  expect_rc(full 0)
  # stop the run once it has taken two steps (the CSV has a header and two
  # rows)
  file(MAKE_DIRECTORY ${WORKDIR}/part)
  execute_process(COMMAND sh -c
    "${_launch} '${WORKDIR}/full.prm' > stdout.txt 2> stderr.txt & pid=$!
     n=0
     while [ $(cat results/solution.csv 2>/dev/null | wc -l) -lt 3 ]; do
       sleep 0.05; n=$((n+1)); [ $n -gt 600 ] && break
     done
     kill -${_signal} $pid; wait $pid; echo $?"
    WORKING_DIRECTORY ${WORKDIR}/part OUTPUT_VARIABLE _rc TIMEOUT 60)
  string(STRIP "${_rc}" _rc)
  file(READ ${WORKDIR}/part/stdout.txt _out)
  if(NOT _rc STREQUAL "3" OR
     NOT _out MATCHES "pfem: stopped by signal ${_number}")
    message(FATAL_ERROR "SIG${_signal}: exit status '${_rc}', expected 3; "
      "stdout:\n${_out}")
  endif()
  run_pfem(part ${_np} full --resume)
  expect_rc(part 0)
  check_equivalence(TRUE 100)
elseif(CASE STREQUAL "signal_mid_step" OR CASE STREQUAL "signal_after_step")
  # A block of 20301 particles (spacing 0.01: about 2.5 s a step here), two
  # steps. SIGTERM once the run has started (its <base>.run is written just
  # before the first step), so that it arrives during step 1 however slow
  # the machine: mid_step (Stop at a signal = at once, the default)
  # abandons step 1 and checkpoints step 0 at once; after_step finishes
  # step 1 and checkpoints it. Both resume to the uninterrupted run.
  make_input(full ${END})
  edit_input(full full "Spacing   = 0.1" "Spacing   = 0.01")
  if(CASE STREQUAL "signal_after_step")
    edit_input(full full "subsection Checkpoint"
      "subsection Checkpoint\n  set Stop at a signal = after the step")
    set(_expected "checkpoint: step 1, t = 0.005 s")
  else()
    set(_expected "checkpoint: step 0, t = 0 s, [^\n]* \\(step 1 abandoned at signal 15\\)")
  endif()
  run_pfem(full 0 full)
  expect_rc(full 0)
  file(MAKE_DIRECTORY ${WORKDIR}/part)
  execute_process(COMMAND sh -c
    "'${PFEM}' '${WORKDIR}/full.prm' > stdout.txt 2> stderr.txt & pid=$!
     n=0
     while [ ! -f results/solution.run ]; do
       sleep 0.02; n=$((n+1)); [ $n -gt 1500 ] && break
     done
     kill -TERM $pid; wait $pid; echo $?"
    WORKING_DIRECTORY ${WORKDIR}/part OUTPUT_VARIABLE _rc TIMEOUT 60)
  string(STRIP "${_rc}" _rc)
  file(READ ${WORKDIR}/part/stdout.txt _out)
  if(NOT _rc STREQUAL "3" OR NOT _out MATCHES "${_expected}")
    message(FATAL_ERROR "SIGTERM: exit status '${_rc}', expected 3, and "
      "stdout should match '${_expected}'; stdout:\n${_out}")
  endif()
  if(CASE STREQUAL "signal_after_step" AND _out MATCHES "abandoned")
    message(FATAL_ERROR "after the step: a step was abandoned:\n${_out}")
  endif()
  run_pfem(part 0 full --resume)
  expect_rc(part 0)
  check_equivalence(TRUE 2)
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
