// The machine-level results of a driven tool (§5): what an engineer sizes
// a roadheader or a TBM with.
//
// A driven body is one moved by a rigid-motion boundary condition (the
// first such condition that selects particles of it): the cutting head of a
// roadheader, the cutter head of a TBM, a single pick or disc. After each
// converged step the contact forces on its particles are reduced to the
// centre of the motion c(t) (§5.2: "the force and moment reactions" give
// "the power and torque needed"):
//   F = sum f_p, the force of the ground on the tool (the contact module
//   writes it, contact_force_<b>_<x>);
//   M = sum (x_p - c) x f_p, its moment about c;
//   torque about the axis a: M . a (contact_torque, negative when the
//   ground resists the rotation); the drive must supply -M . a;
//   thrust: -F . t, t the thrust direction (input; else the rotation axis
//   in 3D, oriented with the advance, and the advance direction in 2D and
//   for a 3D tool that does not rotate);
//   drive power: -(F . v_c + (M . a) omega), the power the drive puts into
//   the ground through the contact at the imposed velocities;
//   cutting energy: the time integral of the drive power (trapezoidal);
//   advance: the distance the centre has travelled.
// Moving averages over a window (Fig. 19's "averaged contact interaction
// curve") are time-weighted over the steps that end in the window. The
// specific energy, the figure of merit of rock cutting, is the cutting
// energy of all driven bodies over the volume that has left the bodies the
// tools excavate (the excavation module's removed_volume_<b>, of the bodies
// with an excavated volume), at the physical rate (times
// excavated_volume_physical_<b> / excavated_volume_<b>, 1 / the
// acceleration factor; in 2D times the thickness). The law's excavated
// volume itself is not used: a particle leaves only when the law has taken
// its share, and a large coefficient books far more than leaves.
#include <pfem/bodies/body.h>
#include <pfem/bodies/drives.h>
#include <pfem/contact/contact.h>
#include <pfem/core/checkpoint_group.h>
#include <pfem/core/format.h>
#include <pfem/core/input.h>
#include <pfem/core/step_module.h>
#include <pfem/excavation/excavation_summary.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <ostream>
#include <sstream>

namespace pfem
{
  template <int dim>
  class Machine : public StepModule<dim>
  {
  public:
    static void
      declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Machine");
      prm.declare_entry(
        "Averaging window",
        "1",
        Patterns::Double(0.),
        "Length of the moving average of thrust, torque and power (Fig. "
        "19's averaged contact interaction curve), s: the columns "
        "thrust_avg_<b>, drive_torque_avg_<b>, drive_power_avg_<b> are "
        "the time-weighted means over the steps that end within the last "
        "window. 0: the step values.");
      prm.declare_entry(
        "Thrust direction",
        "",
        Patterns::Anything(),
        "Direction of the thrust 'x, y[, z]' (normalized): the thrust of "
        "a driven body is minus its contact resultant along it, the force "
        "the machine must push with. Empty: in 3D the rotation axis of "
        "the body's rigid motion, oriented with its advance (a TBM's "
        "thrust); in 2D, and in 3D without rotation, the direction of the "
        "current advance velocity (no thrust while the centre is at "
        "rest).");
      prm.leave_subsection();
    }

    void
      parse_parameters(ParameterHandler            &prm,
                       const ModelDescription<dim> &model) override
    {
      contact_on       = run_contact(model).get_parameters().enabled;
      has_rigid_motion = false;
      for (const auto &bc : model.conditions)
        has_rigid_motion =
          has_rigid_motion || bc.type == ConditionType::rigid_motion;
      thickness = model.thickness;
      prm.enter_subsection("Machine");
      window                 = prm.get_double("Averaging window");
      const std::string text = Utilities::trim(prm.get("Thrust direction"));
      prm.leave_subsection();
      fixed_direction = !text.empty();
      if (fixed_direction)
        {
          direction = parse_vector<dim>(text, "Machine/Thrust direction");
          if (!(direction.norm() > 0.))
            throw InputError("Machine/Thrust direction",
                             "the thrust direction must not be zero");
          direction /= direction.norm();
        }
    }
    bool
      enabled() const override
    {
      return contact_on && has_rigid_motion;
    }

    void
      initialize(StepContext<dim> &ctx) override
    {
      const std::vector<int> condition =
        drive_conditions(ctx.model.conditions,
                         ctx.cloud,
                         ctx.model.bodies.size());
      drives.clear();
      for (unsigned int b = 0; b < condition.size(); ++b)
        if (condition[b] >= 0)
          {
            Drive d;
            d.body      = b;
            d.condition = condition[b];
            drives.push_back(d);
          }
    }

    void
      at_start(const StepContext<dim> &ctx) override
    {
      for (Drive &d : drives)
        {
          measure(ctx, d);
          d.previous_power = d.drive_power;
        }
    }

    void
      after_update(StepContext<dim> &ctx) override
    {
      for (Drive &d : drives)
        {
          measure(ctx, d);
          d.energy += 0.5 * ctx.dt * (d.previous_power + d.drive_power);
          d.previous_power = d.drive_power;
          d.elapsed += ctx.dt;
          d.thrust_impulse += ctx.dt * d.thrust;
          d.torque_impulse += ctx.dt * d.drive_torque;
          d.peak_thrust = std::max(d.peak_thrust, d.thrust);
          d.peak_torque = std::max(d.peak_torque, d.drive_torque);
          d.peak_power  = std::max(d.peak_power, d.drive_power);
          d.history.push_back(
            {{ctx.time, ctx.dt, d.thrust, d.drive_torque, d.drive_power}});
          while (d.history.size() > 1 &&
                 d.history.front()[0] <= ctx.time - window * (1. + 1e-12))
            d.history.pop_front();
        }
    }

    void
      add_statistics(const StepContext<dim> &ctx,
                     Statistics             &row) const override
    {
      double energy = 0.;
      for (const Drive &d : drives)
        {
          const std::string s = "_" + std::to_string(d.body + 1);
          row.add("contact_torque" + s, d.torque);
          row.add("contact_power" + s, d.contact_power);
          // the resultant F itself is the contact module's
          // contact_force_<b>_<x>
          if (dim == 3)
            for (unsigned int i = 0; i < 3; ++i)
              row.add("machine_moment" + s + "_" + axis_name(i), d.moment[i]);
          row.add("thrust" + s, d.thrust);
          row.add("drive_torque" + s, d.drive_torque);
          row.add("drive_power" + s, d.drive_power);
          const auto avg = average(d);
          row.add("thrust_avg" + s, avg[0]);
          row.add("drive_torque_avg" + s, avg[1]);
          row.add("drive_power_avg" + s, avg[2]);
          row.add("advance" + s, d.advance);
          row.add("advance_rate" + s, d.advance_rate);
          row.add("cutting_energy" + s, d.energy);
          energy += d.energy;
        }
      // the excavation module's volumes (it runs before this module): the
      // volume that has left each excavated body, at the physical rate
      const ExcavationVolumes *excavation =
        ctx.model.parts.template find<ExcavationVolumes>();
      double volume = excavation ? excavation->removed_volume_physical() : 0.;
      if (excavation)
        {
          volume *= dim == 2 ? thickness : 1.;
          specific_energy     = volume > 0. ? energy / volume : 0.;
          removed_volume      = volume;
          has_specific_energy = true;
          row.add("specific_energy", specific_energy);
        }
    }

    void
      write_summary(const StepContext<dim> &ctx,
                    std::ostream           &out) const override
    {
      for (const Drive &d : drives)
        {
          if (d.elapsed == 0.)
            continue;
          const double T   = d.elapsed;
          const auto  &bc  = ctx.model.conditions[d.condition];
          const auto   avg = average(d);
          // a run shorter than the window averages over all of it
          std::ostringstream last;
          last << "last " << std::min(window, T) << " s";
          out << "machine (body " << d.body + 1 << ", driven by boundary "
              << "condition " << d.condition + 1 << "): thrust mean "
              << d.thrust_impulse / T << " / peak " << d.peak_thrust << " / "
              << last.str() << " " << avg[0] << " N, drive torque mean "
              << d.torque_impulse / T << " / peak " << d.peak_torque << " / "
              << last.str() << " " << avg[1] << " N m\n  drive power mean "
              << d.energy / T << " / peak " << d.peak_power << " / "
              << last.str() << " " << avg[2] << " W, cutting energy "
              << d.energy << " J, advance " << d.advance << " m (mean rate "
              << d.advance / T << " m/s), "
              << std::abs(bc.rigid_motion_angle(ctx.time)) / (2. * M_PI)
              << " revolutions\n";
          if (T < window)
            out << "  (the run, " << T
                << " s, is shorter than Machine/Averaging window " << window
                << " s: its 'last' averages are over all of it)\n";
        }
      if (has_specific_energy && !(removed_volume > 0.))
        out << "specific energy: none yet (no rock has left the excavated "
               "bodies)\n";
      else if (has_specific_energy)
        out << "specific energy: " << specific_energy << " J/m^3 ("
            << specific_energy * 1e-6
            << " MJ/m^3; the cutting energy over the volume removed from "
               "the rock, at the physical rate)\n";
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      // one row per drive (in the order of the bodies)
      items.add("energy", drives, &Drive::energy);
      items.add("previous_power", drives, &Drive::previous_power);
      items.add("elapsed", drives, &Drive::elapsed);
      items.add("thrust_impulse", drives, &Drive::thrust_impulse);
      items.add("torque_impulse", drives, &Drive::torque_impulse);
      items.add("peak_thrust", drives, &Drive::peak_thrust);
      items.add("peak_torque", drives, &Drive::peak_torque);
      items.add("peak_power", drives, &Drive::peak_power);
      // the averaging window of each drive, as long as it is
      for (Drive &d : drives)
        items.add_resizable("history_" + std::to_string(d.body + 1), d.history);
    }

  private:
    struct Drive
    {
      unsigned int body = 0, condition = 0;
      // the step's values
      Tensor<1, dim> force;
      Tensor<1, 3>   moment;
      double torque = 0., contact_power = 0., thrust = 0., drive_torque = 0.,
             drive_power = 0., advance = 0., advance_rate = 0.;
      // over the run (checkpointed)
      double energy = 0., previous_power = 0., elapsed = 0.,
             thrust_impulse = 0., torque_impulse = 0., peak_thrust = -1e300,
             peak_torque = -1e300, peak_power = -1e300;
      /// (end time, dt, thrust, torque, power) of the steps in the window
      std::deque<std::array<double, 5>> history;
    };

    /// The step's contact resultant of d's body reduced to the centre.
    void
      measure(const StepContext<dim> &ctx, Drive &d) const
    {
      const ParticleCloud<dim> &cloud = ctx.cloud;
      const ContactFields<dim>  contact(ctx.cloud);
      const auto               &bc = ctx.model.conditions[d.condition];
      const Point<dim>          c  = bc.rigid_motion_center(ctx.time);
      d.force                      = Tensor<1, dim>();
      d.moment                     = Tensor<1, 3>();
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.body[p] == d.body)
          {
            const Tensor<1, dim> r = cloud.position[p] - c;
            const Tensor<1, dim> f =
              contact.normal_force[p] + contact.tangential_force[p];
            d.force += f;
            if constexpr (dim == 2)
              d.moment[2] += r[0] * f[1] - r[1] * f[0];
            else
              d.moment += cross_product_3d(r, f);
          }
      const double         omega = bc.rigid_motion_angular_velocity(ctx.time);
      const Tensor<1, dim> v = bc.rigid_motion_translation_velocity(ctx.time);
      d.torque               = d.moment * bc.rotation_axis;
      d.contact_power        = d.torque * omega;
      d.drive_torque         = -d.torque + 0.; // + 0.: no -0 out of contact
      d.drive_power          = -(d.force * v + d.contact_power) + 0.;
      d.advance              = bc.rigid_motion_advance(ctx.time);
      d.advance_rate         = v.norm();
      Tensor<1, dim> t;
      if (fixed_direction)
        t = direction;
      else if (dim == 3 && bc.angular_velocity != 0.)
        {
          for (unsigned int i = 0; i < dim; ++i)
            t[i] = bc.rotation_axis[i];
          if (t * v < 0.)
            t = -t;
        }
      else if (v.norm() > 0.)
        t = v / v.norm();
      d.thrust = -(d.force * t) + 0.;
    }

    /// The moving averages of thrust, drive torque and drive power.
    std::array<double, 3>
      average(const Drive &d) const
    {
      std::array<double, 3> a{{d.thrust, d.drive_torque, d.drive_power}};
      if (window > 0. && !d.history.empty())
        {
          double T = 0.;
          a        = {{0., 0., 0.}};
          for (const auto &e : d.history)
            {
              T += e[1];
              for (unsigned int i = 0; i < 3; ++i)
                a[i] += e[1] * e[2 + i];
            }
          for (double &x : a)
            x /= T > 0. ? T : 1.;
        }
      return a;
    }

    bool               contact_on = false, has_rigid_motion = false;
    bool               fixed_direction = false;
    Tensor<1, dim>     direction;
    double             window    = 1.;
    double             thickness = 1.;
    std::vector<Drive> drives;
    /// Set where the step's row is written (add_statistics is const, the
    /// excavated volume is only in the row); none without excavation.
    mutable double specific_energy     = 0.;
    mutable double removed_volume      = 0.;
    mutable bool   has_specific_energy = false;
  };

  PFEM_REGISTER_STEP_MODULE(Machine,
                            "machine",
                            60,
                            45,
                            "machine-level results of each rigidly driven "
                            "body (§5): contact resultant reduced to the "
                            "centre, thrust, drive torque and power, their "
                            "moving averages, advance, cutting energy and "
                            "the specific energy of excavation")
} // namespace pfem
