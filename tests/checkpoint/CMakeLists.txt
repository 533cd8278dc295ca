# Checkpoint and restart (doc/checkpoint.md): a resumed run must give the
# uninterrupted run's results, on 1 and 2 ranks and across rank counts; bad
# checkpoints are refused. Each case runs pfem 2-3 times on a 231-particle
# block (about 1 s a run); see run_checkpoint_test.cmake for the cases.
set(_cases exact_1 exact_2 exact_carry exact_rest ranks_2_1 ranks_1_2 truncated corrupt incompatible
  no_checkpoint leftover_tmp unfinished mid_run_cuts mid_run_plain_fem
  wall_time signal excavation_1 excavation_2 another_run staged end_before
  smaller_step signal_mpi signal_mpi_term signal_mid_step signal_after_step)
foreach(_case ${_cases})
  set(_extra)
  set(_prm restart_2d.prm)
  if(_case STREQUAL "exact_carry")
    set(_prm restart_carry_2d.prm)
  elseif(_case STREQUAL "exact_rest")
    set(_prm rest_contact_2d.prm)
  elseif(_case STREQUAL "mid_run_cuts")
    set(_prm time_step_cut_2d.prm)
    set(_extra -DEND=1 -DRESUME_STEP=3 -DLAST_STEP=5)
  elseif(_case STREQUAL "mid_run_plain_fem")
    set(_prm plain_fem_2d.prm)
    set(_extra -DEND=0.01 -DRESUME_STEP=4 -DLAST_STEP=5)
  elseif(_case MATCHES "^excavation")
    set(_prm pick_groove_2d.prm)
    set(_extra -DEND=0.05 -DHALF=0.02 -DLAST_STEP=20)
  elseif(_case MATCHES "^signal(_mpi|_mpi_term)?$")
    # long enough (100 steps) that the signal arrives during the run
    set(_extra -DEND=0.5)
  elseif(_case MATCHES "^signal_.*_step$")
    # two steps of a 20301-particle block
    set(_extra -DEND=0.01)
  endif()
  add_test(NAME checkpoint/${_case}
    COMMAND ${CMAKE_COMMAND}
      -DPFEM=$<TARGET_FILE:pfem>
      -DMPIEXEC=${DEAL_II_MPIEXEC}
      -DPFEM_MPIRUN=${CMAKE_SOURCE_DIR}/scripts/pfem-mpirun
      -DNUMDIFF=${PFEM_NUMDIFF_REAL}
      -DPRM=${CMAKE_CURRENT_SOURCE_DIR}/${_prm}
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${_case}
      -DCASE=${_case} ${_extra}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_checkpoint_test.cmake)
  set_tests_properties(checkpoint/${_case} PROPERTIES
    LABELS checkpoint
    TIMEOUT 90
    ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()
