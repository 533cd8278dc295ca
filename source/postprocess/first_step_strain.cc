// A check on the first step (issue 32): the largest strain any body element
// took in it. A model whose loads or prescribed motions are far beyond its
// stiffness (a Young's modulus meant in GPa written in Pa, a load meant in
// kN written in N, a tool placed inside the rock) either fails in step 1
// or, if it converges, strains some element by more than half in one
// step; the run then says so with the element, its body and the numbers.
// A warning, not an error: a rubber, a gel or a crushed zone may strain
// that much on purpose.
#include <pfem/bodies/body.h>
#include <pfem/core/format.h>
#include <pfem/core/step_module.h>
#include <pfem/materials/material.h>
#include <pfem/meshing/mesh_topology.h>

#include <deal.II/base/symmetric_tensor.h>

#include <cmath>
#include <iomanip>
#include <ostream>

namespace pfem
{
  namespace
  {
    /// The largest principal engineering strain |lambda - 1| of an element
    /// (lambda the principal stretches, the square roots of the eigenvalues of
    /// C = F^T F, F the element's constant deformation gradient from its
    /// nodes at x - u to x). Unlike the Green-Lagrange strain, bounded by
    /// -1/2 in compression, it measures compression and extension alike.
    template <int dim>
    double
      element_strain(const ParticleCloud<dim>                &cloud,
                     const std::array<unsigned int, dim + 1> &cell)
    {
      Tensor<2, dim> dx, dX;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int d = 0; d < dim; ++d)
          {
            const unsigned int a = cell[k + 1], o = cell[0];
            dx[d][k] = cloud.position[a][d] - cloud.position[o][d];
            dX[d][k] =
              dx[d][k] - (cloud.displacement[a][d] - cloud.displacement[o][d]);
          }
      if (!(std::abs(determinant(dX)) > 0.))
        return 0.;
      const Tensor<2, dim>          F     = dx * invert(dX);
      const SymmetricTensor<2, dim> C     = symmetrize(transpose(F) * F);
      double                        worst = 0.;
      for (const double c : eigenvalues(C))
        worst = std::max(worst, std::abs(std::sqrt(std::max(c, 0.)) - 1.));
      return worst;
    }
  } // namespace

  template <int dim>
  class FirstStepStrain : public StepModule<dim>
  {
  public:
    /// Above this strain in step 1 the run warns (issue 32: "strains of
    /// the first step above ~0.5").
    static constexpr double limit = 0.5;

    void
      after_update(StepContext<dim> &ctx) override
    {
      if (ctx.step != 1 || ctx.topology == nullptr)
        return;
      const MeshTopology<dim> &mesh  = *ctx.topology;
      double                   worst = 0.;
      unsigned int             where = 0;
      for (unsigned int c = 0; c < mesh.cells.size(); ++c)
        if (const double e = element_strain(ctx.cloud, mesh.cells[c]);
            e > worst)
          {
            worst = e;
            where = c;
          }
      if (!(worst > limit) || !ctx.root)
        return;
      // the cloud and the mesh are whole on every rank: one answer
      const auto    &cell = mesh.cells[where];
      Tensor<1, dim> centre;
      for (const unsigned int p : cell)
        centre += ctx.cloud.position[p] / (dim + 1.);
      const unsigned int body = mesh.cell_body[where];
      ctx.out << "warning: step 1 strained an element of body '"
              << ctx.model.bodies[body].name << "' by " << std::setprecision(3)
              << worst << " (its largest principal strain, "
              << "|stretch - 1|; element at " << format_vector<dim>(centre)
              << " m), more than " << limit
              << " in one step: check the loads and prescribed motions "
                 "against Young's modulus "
              << ctx.model.materials[2 * body]->properties().youngs_modulus
              << " Pa (units: GPa or MPa written as Pa?), and a tool's "
                 "start inside the body; 'pfem input.prm --check' prints "
                 "the set-up's numbers\n";
    }
  };

  PFEM_REGISTER_STEP_MODULE(FirstStepStrain,
                            "first_step_strain",
                            95,
                            95,
                            "warns when step 1 strains an element by more "
                            "than 0.5 (loads or motions against the "
                            "stiffness)")
} // namespace pfem
