# Tutorial programs (examples/step-*): deal.II-style programs that use the
# library's classes directly. Each one is also a test (ctest -L examples):
# it checks its own result against a reference and returns 1 if it misses.
if(NOT TARGET pfem_simulator)
  message(STATUS "examples: the library is incomplete, skipped")
  return()
endif()
# A tutorial's test runs the program (which checks its own result and
# returns 1 when it misses) and checks its doc/results.md against the run:
# the block after '<!-- ctest output -->' must be the run's output
# (run_tutorial_test.cmake), so that the page cannot go stale.
function(pfem_tutorial_test _name)
  if(PFEM_NUMDIFF_REAL)
    add_test(NAME examples/${_name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${_name}>
        -DPAGE=${CMAKE_CURRENT_SOURCE_DIR}/doc/results.md
        -DNUMDIFF=${PFEM_NUMDIFF_REAL}
        -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
        -P ${CMAKE_SOURCE_DIR}/examples/run_tutorial_test.cmake)
  else()
    add_test(NAME examples/${_name} COMMAND ${_name})
  endif()
  set_tests_properties(examples/${_name} PROPERTIES
    LABELS examples TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "FAILED")
endfunction()

add_subdirectory(step-1)
add_subdirectory(step-2)
add_subdirectory(step-3)
