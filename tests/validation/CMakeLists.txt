# Validation against analytic or published references. Each test_<what>.cc
# is a GTest program that runs pfem's Simulator on an input of prm/ or of
# this folder and compares with the reference, the tolerance stated in the
# test. Labelled "validation" (ctest -L validation).
include(GoogleTest)
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
foreach(_file ${_tests})
  get_filename_component(_name ${_file} NAME_WE)
  string(REGEX REPLACE "^test_" "validation_" _target ${_name})
  add_executable(${_target} ${_file})
  deal_ii_setup_target(${_target})
  target_link_libraries(${_target} pfem_simulator GTest::gtest)
  target_precompile_headers(${_target} REUSE_FROM pfem_core)
  target_compile_definitions(${_target} PRIVATE
    PFEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # Each program runs in a folder of its own, and its tests one at a time:
  # most write to the default Output/Directory, which pfem locks while a
  # run writes there (two at once would overwrite each other's files).
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${_target}.d)
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 120
    TEST_PREFIX "validation."
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${_target}.d
    PROPERTIES LABELS validation TIMEOUT 1800 RESOURCE_LOCK ${_target})
endforeach()
