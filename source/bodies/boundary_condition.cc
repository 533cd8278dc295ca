// Boundary conditions (subsections "Boundary condition N"): the particle
// set each selects, its value in time (ramped), and the rigid motion of a
// tool (rotation about a moving centre plus translation).
#include <pfem/bodies/body.h>
#include <pfem/core/input.h>
#include <pfem/core/parameter_table.h>

#include <deal.II/base/utilities.h>

#include "bodies_internal.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pfem
{
  using bodies_internal::zero_vector;

  namespace
  {
    /// Integral from 0 to t of the ramp min(s / ramp, 1) (1 when ramp = 0),
    /// s: the ramp is linear then constant, so this is the closed form.
    double
      ramp_integral(const double ramp, const double t)
    {
      if (t <= 0.)
        return 0.;
      if (ramp <= 0.)
        return t;
      if (t <= ramp)
        return 0.5 * t * t / ramp;
      return t - 0.5 * ramp;
    }

    /// "x, y, z" to a unit axis; in 2D it must be along z.
    template <int dim>
    Tensor<1, 3>
      parse_rotation_axis(const std::string &text, const std::string &entry)
    {
      Tensor<1, 3> axis = parse_vector<3>(text, entry);
      const double norm = axis.norm();
      if (!(norm > 0.) || !std::isfinite(norm))
        throw InputError(entry, "the rotation axis must not be zero");
      axis /= norm;
      if (dim == 2 && (std::abs(axis[0]) > 1e-12 || std::abs(axis[1]) > 1e-12))
        throw InputError(entry,
                         "in 2D the rotation is about z: write the axis as "
                         "'0, 0, 1' or '0, 0, -1'");
      return axis;
    }

    /// "t0: vx, vy[, vz]; t1: ..." to (time, velocity) pairs.
    template <int dim>
    std::vector<std::pair<double, Tensor<1, dim>>>
      parse_velocity_schedule(const std::string &text, const std::string &entry)
    {
      std::vector<std::pair<double, Tensor<1, dim>>> schedule;
      for (const std::string &item : Utilities::split_string_list(text, ';'))
        {
          const std::string where = "item " +
                                    std::to_string(schedule.size() + 1) +
                                    " ('" + item + "'): ";
          const auto colon = item.find(':');
          if (colon == std::string::npos)
            throw InputError(entry,
                             where + "write each item as 'time: vx, vy" +
                               std::string(dim == 3 ? ", vz" : "") + "'");
          const std::string time_text = Utilities::trim(item.substr(0, colon));
          double            time      = 0.;
          try
            {
              std::size_t pos = 0;
              time            = std::stod(time_text, &pos);
              if (pos != time_text.size())
                throw std::invalid_argument("trailing characters");
            }
          catch (const std::exception &)
            {
              throw InputError(entry,
                               where + "\"" + time_text + "\" is not a time");
            }
          if (!std::isfinite(time) || time < 0.)
            throw InputError(entry, where + "the times must be >= 0");
          if (!schedule.empty() && !(time > schedule.back().first))
            throw InputError(entry,
                             where + "the times must be strictly increasing");
          Tensor<1, dim> velocity;
          try
            {
              velocity = parse_vector<dim>(item.substr(colon + 1), entry);
            }
          catch (const InputError &e)
            {
              throw InputError(entry, where + e.what());
            }
          schedule.emplace_back(time, velocity);
        }
      return schedule;
    }

    /// The tag N of a Region 'boundary id(N)': a Gmsh physical tag.
    int
      parse_boundary_id(const std::string &region_text,
                        const std::string &entry)
    {
      const auto        open  = region_text.find('(');
      const auto        close = region_text.find(')');
      const std::string digits =
        (open == std::string::npos || close == std::string::npos ||
         close < open) ?
          std::string() :
          Utilities::trim(region_text.substr(open + 1, close - open - 1));
      if (digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(entry,
                         "write a boundary id as 'boundary id(N)' with N "
                         "a number >= 0");
      if (digits.size() > 10 || std::stoll(digits) > 2147483647LL)
        throw InputError(entry,
                         "the boundary id " +
                           (digits.size() > 20 ? digits.substr(0, 20) + "..." :
                                                 digits) +
                           " is out of range (0 to 2147483647, as Gmsh "
                           "physical tags)");
      return std::stoi(digits);
    }
  } // namespace

  namespace
  {
    /// The entries of a "Boundary condition N" subsection.
    template <int dim>
    const auto &
      condition_entries()
    {
      static const ParameterEntry<BoundaryCondition<dim>> entries[] = {
        {"Type",
         "fixed",
         Patterns::Selection("fixed|displacement|velocity|traction|pressure|"
                             "point load|rigid motion")
           .clone(),
         "fixed: the selected Components do not move; displacement: total "
         "displacement Value (m) of the selected particles; velocity: their "
         "velocity Value (m/s); traction: surface traction Value (Pa) on the "
         "free-surface facets whose nodes are all selected (a dead load: fixed "
         "in direction and magnitude per unit current area); pressure: a "
         "normal Pressure (Pa) on the same facets that follows the deformed "
         "surface (a follower load, with its tangent in Newton); point load: "
         "total force Value (N) shared equally by the selected particles (a "
         "dead load); rigid motion: the selected particles move as one rigid "
         "body, turning at Angular velocity about Rotation axis through a "
         "centre that starts at Rotation center and translates with Velocity "
         "schedule (all components are prescribed; the rest of the body stays "
         "free and elastic).",
         nullptr},
        {"Body",
         "",
         Patterns::Anything().clone(),
         "Name or number (1, 2, ...) of the body whose particles are selected; "
         "empty: all bodies.",
         nullptr},
        {"Region",
         "everywhere",
         Patterns::Anything().clone(),
         "Which particles: 'box(x0, y0[, z0]; x1, y1[, z1])', 'ball(cx, cy[, "
         "cz]; r)', 'half-space(px, py[, pz]; nx, ny[, nz])' (points with (x - "
         "p).n >= 0), 'everywhere', or 'boundary id(N)': the particles on the "
         "boundary facets with tag N of the body's initial mesh (needs Body). "
         "Geometric regions are tested on the initial positions, so the set is "
         "fixed during the run.",
         nullptr},
        {"Components",
         dim == 2 ? "x, y" : "x, y, z",
         Patterns::Anything().clone(),
         "For fixed / displacement / velocity: the prescribed components, a "
         "list of x, y, z. Rigid motion always prescribes all components and "
         "ignores this entry.",
         nullptr},
        {"Value",
         zero_vector<dim>(),
         Patterns::Anything().clone(),
         "Vector value: m (displacement), m/s (velocity), Pa (traction) or N "
         "(point load). Ignored for fixed.",
         nullptr},
        {"Pressure",
         "0",
         Patterns::Double().clone(),
         "Pressure: the pressure on the selected free-surface facets, Pa. "
         "Positive pushes into the body (internal pressure, face support, a "
         "lining load); negative pulls. It acts along the normal of the "
         "deformed facet on its current area at every Newton iteration, and "
         "ramps with Ramp time.",
         nullptr},
        {"Ramp time",
         "0",
         Patterns::Double(0.).clone(),
         "The value grows linearly from 0 at t = 0 to Value at t = Ramp time "
         "and stays there; 0: applied at once, s. For rigid motion both the "
         "angular velocity and the translation velocity are multiplied by "
         "min(t / Ramp time, 1), so the tool starts smoothly.",
         &BoundaryCondition<dim>::ramp_time},
        {"Angular velocity",
         "0",
         Patterns::Double().clone(),
         "Rigid motion: rotation rate about Rotation axis, rpm (revolutions "
         "per minute); positive is counter-clockwise seen from the tip of the "
         "axis (right-hand rule).",
         nullptr},
        {"Rotation axis",
         "0, 0, 1",
         Patterns::Anything().clone(),
         "Rigid motion: direction of the rotation axis, three components in 2D "
         "and 3D; it need not be of unit length but must not be zero. In 2D "
         "the rotation is in the plane, about z: the axis must be (0, 0, 1) or "
         "(0, 0, -1), the sign giving the sense.",
         nullptr},
        {"Rotation center",
         zero_vector<dim>(),
         Patterns::Anything().clone(),
         "Rigid motion: a point of the rotation axis at t = 0 (the centre, "
         "which then moves with Velocity schedule), m.",
         nullptr},
        {"Velocity schedule",
         "",
         Patterns::Anything().clone(),
         "Rigid motion: translation velocity of the rotation centre, 't0: vx, "
         "vy[, vz]; t1: vx, vy[, vz]; ...': from time tk (s; strictly "
         "increasing, t0 >= 0) on the velocity is (vx, vy[, vz]) (m/s) until "
         "the next time; before t0 it is zero. Empty: no translation. Example "
         "(penetrate, then cut sideways): '0: 0, -0.01, 0; 2: 0.05, 0, 0'.",
         nullptr},
      };
      return entries;
    }
  } // namespace

  template <int dim>
  void
    BoundaryCondition<dim>::declare_parameters(ParameterHandler &prm)
  {
    declare_entries(prm, condition_entries<dim>());
  }

  template <int dim>
  void
    BoundaryCondition<dim>::parse_parameters(
      ParameterHandler               &prm,
      const std::string              &path,
      const std::vector<std::string> &body_names,
      BoundaryTagRegistry            &registry)
  {
    name                        = path;
    const std::string kind      = prm.get("Type");
    type                        = kind == "fixed" ? ConditionType::fixed :
                                  kind == "displacement" ? ConditionType::displacement :
                                  kind == "velocity" ? ConditionType::velocity :
                                  kind == "traction" ? ConditionType::traction :
                                  kind == "pressure" ? ConditionType::pressure :
                                  kind == "point load" ? ConditionType::point_load :
                                                         ConditionType::rigid_motion;
    const std::string body_text = Utilities::trim(prm.get("Body"));
    body                        = numbers::invalid_unsigned_int;
    if (!body_text.empty())
      {
        for (unsigned int b = 0; b < body_names.size(); ++b)
          if (body_names[b] == body_text || std::to_string(b + 1) == body_text)
            body = b;
        if (body == numbers::invalid_unsigned_int)
          throw InputError(path + "/Body",
                           "no body is called '" + body_text + "'");
      }
    const std::string region_text = Utilities::trim(prm.get("Region"));
    by_boundary_id                = region_text.rfind("boundary id", 0) == 0;
    if (by_boundary_id)
      {
        boundary_id = parse_boundary_id(region_text, path + "/Region");
        if (body == numbers::invalid_unsigned_int)
          throw InputError(path + "/Body",
                           "a 'boundary id' region needs the Body entry");
        tag_bit = static_cast<int>(registry.bit(body, boundary_id));
      }
    else
      {
        try
          {
            region = Region<dim>::parse(region_text);
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(path + "/Region", e.what());
          }
      }
    components.fill(false);
    for (const std::string &c :
         Utilities::split_string_list(prm.get("Components"), ','))
      {
        const int d = c == "x" ? 0 : c == "y" ? 1 : c == "z" ? 2 : -1;
        if (d < 0 || d >= dim)
          throw InputError(path + "/Components",
                           "'" + c + "' is not a component (x, y" +
                             std::string(dim == 3 ? ", z" : "") + ")");
        components[d] = true;
      }
    // A rigid motion moves the whole set: a partial one would not be rigid.
    if (type == ConditionType::rigid_motion)
      components.fill(true);
    if (is_constraint() && std::none_of(components.begin(),
                                        components.end(),
                                        [](bool b) { return b; }))
      throw InputError(path + "/Components", "no component is selected");
    value = parse_vector<dim>(prm.get("Value"), path + "/Value");
    read_numbers(prm, condition_entries<dim>(), *this);
    pressure = 0.;
    if (type == ConditionType::pressure)
      pressure = prm.get_double("Pressure");

    angular_velocity = 0.;
    rotation_axis    = Tensor<1, 3>({0., 0., 1.});
    rotation_center  = Point<dim>();
    velocity_schedule.clear();
    // The motion entries are read only where they act, so that a leftover
    // value in another condition is not an error.
    if (type == ConditionType::rigid_motion)
      {
        angular_velocity =
          prm.get_double("Angular velocity") * 2. * numbers::PI / 60.;
        rotation_axis   = parse_rotation_axis<dim>(prm.get("Rotation axis"),
                                                 path + "/Rotation axis");
        rotation_center = parse_point<dim>(prm.get("Rotation center"),
                                           path + "/Rotation center");
        velocity_schedule =
          parse_velocity_schedule<dim>(prm.get("Velocity schedule"),
                                       path + "/Velocity schedule");
      }
  }

  template <int dim>
  Tensor<1, dim>
    BoundaryCondition<dim>::value_at(const double t) const
  {
    if (ramp_time > 0. && t < ramp_time)
      return (t / ramp_time) * value;
    return value;
  }

  template <int dim>
  double
    BoundaryCondition<dim>::ramp_factor(const double t) const
  {
    if (t <= 0.)
      return ramp_time > 0. ? 0. : 1.;
    if (ramp_time > 0. && t < ramp_time)
      return t / ramp_time;
    return 1.;
  }

  template <int dim>
  double
    BoundaryCondition<dim>::rigid_motion_angular_velocity(const double t) const
  {
    return angular_velocity * ramp_factor(t);
  }

  template <int dim>
  double
    BoundaryCondition<dim>::rigid_motion_angle(const double t) const
  {
    return angular_velocity * ramp_integral(ramp_time, t);
  }

  template <int dim>
  Tensor<1, dim>
    BoundaryCondition<dim>::rigid_motion_translation_velocity(
      const double t) const
  {
    // The last entry that has started; none: at rest.
    Tensor<1, dim> v;
    for (const auto &[start, velocity] : velocity_schedule)
      if (t >= start)
        v = velocity;
    return ramp_factor(t) * v;
  }

  namespace
  {
    /// f(w_k, v_k) for each entry k of a rigid motion's velocity schedule
    /// that has started by t, w_k the integral of the ramp factor over the
    /// part of [t_k, t_k+1) before t (closed form, exact whatever the time
    /// step).
    template <int dim, typename F>
    void
      for_each_schedule_piece(const BoundaryCondition<dim> &bc,
                              const double                  t,
                              const F                      &f)
    {
      const auto &schedule = bc.velocity_schedule;
      for (unsigned int k = 0; k < schedule.size(); ++k)
        {
          const double start = schedule[k].first;
          if (t <= start)
            break;
          const double end =
            k + 1 < schedule.size() ? std::min(t, schedule[k + 1].first) : t;
          f(ramp_integral(bc.ramp_time, end) -
              ramp_integral(bc.ramp_time, start),
            schedule[k].second);
        }
    }
  } // namespace

  template <int dim>
  Point<dim>
    BoundaryCondition<dim>::rigid_motion_center(const double t) const
  {
    // Each entry is a constant velocity times the ramp on [t_k, t_k+1):
    // its contribution is v_k times the integral of the ramp over the part
    // of that interval before t, in closed form so that the centre is
    // exact whatever the time step.
    Point<dim> c = rotation_center;
    for_each_schedule_piece(*this,
                            t,
                            [&](const double ramp, const Tensor<1, dim> &v) {
                              c += ramp * v;
                            });
    return c;
  }

  template <int dim>
  double
    BoundaryCondition<dim>::rigid_motion_advance(const double t) const
  {
    // as rigid_motion_center, with |v_k| for v_k: the ramp factor is >= 0
    double s = 0.;
    for_each_schedule_piece(*this,
                            t,
                            [&](const double ramp, const Tensor<1, dim> &v) {
                              s += ramp * v.norm();
                            });
    return s;
  }

  template <int dim>
  Tensor<1, dim>
    BoundaryCondition<dim>::rotate(const Tensor<1, dim> &y,
                                   const double          phi) const
  {
    const double   c = std::cos(phi), s = std::sin(phi);
    Tensor<1, dim> r;
    if constexpr (dim == 2)
      {
        // The axis is (0, 0, +-1): its sign turns the sense.
        const double sn = rotation_axis[2] > 0. ? s : -s;
        r[0]            = c * y[0] - sn * y[1];
        r[1]            = sn * y[0] + c * y[1];
      }
    else
      {
        const Tensor<1, 3> &n = rotation_axis;
        r = c * y + s * cross_product_3d(n, y) + ((1. - c) * (n * y)) * n;
      }
    return r;
  }

  template <int dim>
  Point<dim>
    BoundaryCondition<dim>::rigid_motion_position(const Point<dim> &x,
                                                  const double      t,
                                                  const double      t_new) const
  {
    // Through the centre and the angle, not by integrating velocities: the
    // positions of successive steps then compose exactly, and a point on
    // the tool never drifts off its circle.
    return rigid_motion_center(t_new) +
           rotate(x - rigid_motion_center(t),
                  rigid_motion_angle(t_new) - rigid_motion_angle(t));
  }

  template <int dim>
  Tensor<1, dim>
    BoundaryCondition<dim>::rigid_motion_velocity(const Point<dim> &x,
                                                  const double      t) const
  {
    const Tensor<1, dim> r     = x - rigid_motion_center(t);
    const double         omega = rigid_motion_angular_velocity(t);
    Tensor<1, dim>       v     = rigid_motion_translation_velocity(t);
    if constexpr (dim == 2)
      {
        const double w = rotation_axis[2] > 0. ? omega : -omega;
        v[0] -= w * r[1];
        v[1] += w * r[0];
      }
    else
      v += omega * cross_product_3d(rotation_axis, r);
    return v;
  }

  template <int dim>
  bool
    BoundaryCondition<dim>::selects(const ParticleCloud<dim> &cloud,
                                    const unsigned int        i) const
  {
    if (body != numbers::invalid_unsigned_int && cloud.body[i] != body)
      return false;
    if (by_boundary_id)
      return tag_bit >= 0 && (cloud.boundary_mask[i] & (1u << tag_bit));
    return region.contains(cloud.initial_position[i]);
  }

  template struct BoundaryCondition<2>;
  template struct BoundaryCondition<3>;
} // namespace pfem
