# Tutorial programs (examples/step-*): deal.II-style programs that use the
# library's classes directly. Each one is also a test (ctest -L examples):
# it checks its own result against a reference and returns 1 if it misses.
if(NOT TARGET pfem_simulator)
  message(STATUS "examples: the library is incomplete, skipped")
  return()
endif()
add_subdirectory(step-1)
add_subdirectory(step-2)
add_subdirectory(step-3)
