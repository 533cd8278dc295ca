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
# pfem prints a vector's components no finer than the decade above 1e-10
# of its largest (core/format.h): below that as 0 (round-off, e.g. the x
# reaction of a y load, ~1e-10 N of 1000 N), a small one with fewer digits
# (-0.1089 N of 1.1e5 N: its last digits are the order of a near-cancelling
# sum), so that such numbers compare exactly.
#
# The mpirun=2 outputs are the serial outputs with "1 MPI rank" -> "2 MPI
# ranks": with the direct solver the two runs agree in every printed digit
# (checked when they were generated: each is the 2-rank run's own output,
# and differs from the serial one in the rank line only).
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
