// §5.2: the torque of the contact forces on a tool about its axis, and its
// power with the imposed angular velocity. The axis of a body is that of
// the first rigid-motion boundary condition moving particles of it, through
// the motion's current centre.
#include <pfem/bodies/body.h>
#include <pfem/contact/contact.h>
#include <pfem/core/step_module.h>

namespace pfem
{
  template <int dim>
  class ToolTorque : public StepModule<dim>
  {
  public:
    void
      parse_parameters(ParameterHandler &,
                       const ModelDescription<dim> &model) override
    {
      contact_on       = model.contact.get_parameters().enabled;
      has_rigid_motion = false;
      for (const auto &bc : model.conditions)
        has_rigid_motion =
          has_rigid_motion || bc.type == ConditionType::rigid_motion;
    }
    bool
      enabled() const override
    {
      return contact_on && has_rigid_motion;
    }

    void
      initialize(StepContext<dim> &ctx) override
    {
      const auto &conditions = ctx.model.conditions;
      tool_condition.assign(ctx.model.bodies.size(), -1);
      for (unsigned int c = 0; c < conditions.size(); ++c)
        if (conditions[c].type == ConditionType::rigid_motion)
          for (unsigned int p = 0; p < ctx.cloud.size(); ++p)
            if (conditions[c].selects(ctx.cloud, p) &&
                tool_condition[ctx.cloud.body[p]] < 0)
              tool_condition[ctx.cloud.body[p]] = c;
    }

    void
      add_statistics(const StepContext<dim> &ctx,
                     Statistics             &row) const override
    {
      const ParticleCloud<dim> &cloud = ctx.cloud;
      const ContactFields<dim>  contact(ctx.cloud);
      for (unsigned int b = 0; b < tool_condition.size(); ++b)
        if (tool_condition[b] >= 0)
          {
            const auto      &bc     = ctx.model.conditions[tool_condition[b]];
            const Point<dim> c      = bc.rigid_motion_center(ctx.time);
            double           torque = 0.;
            for (unsigned int p = 0; p < cloud.size(); ++p)
              if (cloud.body[p] == b)
                {
                  const Tensor<1, dim> r = cloud.position[p] - c;
                  const Tensor<1, dim> f =
                    contact.normal_force[p] + contact.tangential_force[p];
                  if constexpr (dim == 2)
                    torque += bc.rotation_axis[2] * (r[0] * f[1] - r[1] * f[0]);
                  else
                    torque += cross_product_3d(r, f) * bc.rotation_axis;
                }
            // negative when the ground resists the rotation (the drive then
            // supplies minus this power)
            row.add("contact_torque_" + std::to_string(b + 1), torque);
            row.add("contact_power_" + std::to_string(b + 1),
                    torque * bc.rigid_motion_angular_velocity(ctx.time));
          }
    }

  private:
    bool             contact_on = false, has_rigid_motion = false;
    std::vector<int> tool_condition;
  };

  PFEM_REGISTER_STEP_MODULE(ToolTorque,
                            "tool_torque",
                            25,
                            45,
                            "torque and power of the contact forces about "
                            "the axis of each rigidly driven body (§5.2)")
} // namespace pfem
