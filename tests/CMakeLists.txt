# GTest unit tests, one executable per tests/unit/test_<name>.cc
add_subdirectory(unit)

# deal.II-harness tests: whole pfem runs (name.prm + name.output) and
# deal.II-level programs (name.cc + name.output), compared with numdiff.
# numdiff with pfem's tolerances (tests/numdiff.in): every printed number is
# compared to 1e-8 relative; the absolute tolerance only forgives numbers
# that round-off makes nonzero below 1e-12.
find_program(PFEM_NUMDIFF_REAL NAMES numdiff
  PATHS /usr/bin /usr/local/bin NO_DEFAULT_PATH)
if(NOT PFEM_NUMDIFF_REAL)
  find_program(PFEM_NUMDIFF_REAL NAMES numdiff)
endif()
set(PFEM_NUMDIFF_ABSOLUTE 1e-12)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/numdiff.in
  ${CMAKE_BINARY_DIR}/numdiff-pfem @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
  GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# the harness reads the cache entry (find_program in deal_ii_pickup_tests)
set(NUMDIFF_EXECUTABLE ${CMAKE_BINARY_DIR}/numdiff-pfem CACHE FILEPATH
  "numdiff with pfem's tolerances (tests/numdiff.in)" FORCE)
set(TEST_TARGET pfem)
set(TEST_LIBRARIES pfem_simulator)
if(NOT TARGET pfem)
  return()
endif()
foreach(_dir app validation errors checkpoint)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# Every example input in prm/ runs to its end (exit status 0), each in its
# own scratch directory so that their results do not mix.
file(GLOB _examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/prm/*.prm)
foreach(_prm ${_examples})
  get_filename_component(_name ${_prm} NAME_WE)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/prm-examples/${_name})
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME prm/${_name} COMMAND pfem ${_prm} WORKING_DIRECTORY ${_dir})
  set_tests_properties(prm/${_name} PROPERTIES LABELS example TIMEOUT 600)
endforeach()
# The cutting model of doc/howto-cutting.md runs without a retried step
# (issue 32: "runs without a retried step on its first try"): no time-step
# cut and no retry at the same time step, on 1 rank and on 2 (the same step
# sequence).
set_tests_properties(prm/howto_cut_2d PROPERTIES
  PASS_REGULAR_EXPRESSION "done: 400 steps to t = 0.2 s, [0-9]+ Newton iterations, 0 time-step cuts"
  FAIL_REGULAR_EXPRESSION "retried|retrying")
# doc/howto-cutting.md shows the run's report: its block after
# '<!-- ctest output -->' is checked against the run, as the tutorials'
# results pages are (examples/run_tutorial_test.cmake).
if(PFEM_NUMDIFF_REAL)
  add_test(NAME doc/howto_cutting
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:pfem>
      "-DARGS=${CMAKE_SOURCE_DIR}/prm/howto_cut_2d.prm|--set|Output/Progress=false|--set|Output/Print timings=false"
      -DPAGE=${CMAKE_SOURCE_DIR}/doc/howto-cutting.md -DNUMDIFF=${PFEM_NUMDIFF_REAL}
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/doc-howto-cutting
      -P ${CMAKE_SOURCE_DIR}/examples/run_tutorial_test.cmake)
  set_tests_properties(doc/howto_cutting PROPERTIES LABELS example TIMEOUT 300)
endif()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/prm-examples/howto_cut_2d_mpi2)
add_test(NAME prm/howto_cut_2d_mpi2
  COMMAND ${DEAL_II_MPIEXEC} -np 2 $<TARGET_FILE:pfem>
    ${CMAKE_SOURCE_DIR}/prm/howto_cut_2d.prm --set "Output/Progress=false"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/prm-examples/howto_cut_2d_mpi2)
set_tests_properties(prm/howto_cut_2d_mpi2 PROPERTIES LABELS example
  TIMEOUT 600
  PASS_REGULAR_EXPRESSION "done: 400 steps to t = 0.2 s, [0-9]+ Newton iterations, 0 time-step cuts"
  FAIL_REGULAR_EXPRESSION "retried|retrying"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# The plot scripts, one test each: tests/scripts/test_<script>.py runs
# scripts/<script>.py and says what it checks (plot_machine on a committed
# CSV, plot_vtu_surface and plot_vtu_section on VTUs the tests write with
# VTK). They need python3-matplotlib and python3-vtk9 (scripts/pfem-setup
# installs them), so Debian's own python3: a python3 earlier on the PATH
# may not see Debian's modules.
find_program(PFEM_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PFEM_DEBIAN_PYTHON3)
  foreach(_script plot_machine plot_vtu_surface plot_vtu_section
      plot_chisel_ladder cutting_references)
    add_test(NAME scripts/${_script}
      COMMAND ${PFEM_DEBIAN_PYTHON3}
        ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_${_script}.py
        ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scripts-${_script})
    set_tests_properties(scripts/${_script} PROPERTIES
      LABELS scripts TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAILED")
  endforeach()
  # Output/VTU format: binary and ascii files of the same runs (serial and
  # 2 ranks) read back by VTK's readers and by plot_vtu_field.py
  add_test(NAME scripts/vtu_format
    COMMAND ${PFEM_DEBIAN_PYTHON3}
      ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_vtu_format.py
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scripts-vtu-format
      $<TARGET_FILE:pfem> ${DEAL_II_MPIEXEC})
  set_tests_properties(scripts/vtu_format PROPERTIES
    LABELS scripts TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAILED")
  # Newton/Check tangent on an elastic, a contact and a damage input: the
  # assembled tangent equals the differences of the residual
  add_test(NAME scripts/tangent_check
    COMMAND ${PFEM_DEBIAN_PYTHON3}
      ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_tangent_check.py
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scripts-tangent-check
      $<TARGET_FILE:pfem>)
  set_tests_properties(scripts/tangent_check PROPERTIES
    LABELS scripts TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAILED")
  # Issue 30, the chisel ladder (doc/validation.md 9.6), each a run of
  # prm/chisel_2d.prm by tests/scripts/test_<name>.py (chisel_run.py):
  # chisel_cutting: the first rung in a reduced form, d = 5 mm, its mean
  #   cutting force between Nishimatsu and Evans;
  # chisel_softening_length: item 1 converged, a softening length on a
  #   1.77 mm cutting band, its force at the finer meshes' value;
  # chisel_excavation_law: items 1 and 4.2, the drag pick law with Eq. 24's
  #   K, the law's books against what it removes.
  foreach(_chisel chisel_cutting chisel_softening_length chisel_excavation_law)
    string(REPLACE "_" "-" _dir "validation-${_chisel}")
    add_test(NAME validation/${_chisel}_2d
      COMMAND ${PFEM_DEBIAN_PYTHON3}
        ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_${_chisel}.py
        ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${_dir}
        $<TARGET_FILE:pfem>)
    set_tests_properties(validation/${_chisel}_2d PROPERTIES
      LABELS validation TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAILED")
  endforeach()
  # A python3 without matplotlib (Debian's own with its site-packages off,
  # -S): the script says which module and package are missing instead of
  # an ImportError traceback (scripts/pfem_python.py; under another python3
  # it would run itself again with /usr/bin/python3).
  add_test(NAME scripts/plot_without_matplotlib
    COMMAND ${PFEM_DEBIAN_PYTHON3} -S ${CMAKE_SOURCE_DIR}/scripts/plot_machine.py
      --help)
  set_tests_properties(scripts/plot_without_matplotlib PROPERTIES
    LABELS scripts TIMEOUT 60
    PASS_REGULAR_EXPRESSION
    "plot_machine.py: needs the Python module\\(s\\) matplotlib.*apt-get install python3-matplotlib")
endif()

# A build without the tests (doc/building.md) configures where no
# GoogleTest and no numdiff can be found: the configure step of such a tree
# with find_package(GTest) disabled and no numdiff must succeed.
add_test(NAME scripts/configure_without_tests
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_SOURCE_DIR}
    -B ${CMAKE_CURRENT_BINARY_DIR}/configure-without-tests
    -DPFEM_BUILD_TESTS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON
    -DNUMDIFF_EXECUTABLE=NUMDIFF_EXECUTABLE-NOTFOUND
    -DCCACHE_PROGRAM=CCACHE_PROGRAM-NOTFOUND)
set_tests_properties(scripts/configure_without_tests PROPERTIES
  LABELS scripts TIMEOUT 120)

# Nothing a run writes can be committed by accident: every file of a run
# (a rerun included) is ignored by git, also inside prm/ (.gitignore).
find_program(PFEM_GIT git)
if(PFEM_GIT)
  add_test(NAME scripts/run_files_ignored
    COMMAND ${CMAKE_COMMAND} -DPFEM=$<TARGET_FILE:pfem>
      -DINPUT=${CMAKE_SOURCE_DIR}/prm/cantilever_2d.prm
      -DSOURCE=${CMAKE_SOURCE_DIR}
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/run-files-ignored
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_files_ignored_test.cmake)
  set_tests_properties(scripts/run_files_ignored PROPERTIES
    LABELS scripts TIMEOUT 120)
endif()

# The copy of a run's complete input that the run writes beside its results
# (<base>.input.prm) runs it again: the same fingerprint and report
# (tests/run_input_copy_test.cmake). Two bodies from relative .msh files,
# whose names the copy makes absolute.
add_test(NAME app/input_copy
  COMMAND ${CMAKE_COMMAND} -DPFEM=$<TARGET_FILE:pfem>
    -DINPUT=${CMAKE_SOURCE_DIR}/prm/cylinder_on_block_2d.prm
    -DBASE=cylinder_on_block_2d
    -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/input-copy
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_input_copy_test.cmake)
set_tests_properties(app/input_copy PROPERTIES LABELS app TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
