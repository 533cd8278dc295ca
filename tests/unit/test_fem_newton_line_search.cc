// The Newton driver's backtracking line search (Newton/Line search
// halvings) on scalar problems with a closed-form root, no mesh.
//
// R(u) = atan(u) from u0 = 3: the full Newton correction overshoots
// (u1 = 3 - 10 atan(3) = -9.49) and the iterates grow without bound (for
// |u0| > 1.3917 plain Newton diverges on atan); halving the correction
// until |R| falls takes the iterate into the region where Newton converges
// quadratically to the root u = 0.
#include <pfem/fem/newton.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace pfem;

namespace
{
  /// One unknown u, R(u) = residual(u), J = tangent(u); the root is sought
  /// with |R| against the driver's tolerance.
  class ScalarProblem : public NewtonProblem
  {
  public:
    ScalarProblem(std::function<double(double)> residual,
                  std::function<double(double)> tangent,
                  const double                  u0)
        : residual(std::move(residual))
        , tangent(std::move(tangent))
        , u(u0)
        , u0(u0)
    {
    }

    NewtonAssembly
      assemble() override
    {
      ++assemblies;
      NewtonAssembly a;
      a.ok            = true;
      a.residual_norm = std::abs(residual(u));
      a.force_scale   = 1.;
      return a;
    }

    NewtonCorrection
      solve_and_correct() override
    {
      delta = -residual(u) / tangent(u);
      u += delta;
      return measured();
    }

    NewtonCorrection
      halve_correction() override
    {
      delta *= 0.5;
      u -= delta;
      return measured();
    }

    std::function<double(double)> residual, tangent;
    double                        u, u0, delta = 0.;
    unsigned int                  assemblies = 0;

  private:
    NewtonCorrection
      measured() const
    {
      NewtonCorrection c;
      c.ok              = std::isfinite(u);
      c.why             = c.ok ? "" : "the iterate is not finite";
      c.correction_norm = std::abs(delta);
      c.iterate_norm    = std::abs(u - u0);
      return c;
    }
  };

  NewtonParameters
    parameters(const unsigned int line_search_halvings)
  {
    NewtonParameters p;
    p.max_iterations       = 25;
    p.residual_tolerance   = 1e-10;
    p.line_search_halvings = line_search_halvings;
    return p;
  }

  ScalarProblem
    arctangent()
  {
    return ScalarProblem([](double u) { return std::atan(u); },
                         [](double u) { return 1. / (1. + u * u); },
                         3.);
  }
} // namespace

TEST(NewtonLineSearch, PlainNewtonOnArctangentFails)
{
  ScalarProblem       problem = arctangent();
  const NewtonDriver  driver(parameters(0), 0., 8);
  const NewtonOutcome outcome = driver.solve(problem);
  EXPECT_FALSE(outcome.converged);
  EXPECT_EQ(outcome.line_search_halvings, 0u);
}

TEST(NewtonLineSearch, HalvedCorrectionsFindTheArctangentsRoot)
{
  ScalarProblem       problem = arctangent();
  const NewtonDriver  driver(parameters(8), 0., 8);
  const NewtonOutcome outcome = driver.solve(problem);
  ASSERT_TRUE(outcome.converged) << outcome.failure;
  // |R| <= 1e-10 |R(u0)| (the reference: the first residual, atan 3):
  // |u| = |atan u| to 1e-20 there.
  EXPECT_LE(std::abs(problem.u), 1e-10 * std::atan(3.) * (1. + 1e-9));
  // From u = 3 the first correction needs halving: at a = 1/2 the
  // iterate is -3.25 (|R| 1.27 > 1.25), at 1/4 it is -0.12. Then the
  // iterates converge cubically (atan's second derivative vanishes at
  // the root): a few more iterations and no more halving.
  EXPECT_EQ(outcome.line_search_halvings, 2u);
  EXPECT_LE(outcome.iterations, 6u);
}

TEST(NewtonLineSearch, ItIsSilentWhereTheFullCorrectionLowersTheResidual)
{
  // R = u^3 + u - 2 (root u = 1) from u0 = 2: R is increasing and convex
  // right of the root, so the Newton iterates fall monotonically to it
  // and every full correction lowers |R| (8, 2.04, 0.35, ...); the search
  // changes nothing: the same iterations and the same iterate, to the
  // last bit, as without it.
  const auto    residual = [](double u) { return u * u * u + u - 2.; };
  const auto    tangent  = [](double u) { return 3. * u * u + 1.; };
  ScalarProblem with(residual, tangent, 2.), without(residual, tangent, 2.);
  const NewtonOutcome a = NewtonDriver(parameters(8), 0., 8).solve(with);
  const NewtonOutcome b = NewtonDriver(parameters(0), 0., 8).solve(without);
  ASSERT_TRUE(a.converged) << a.failure;
  ASSERT_TRUE(b.converged) << b.failure;
  EXPECT_EQ(a.line_search_halvings, 0u);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(with.u, without.u);
  EXPECT_NEAR(with.u, 1., 1e-10);
}

TEST(NewtonLineSearch, TheHalvingsAreCountedPerIteration)
{
  // One halving an iteration is not enough on atan from u0 = 3: each
  // iteration takes its once-halved iterate (-3.25, then 11.5, 708537,
  // ...) and the iterates still grow until the tangent underflows.
  ScalarProblem       problem = arctangent();
  const NewtonOutcome outcome =
    NewtonDriver(parameters(1), 0., 8).solve(problem);
  EXPECT_FALSE(outcome.converged);
  EXPECT_GE(outcome.line_search_halvings, 5u);
  EXPECT_LE(outcome.line_search_halvings, outcome.iterations);
}
