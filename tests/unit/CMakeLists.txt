# One GTest executable per file tests/unit/test_<room>_<what>.cc.  It links
# the room named in its file name (and geometry, whose generators most tests
# use to make their input), so a room can be tested before the rooms above
# it are built.
include(GoogleTest)
file(GLOB _unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
foreach(_file ${_unit_tests})
  get_filename_component(_name ${_file} NAME_WE)
  string(REGEX REPLACE "^test_" "unit_" _target ${_name})
  string(REGEX REPLACE "^test_([a-z]+).*$" "\\1" _room ${_name})
  if(NOT TARGET pfem_${_room} OR NOT TARGET pfem_geometry)
    message(STATUS "${_file}: room '${_room}' not built, test skipped")
    continue()
  endif()
  add_executable(${_target} ${_file})
  deal_ii_setup_target(${_target})
  target_link_libraries(${_target} pfem_${_room} pfem_geometry
    GTest::gtest GTest::gtest_main)
  target_precompile_headers(${_target} REUSE_FROM pfem_core)
  target_compile_definitions(${_target} PRIVATE
    PFEM_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    PFEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS unit)
endforeach()

# The checkpoint test writes the contact room's particle fields too (io
# does not read contact: a room above fem).
if(TARGET unit_io_checkpoint_fields AND TARGET pfem_contact)
  target_link_libraries(unit_io_checkpoint_fields pfem_contact)
endif()

# Also on 2 ranks: the toy step module and the toy contribution, where the output is a PVTU with
# pieces (the test compares their arrays), and the direct solver (the
# matrix gathered on rank 0).
foreach(_target unit_simulator_toy_module unit_simulator_toy_contribution
    unit_fem_direct_solver)
  if(TARGET ${_target})
    add_test(NAME ${_target}_mpi2
      COMMAND ${DEAL_II_MPIEXEC} -np 2 $<TARGET_FILE:${_target}>)
    set_tests_properties(${_target}_mpi2 PROPERTIES
      LABELS unit TIMEOUT 300
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endif()
endforeach()
