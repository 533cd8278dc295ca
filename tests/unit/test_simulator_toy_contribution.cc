// The solver's seam (doc/architecture.md, "The solver's parts"): a term of
// the equations and a linear solver written here, in the test, without
// touching fem, reach the step's solve by registration alone.
//
// The term: a spring to the ground on every particle, of stiffness
// k_p = kappa m_p (m_p: the particle's share rho V / 3 of the mass of its
// elements, as the gravity term shares the weight), handed to each solve by
// the step module "toy spring" (add_contributions). The solver: "toy-cg",
// deal.II's CG with a Jacobi preconditioner, registered with
// PFEM_REGISTER_LINEAR_SOLVER together with an entry of its own (Newton/Toy
// CG tolerance), selected by Newton/Linear solver.
//
// The exact answer: under gravity g the block, its bottom edge displaced by
// (0, -g/kappa), translates rigidly by (0, -g/kappa): no strain, and at
// every particle the spring balances the weight, so the support carries
// nothing. Without the term the block would sag and the support would carry
// its weight (rho g A = 1962 N). Tolerance: 1e-8 of the translation (CG to
// 1e-12 of the right-hand side on a system of condition ~1e3), and a
// reaction below 1e-6 of the weight.
#include <pfem/core/step_module.h>
#include <pfem/fem/linear_solver.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/simulator/simulator.h>
#include <pfem/system/contribution.h>
#include <pfem/system/fe_space.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <gtest/gtest.h>

#include "test_mpi_environment.h"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

namespace pfem
{
  namespace
  {
    constexpr double          kappa = 400.; // 1/s^2: g/kappa = 24.5 mm
    std::atomic<unsigned int> toy_solves{0}, toy_contributions{0};
    double                    toy_tolerance = 0.;
  } // namespace

  /// The spring to the ground of every meshed particle.
  template <int dim>
  class GroundSprings : public SystemContribution<dim>
  {
  public:
    double density = 0.;

    void
      setup(const StepView<dim> &view, ExternalForces &) override
    {
      const ParticleCloud<dim> &cloud = *view.input.cloud;
      const FESpace<dim>       &space = *view.input.space;
      stiffness.assign(cloud.size(), 0.);
      for (const auto &cell : space.cell_particles)
        {
          // the element's measure at t (area in 2D, volume in 3D)
          Tensor<2, dim> edges;
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int d = 0; d < dim; ++d)
              edges[k][d] =
                cloud.position[cell[k + 1]][d] - cloud.position[cell[0]][d];
          const double measure =
            std::abs(determinant(edges)) / (dim == 2 ? 2. : 6.);
          for (const unsigned int p : cell)
            stiffness[p] +=
              kappa * density * measure * view.thickness / (dim + 1);
        }
    }
    void
      assemble(const StepView<dim>  &view,
               const Vector<double> &du,
               const bool            with_matrix,
               LinearSystem<dim>    &system,
               ExternalForces &) override
    {
      ++toy_contributions;
      const ParticleCloud<dim> &cloud = *view.input.cloud;
      const FESpace<dim>       &space = *view.input.space;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (space.particle_dofs[p][0] != numbers::invalid_dof_index)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const auto dof = space.particle_dofs[p][d];
              if (!system.owns(dof))
                continue;
              system.add_residual(dof,
                                  stiffness[p] *
                                    (cloud.displacement[p][d] + du[dof]));
              if (with_matrix && !system.prescribed(dof))
                system.add_matrix_entry(dof, dof, stiffness[p]);
            }
    }

  private:
    std::vector<double> stiffness;
  };

  template <int dim>
  class ToySpringModule : public StepModule<dim>
  {
  public:
    static void
      declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Toy spring");
      prm.declare_entry("Enabled", "false", Patterns::Bool(), "test module");
      prm.leave_subsection();
    }
    void
      parse_parameters(ParameterHandler            &prm,
                       const ModelDescription<dim> &model) override
    {
      prm.enter_subsection("Toy spring");
      on = prm.get_bool("Enabled");
      prm.leave_subsection();
      springs.density = model.materials[0]->properties().density;
    }
    bool
      enabled() const override
    {
      return on;
    }
    void
      add_contributions(const StepContext<dim> &,
                        std::vector<SystemContribution<dim> *> &list) override
    {
      list.push_back(&springs);
    }

  private:
    bool               on = false;
    GroundSprings<dim> springs;
  };

  PFEM_REGISTER_STEP_MODULE(ToySpringModule,
                            "toy_spring",
                            61,
                            61,
                            "springs to the ground (unit test of the solver's "
                            "seam)")

  /// CG with Jacobi, to its own tolerance.
  class ToyCG : public LinearSolver
  {
  public:
    explicit ToyCG(const double tolerance)
        : tolerance(tolerance)
    {
    }
    unsigned int
      solve(const LinearSolveContext &,
            const TrilinosWrappers::SparseMatrix &A,
            TrilinosWrappers::MPI::Vector        &x,
            const TrilinosWrappers::MPI::Vector  &b) override
    {
      ++toy_solves;
      toy_tolerance = tolerance;
      SolverControl control(10000, tolerance * b.l2_norm());
      SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
      TrilinosWrappers::PreconditionJacobi    jacobi;
      jacobi.initialize(A);
      x = 0.;
      cg.solve(A, x, b, jacobi);
      return control.last_step();
    }

  private:
    double tolerance;
  };

  LinearSolverInfo
    toy_cg_info()
  {
    LinearSolverInfo info;
    info.name               = "toy-cg";
    info.order              = 1000;
    info.iterative          = true;
    info.description        = "CG with Jacobi (unit test of the registry)";
    info.declare_parameters = [](ParameterHandler &prm) {
      prm.declare_entry("Toy CG tolerance",
                        "1e-6",
                        Patterns::Double(0.),
                        "toy-cg: relative residual of its solves");
    };
    info.parse_parameters = [](ParameterHandler &prm) {
      return std::any(prm.get_double("Toy CG tolerance"));
    };
    info.create = [](const MPI_Comm, const std::any &settings) {
      return std::make_unique<ToyCG>(std::any_cast<double>(settings));
    };
    return info;
  }
} // namespace pfem

PFEM_REGISTER_LINEAR_SOLVER(pfem::toy_cg_info())

using namespace pfem;

namespace
{
  const char *input = R"(
set Dimension = 2
set Number of bodies = 1
set Number of boundary conditions = 1
set Gravity = 0, -9.81
subsection Time
  set End time  = 2
  set Time step = 1
end
subsection Time integration
  set Quasi-static = true
end
subsection Newton
  set Linear solver    = toy-cg
  set Toy CG tolerance = 1e-12
end
subsection Body 1
  set Geometry = rectangle
  set Corner 1 = 0, 0
  set Corner 2 = 0.4, 0.1
  set Spacing  = 0.025
  subsection Material
    set Young's modulus = 1e7
    set Poisson's ratio = 0.2
    set Density         = 5000
  end
end
subsection Boundary condition 1
  set Type   = displacement
  set Body   = 1
  set Region = boundary id(3)
  set Value  = 0, -0.024525
end
subsection Toy spring
  set Enabled = true
end
subsection Output
  set Base name     = toy_spring
  set Print timings = false
  set Progress      = false
end
)";
} // namespace

TEST(ToyContribution, SpringsAndSolverFromOutsideFem)
{
  std::string dir;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      dir = (std::filesystem::temp_directory_path() /
             ("pfem_toy_spring_" + std::to_string(::getpid())))
              .string();
      std::filesystem::remove_all(dir);
    }
  dir = Utilities::MPI::broadcast(MPI_COMM_WORLD, dir, 0);
  InputLayout layout;
  layout.n_conditions = 1;
  ParameterHandler prm;
  declare_all_parameters(prm, layout);
  prm.parse_input_from_string(input);
  prm.enter_subsection("Output");
  prm.set("Directory", dir);
  prm.leave_subsection();
  std::ostringstream log;
  Simulator<2>       simulator(MPI_COMM_WORLD, prm, layout, ".", log);
  simulator.setup();
  const RunSummary<2> summary = simulator.run();
  ASSERT_EQ(summary.steps, 2u) << log.str();
  EXPECT_GT(toy_solves.load(), 0u);
  EXPECT_GT(toy_contributions.load(), 0u);
  EXPECT_EQ(toy_tolerance, 1e-12);
  const double            drop  = 9.81 / kappa;
  const ParticleCloud<2> &cloud = simulator.particles();
  for (unsigned int p = 0; p < cloud.size(); ++p)
    {
      EXPECT_NEAR(cloud.displacement[p][0], 0., 1e-8 * drop) << p;
      EXPECT_NEAR(cloud.displacement[p][1], -drop, 1e-8 * drop) << p;
    }
  const double weight = 5000. * 9.81 * 0.4 * 0.1;
  ASSERT_EQ(summary_reactions(summary).size(), 1u);
  EXPECT_LT(summary_reactions(summary)[0].norm(), 1e-6 * weight)
    << summary_reactions(summary)[0];
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::filesystem::remove_all(dir);
}
