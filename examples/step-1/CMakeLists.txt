# step-1: the 2D elastic cantilever, the PFEM step loop written out.
add_executable(step-1 step-1.cc)
deal_ii_setup_target(step-1)
target_link_libraries(step-1 pfem_simulator)
target_precompile_headers(step-1 REUSE_FROM pfem_core)
# The program compares its tip deflection with Euler-Bernoulli and returns
# 1 when it is off by more than its stated tolerance.
pfem_tutorial_test(step-1)
