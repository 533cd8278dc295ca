# Whole pfem runs: name.prm + name.output (stdout and stderr of pfem with
# 'Print timings = false' and 'Write VTU = false'), compared by numdiff;
# name.mpirun=2.output runs the same name.prm under mpirun -np 2.
#
# Tolerances: deal.II 9.4's run_test.sh hard-codes numdiff -a 1e-6 -r 1e-8
# (a number passes when either its absolute or its relative difference is
# within), which left every value below 1e-6 unchecked (a displacement of
# -5e-7 m passed with its sign flipped). The harness runs numdiff through
# tests/numdiff.in instead, which keeps -r 1e-8 and replaces the absolute
# tolerance by 1e-12: every printed number is compared to its 8 digits.
# pfem prints a vector component below 1e-10 of the vector's largest as 0
# (round-off, e.g. the x reaction of a y load, ~1e-10 N of 1000 N), so that
# such zeros compare exactly.
#
# The mpirun=2 outputs are the serial outputs with "1 MPI rank" -> "2 MPI
# ranks": with the direct solver the two runs agree in every printed digit
# (checked when they were generated). Except roadheader_2d.mpirun=2.output,
# generated on 2 ranks: two reaction components that are round-off of
# near-cancelling sums (-0.1088754x N of 1.1e5 N, 0.000953x N of 4.2e4 N)
# differ in their last digits; every other number is the serial run's.
#
# Each run takes 1-2 s (roadheader_3d about 30 s, tbm_3d about 45 s alone and
# up to 2 minutes beside other tests); the limit catches hangs (e.g. a rank waiting for
# another one that threw).
set(TEST_TIME_LIMIT 300)
deal_ii_pickup_tests()

# Open MPI refuses to run as root (as in CI) without these; harmless
# otherwise. Lets `ctest` work without the set-up script's environment.
get_property(_app_tests DIRECTORY PROPERTY TESTS)
foreach(_t ${_app_tests})
  set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_rmaps_base_oversubscribe=1)
endforeach()
