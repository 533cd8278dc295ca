#include <pfem/fem/assembly.h>

namespace pfem
{
  namespace
  {
    template <int dim>
    class InternalForce : public CellContribution<dim>
    {
    public:
      void
        add(const CellState<dim> &c,
            const StepKind       &kind,
            CellOutput<dim>      &out) const override
      {
        Tensor<2, dim>          P;
        Tensor<4, dim>          A;
        MaterialPointState<dim> updated;
        c.material->evaluate(c.F, *c.old_state, P, A, updated);
        out.new_state                   = updated;
        const MaterialProperties &props = c.material->properties();
        const double a2 = kind.quasi_static ? 0. : props.rayleigh_a2;
        const SymmetricTensor<4, dim> &C0 = *c.elasticity;
        const SymmetricTensor<2, dim>  damping_stress =
          a2 * (C0 * symmetrize(c.grad_v));
        // factor of d(v)/d(du) in the tangent of the damping stress
        const double damp_factor =
          kind.initial ? 0. : a2 * kind.newmark.dv_ddu();
        const double       V       = c.volume;
        const unsigned int n_local = out.residual.size();
        for (unsigned int i = 0; i < n_local; ++i)
          {
            const unsigned int a = (*c.component)[i], k = (*c.node)[i];
            // internal force: V P grad N_k (Eq. 6, first term)
            for (unsigned int J = 0; J < dim; ++J)
              out.residual[i] +=
                V * (P[a][J] + damping_stress[a][J]) * c.grad[k][J];
          }
        // the initial state solves with the mass matrix alone
        if (out.matrix == nullptr || kind.initial)
          return finish(c, updated, V, out);
        // K_ij = V sum_JL T[a][J][b][L] dN_k/dX_J dN_l/dX_L with
        // T = A + damping: the sum over J once per node k (W), then over
        // L per entry, on a plain tensor (a SymmetricTensor's element
        // access is several times slower): 5x faster than the double sum
        // per entry (bench/run.sh, 3D 162k)
        const Tensor<4, dim> T =
          damp_factor == 0. ? A : A + damp_factor * Tensor<4, dim>(C0);
        constexpr unsigned int n_nodes = dim + 1;
        double                 W[n_nodes][dim][dim][dim];
        for (unsigned int k = 0; k < n_nodes; ++k)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              for (unsigned int L = 0; L < dim; ++L)
                {
                  double w = 0.;
                  for (unsigned int J = 0; J < dim; ++J)
                    w += T[a][J][b][L] * c.grad[k][J];
                  W[k][a][b][L] = w;
                }
        for (unsigned int i = 0; i < n_local; ++i)
          {
            const unsigned int a = (*c.component)[i], k = (*c.node)[i];
            for (unsigned int j = 0; j < n_local; ++j)
              {
                const unsigned int b = (*c.component)[j], l = (*c.node)[j];
                double             K = 0.;
                for (unsigned int L = 0; L < dim; ++L)
                  K += W[k][a][b][L] * c.grad[l][L];
                (*out.matrix)(i, j) += K * V;
              }
          }
        finish(c, updated, V, out);
      }

    private:
      static void
        finish(const CellState<dim>          &c,
               const MaterialPointState<dim> &updated,
               const double                   V,
               CellOutput<dim>               &out)
      {
        out.strain_energy +=
          c.material->strain_energy_density(updated) * V * determinant(c.F);
        out.dissipated_energy +=
          c.material->dissipated_energy_density(*c.old_state, updated) * V;
      }
    };

    template <int dim>
    class Inertia : public CellContribution<dim>
    {
    public:
      void
        add(const CellState<dim> &c,
            const StepKind       &kind,
            CellOutput<dim>      &out) const override
      {
        if (kind.quasi_static)
          return;
        constexpr unsigned int n_nodes = dim + 1;
        const double           V       = c.volume;
        const double   m_off   = c.density * V / ((dim + 1.) * (dim + 2.));
        const double   m_diag  = 2. * m_off; // exact P1 consistent mass
        const double   a1      = c.material->properties().rayleigh_a1;
        const double   alpha_b = kind.bossak_alpha;
        const Newmark &nm      = kind.newmark;
        // factor of d(a_eff)/d(du) and d(v)/d(du) in the tangent
        const double mass_factor =
          kind.initial ? 1. : (1. - alpha_b) * nm.da_ddu() + a1 * nm.dv_ddu();
        const unsigned int n_local = out.residual.size();
        for (unsigned int i = 0; i < n_local; ++i)
          {
            const unsigned int a = (*c.component)[i], k = (*c.node)[i];
            // inertia and mass-proportional damping
            for (unsigned int l = 0; l < n_nodes; ++l)
              {
                const double m = (l == k) ? m_diag : m_off;
                if (kind.initial)
                  out.residual[i] += m * a1 * c.v_old[l][a];
                else
                  out.residual[i] +=
                    m * ((1. - alpha_b) * c.a_new[l][a] +
                         alpha_b * c.a_old[l][a] + a1 * c.v_new[l][a]);
              }
            if (out.matrix != nullptr)
              for (unsigned int j = 0; j < n_local; ++j)
                if ((*c.component)[j] == a)
                  (*out.matrix)(i, j) +=
                    mass_factor * (((*c.node)[j] == k) ? m_diag : m_off);
          }
        for (unsigned int k = 0; k < n_nodes; ++k)
          for (unsigned int l = 0; l < n_nodes; ++l)
            out.kinetic_energy +=
              0.5 * ((l == k) ? m_diag : m_off) * (c.v_new[k] * c.v_new[l]);
      }
    };

    template <int dim>
    class Gravity : public CellContribution<dim>
    {
    public:
      explicit Gravity(const Tensor<1, dim> &g)
          : g(g)
      {
      }
      void
        add(const CellState<dim> &c,
            const StepKind &,
            CellOutput<dim> &out) const override
      {
        const double       W       = c.density * c.volume;
        const unsigned int n_local = out.residual.size();
        // P1: each node carries 1/(dim+1) of the weight
        for (unsigned int i = 0; i < n_local; ++i)
          out.residual[i] -= W * g[(*c.component)[i]] / (dim + 1.);
        Point<dim> centroid_new = c.centroid;
        for (unsigned int k = 0; k <= dim; ++k)
          centroid_new += c.u[k] / static_cast<double>(dim + 1);
        out.gravity_energy -= W * (g * centroid_new);
      }

    private:
      const Tensor<1, dim> g;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<CellContribution<dim>>
    create_internal_force()
  {
    return std::make_unique<InternalForce<dim>>();
  }

  template <int dim>
  std::unique_ptr<CellContribution<dim>>
    create_inertia()
  {
    return std::make_unique<Inertia<dim>>();
  }

  template <int dim>
  std::unique_ptr<CellContribution<dim>>
    create_gravity(const Tensor<1, dim> &gravity)
  {
    return std::make_unique<Gravity<dim>>(gravity);
  }

  template std::unique_ptr<CellContribution<2>>
    create_internal_force<2>();
  template std::unique_ptr<CellContribution<3>>
    create_internal_force<3>();
  template std::unique_ptr<CellContribution<2>>
    create_inertia<2>();
  template std::unique_ptr<CellContribution<3>>
    create_inertia<3>();
  template std::unique_ptr<CellContribution<2>>
    create_gravity<2>(const Tensor<1, 2> &);
  template std::unique_ptr<CellContribution<3>>
    create_gravity<3>(const Tensor<1, 3> &);
} // namespace pfem
