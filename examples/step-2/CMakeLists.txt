# step-2: the 2D roadheader of §5.1 run through the Simulator, and its
# machine-level results.
add_executable(step-2 step-2.cc)
deal_ii_setup_target(step-2)
target_link_libraries(step-2 pfem_simulator)
target_precompile_headers(step-2 REUSE_FROM pfem_core)
target_compile_definitions(step-2 PRIVATE PFEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# 0.4 s of cutting (80 steps); the program checks Archard's law per pick
# and the rock's volume and returns 1 when either fails.
pfem_tutorial_test(step-2)
