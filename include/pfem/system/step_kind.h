// The kind of solve a step's terms serve and the Newmark relations they
// share (the element terms of fem, the contributions of the rooms above
// it, the particle update).
#pragma once

namespace pfem
{
  /**
   * Newmark relations for one degree of freedom, written once so that the
   * assembly, the particle update and the unit test share them:
   *   a_{n+1} = (du - dt v_n - dt^2 (1/2 - beta) a_n) / (beta dt^2)
   *   v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1})
   */
  struct Newmark
  {
    double beta, gamma, dt;
    template <typename T>
    T
      acceleration(const T &du, const T &v, const T &a) const
    {
      return (du - dt * v - dt * dt * (0.5 - beta) * a) / (beta * dt * dt);
    }
    template <typename T>
    T
      velocity(const T &v, const T &a, const T &a_new) const
    {
      return v + dt * ((1. - gamma) * a + gamma * a_new);
    }
    /// d a_{n+1} / d du
    double
      da_ddu() const
    {
      return 1. / (beta * dt * dt);
    }
    /// d v_{n+1} / d du
    double
      dv_ddu() const
    {
      return gamma / (beta * dt);
    }
  };
  /// What kind of solve the contributions serve.
  struct StepKind
  {
    /// The initial acceleration M a0 = f_ext - f_int - C v0 (one linear
    /// solve with the mass matrix) instead of a step.
    bool initial = false;
    /// No inertia and no damping of either kind.
    bool    quasi_static = false;
    Newmark newmark{0.25, 0.5, 1.};
    /// Bossak's alpha.
    double bossak_alpha = 0.;
    /// The damage laws use their secant tangent (1 - d) C in this solve:
    /// the retry of a step whose Newton failed with the consistent one
    /// (indefinite in softening, its corrections can overshoot far from
    /// the softening zone).
    bool secant_tangent = false;
  };
} // namespace pfem
