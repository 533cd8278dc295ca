# step-3: two disc cutters rolling over hard rock at a fixed penetration and
# spacing (the building block of the TBM case), run through the Simulator.
add_executable(step-3 step-3.cc)
deal_ii_setup_target(step-3)
target_link_libraries(step-3 pfem_simulator)
target_precompile_headers(step-3 REUSE_FROM pfem_core)
target_compile_definitions(step-3 PRIVATE PFEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# 0.06 s (24 steps, the discs entering the rock); the program checks
# Archard's law per disc, the disc law's bounds on the rock and the specific
# energy, and returns 1 when one fails.
pfem_tutorial_test(step-3)
