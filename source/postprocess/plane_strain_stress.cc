// The out-of-plane stress of plane strain (2D): eps_zz = 0 leaves a
// sigma_zz that the in-plane solve does not carry. This module evaluates it
// from each particle's law (Material::out_of_plane_stress) after every
// update and at t = 0, as the per-particle field "stress_zz", and lends it
// as an OutOfPlaneStress; the VTU output writes it as the zz component of
// "stress" and includes it in "von_mises" and "pressure".
#include <pfem/core/step_module.h>
#include <pfem/materials/material.h>
#include <pfem/postprocess/plane_strain_stress.h>

namespace pfem
{
  template <int dim>
  class PlaneStrainStress : public StepModule<dim>, public OutOfPlaneStress<dim>
  {
  public:
    bool
      enabled() const override
    {
      return dim == 2;
    }

    void
      initialize(StepContext<dim> &ctx) override
    {
      ParticleFieldDescription d;
      d.name         = "stress_zz";
      d.owner        = "plane_strain";
      d.on_insertion = OnInsertion::interpolate;
      // recomputed from the state before every output, and written as the
      // zz component of "stress"
      d.checkpoint = false;
      d.output     = false;
      ctx.cloud.template declare_field<double>(d);
      evaluate(ctx);
    }
    void
      lend(TypedParts &parts) const override
    {
      parts.lend(static_cast<const OutOfPlaneStress<dim> &>(*this));
    }
    const std::vector<double> &
      stress_zz(const ParticleCloud<dim> &cloud) const override
    {
      return cloud.fields.template get<double>("stress_zz");
    }
    void
      at_start(const StepContext<dim> &ctx) override
    {
      evaluate(ctx);
    }
    void
      after_update(StepContext<dim> &ctx) override
    {
      evaluate(ctx);
    }

  private:
    static void
      evaluate(const StepContext<dim> &ctx)
    {
      auto &cloud = ctx.cloud;
      auto &szz   = cloud.fields.template get<double>("stress_zz");
      for (unsigned int p = 0; p < cloud.size(); ++p)
        szz[p] = ctx.model.materials[cloud.material[p]]->out_of_plane_stress(
          cloud.stress[p], cloud.deformation_gradient[p], cloud.internal[p]);
    }
  };

  PFEM_REGISTER_STEP_MODULE(PlaneStrainStress,
                            "plane_strain",
                            45,
                            48,
                            "sigma_zz of plane strain (2D) for the output")
} // namespace pfem
