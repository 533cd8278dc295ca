// Bodies: what each body is made of, where its particles come from, how it
// starts moving; and the loads and prescribed motions on particle sets.
#pragma once

#include <pfem/core/particle_cloud.h>
#include <pfem/geometry/initial_mesh.h>
#include <pfem/geometry/region.h>
#include <pfem/materials/material.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pfem
{
  /**
   * One body of the input: subsection "Body N".
   */
  template <int dim>
  struct BodyDescription
  {
    std::string name;
    std::string source = "rectangle"; ///< generator name or "gmsh"
    std::string mesh_file;            ///< Gmsh file (source = gmsh)
    /// A .geo Mesh file: how Gmsh meshes it.
    GmshGeometryOptions geometry_options;
    Point<dim>          corner_1, corner_2; ///< rectangle / box
    Point<dim>          center; ///< disk, annulus, sphere; cylinder base
    double              radius       = 0.5;
    double              inner_radius = 0.25;
    double              height       = 1.;
    double              spacing      = 0.1; ///< particle distance h, m
    Tensor<1, dim>      translation;        ///< shift of a Gmsh mesh, m
    MaterialProperties  material;
    Tensor<1, dim>      initial_velocity;
    /// Particles initially inside this region take region_material instead
    /// of material (e.g. a damage law in the excavation region, §5.1).
    bool               has_material_region = false;
    Region<dim>        material_region;
    MaterialProperties region_material;

    /// Index of the material of a particle of body b at x in the list the
    /// simulator builds: 2 b for the body's Material, 2 b + 1 for its
    /// Region material.
    unsigned int
      material_index(const unsigned int body_index, const Point<dim> &x) const
    {
      return 2 * body_index +
             ((has_material_region && material_region.contains(x)) ? 1 : 0);
    }

    /// Entries of one "Body N" subsection (the caller enters it).
    static void
      declare_parameters(ParameterHandler &prm);
    /// Reads and checks; `path` is "Body N" for error messages. Relative
    /// mesh file names are taken relative to input_directory.
    void
      parse_parameters(ParameterHandler  &prm,
                       const std::string &path,
                       const std::string &input_directory);

    /// The initial simplex mesh of the body (generator or Gmsh file).
    InitialMesh<dim>
      make_initial_mesh() const;

    /// Names of the geometry sources the Geometry entry accepts.
    static std::string
      source_names();
  };

  /**
   * Bits of ParticleCloud::boundary_mask: one per (body, boundary tag) pair
   * that some boundary condition refers to.
   */
  class BoundaryTagRegistry
  {
  public:
    /// The bit of (body, tag), registering it; throws InputError when more
    /// than 32 pairs are used.
    unsigned int
      bit(const unsigned int body, const int tag);
    /// The bit of a registered pair, or -1.
    int
      find(const unsigned int body, const int tag) const;

  private:
    std::map<std::pair<unsigned int, int>, unsigned int> bits;
  };

  /// Append the vertices of a body's initial mesh to the cloud as particles
  /// (body, material, initial velocity, boundary bits of the registered
  /// tags). Returns the mesh's cells in cloud indices.
  template <int dim>
  std::vector<std::array<unsigned int, dim + 1>>
    add_body_particles(ParticleCloud<dim>         &cloud,
                       const unsigned int          body_index,
                       const BodyDescription<dim> &body,
                       const InitialMesh<dim>     &mesh,
                       const BoundaryTagRegistry  &registry);

  /// Kinds of boundary conditions.
  enum class ConditionType
  {
    fixed,        ///< the selected components do not move
    displacement, ///< prescribed total displacement u(t), m
    velocity,     ///< prescribed velocity v(t), m/s
    traction,     ///< surface traction on free-surface facets, Pa
    point_load,   ///< total force split equally among the particles, N
    rigid_motion, ///< imposed rotation about a moving centre plus translation
    pressure      ///< normal pressure on free-surface facets that follows
                  ///< the deformed surface (a follower load), Pa
  };

  /**
   * One "Boundary condition N" subsection: a particle set (a geometric
   * region or a boundary id of a body's initial mesh, optionally limited to
   * one body) and what acts on it.
   */
  template <int dim>
  struct BoundaryCondition
  {
    std::string   name;
    ConditionType type = ConditionType::fixed;
    unsigned int  body = numbers::invalid_unsigned_int; ///< all if invalid
    bool          by_boundary_id = false;
    int           boundary_id    = 0;
    Region<dim>   region;
    std::array<bool, dim> components{};
    Tensor<1, dim>        value;
    double                ramp_time = 0.; ///< value ramps linearly from 0, s
    /// Pressure: the pressure on the selected facets, Pa; positive pushes
    /// into the body (along the inward normal of the deformed facet).
    double pressure = 0.;
    int    tag_bit  = -1; ///< bit in boundary_mask (boundary id)

    /// Rigid motion: angular velocity about the axis after the ramp, rad/s
    /// (the input is in rpm; positive is counter-clockwise seen from the tip
    /// of the axis).
    double angular_velocity = 0.;
    /// Rigid motion: unit rotation axis. In 2D it is (0, 0, +-1): the plane
    /// rotation, its sign the sense.
    Tensor<1, 3> rotation_axis{{0., 0., 1.}};
    /// Rigid motion: position of the rotation centre at t = 0, m.
    Point<dim> rotation_center;
    /// Rigid motion: translation velocity of the centre (before the ramp),
    /// m/s: velocity_schedule[k].second from velocity_schedule[k].first
    /// (s, strictly increasing) on; zero before the first time.
    std::vector<std::pair<double, Tensor<1, dim>>> velocity_schedule;

    static void
      declare_parameters(ParameterHandler &prm);
    /// body_names resolves the Body entry; registers boundary ids.
    void
      parse_parameters(ParameterHandler               &prm,
                       const std::string              &path,
                       const std::vector<std::string> &body_names,
                       BoundaryTagRegistry            &registry);

    /// Value at time t (ramped).
    Tensor<1, dim>
      value_at(const double t) const;

    /// Pressure at time t (ramped), Pa.
    double
      pressure_at(const double t) const
    {
      return pressure * ramp_factor(t);
    }

    /// Ramp factor min(t / Ramp time, 1) (1 without a ramp, 0 for t < 0).
    double
      ramp_factor(const double t) const;

    /// Rigid motion: angular velocity at time t (ramped), rad/s.
    double
      rigid_motion_angular_velocity(const double t) const;
    /// Rigid motion: rotation angle theta(t) = integral of the angular
    /// velocity from 0 to t, rad.
    double
      rigid_motion_angle(const double t) const;
    /// Rigid motion: translation velocity of the centre at time t (ramped
    /// schedule), m/s.
    Tensor<1, dim>
      rigid_motion_translation_velocity(const double t) const;
    /// Rigid motion: the centre c(t) = c0 + integral of the translation
    /// velocity from 0 to t: the point the rotation is about, m.
    Point<dim>
      rigid_motion_center(const double t) const;
    /// Rigid motion: the distance the centre has travelled from 0 to t (the
    /// integral of the speed |v|), m.
    double
      rigid_motion_advance(const double t) const;
    /// Rigid motion: where a point that is at x at time t is at time t_new:
    /// c(t_new) + R(theta(t_new) - theta(t)) (x - c(t)).
    Point<dim>
      rigid_motion_position(const Point<dim> &x,
                            const double      t,
                            const double      t_new) const;
    /// Rigid motion: velocity at time t of the point at x, v(t) + omega(t)
    /// axis x (x - c(t)), m/s.
    Tensor<1, dim>
      rigid_motion_velocity(const Point<dim> &x, const double t) const;
    /// Rotates y by the angle phi about rotation_axis (Rodrigues' formula;
    /// in 2D the plane rotation).
    Tensor<1, dim>
      rotate(const Tensor<1, dim> &y, const double phi) const;

    /// Whether particle i belongs to the set.
    bool
      selects(const ParticleCloud<dim> &cloud, const unsigned int i) const;

    /// True for fixed / displacement / velocity / rigid motion.
    bool
      is_constraint() const
    {
      return type == ConditionType::fixed ||
             type == ConditionType::displacement ||
             type == ConditionType::velocity ||
             type == ConditionType::rigid_motion;
    }
  };
} // namespace pfem
