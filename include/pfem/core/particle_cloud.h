// The particle cloud: the only state that lives between two PFEM steps
// (the paper's §2.2 and Box 4). Everything else -- the Delaunay mesh, the
// deal.II triangulation, the DoFs, the quadrature-point data -- is rebuilt
// from it every step.
#pragma once

#include <pfem/core/particle_fields.h>

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /// Number of internal variables each particle carries (damage, hardening,
  /// ... of the constitutive laws). The elastic laws use none of them.
  constexpr unsigned int n_internal_variables = 4;

  /// Bits of ParticleCloud::flags.
  namespace ParticleFlags
  {
    /// The particle lies on the free surface of its body (set by the mesher).
    constexpr std::uint8_t free_surface = 1u << 0;
    /// At least one displacement component of the particle is prescribed.
    constexpr std::uint8_t prescribed = 1u << 1;
    /// The particle belongs to no element of the current mesh: it flies
    /// ballistically under gravity (§2.2).
    constexpr std::uint8_t free_flying = 1u << 2;
    /// The particle was inserted by the refinement of the current step.
    constexpr std::uint8_t inserted = 1u << 3;
    /// The particle has left its body (debris, §2.1) and is kept as a free
    /// particle: the mesher leaves it out of its body's mesh (it flies
    /// ballistically, §2.2) until the room that detached it lets it rejoin
    /// (the excavation module, when it is farther than h from where it
    /// left). The marks of the particles about to leave are the excavation
    /// room's own fields (excavation/release_marks.h).
    constexpr std::uint8_t detached = 1u << 4;
  } // namespace ParticleFlags

  /**
   * Structure-of-arrays storage of all particles of all bodies. All vectors
   * have size() entries; index i is one particle. Indices are not stable
   * across insertion/removal; `id` is.
   */
  template <int dim>
  class ParticleCloud
  {
  public:
    using InternalVariables = std::array<double, n_internal_variables>;

    /// Number of particles.
    unsigned int
      size() const
    {
      return static_cast<unsigned int>(position.size());
    }

    /// Append one particle at x with all other fields zero (F = identity)
    /// and return its index.
    unsigned int
      add_particle(const Point<dim>  &x,
                   const unsigned int body_id,
                   const unsigned int material_id,
                   const double       alpha_size)
    {
      const unsigned int i =
        add_core_particle(x, body_id, material_id, alpha_size);
      fields.push_zero();
      return i;
    }

    /// Append a particle whose state is the weighted combination
    /// sum_k w_k * state(parents[k]) (weights should sum to one). Position,
    /// kinematics, stress, strain, F, internal variables and h are
    /// interpolated; body, material and boundary mask are those of
    /// parents[0]. Returns its index.
    unsigned int
      add_interpolated_particle(const std::vector<unsigned int> &parents,
                                const std::vector<double>       &weights);

    /// Remove the particles i with remove[i] == true, compacting every
    /// array and keeping the order of the others.
    void
      remove_particles(const std::vector<bool> &remove);

    /// Reserve storage for n particles.
    void
      reserve(const unsigned int n);

    /// Clear everything.
    void
      clear();

    /// True when all arrays have the same length (a cheap consistency check).
    bool
      is_consistent() const;

    bool
      has_flag(const unsigned int i, const std::uint8_t flag) const
    {
      return (flags[i] & flag) != 0;
    }

    void
      set_flag(const unsigned int i, const std::uint8_t flag, const bool on)
    {
      if (on)
        flags[i] |= flag;
      else
        flags[i] &= static_cast<std::uint8_t>(~flag);
    }

    // ---- kinematics (current configuration) ----
    std::vector<Point<dim>>     position;         ///< x, m
    std::vector<Tensor<1, dim>> displacement;     ///< u = x - X, m
    std::vector<Tensor<1, dim>> velocity;         ///< v, m/s
    std::vector<Tensor<1, dim>> acceleration;     ///< a, m/s^2
    std::vector<Point<dim>>     initial_position; ///< X, m

    // ---- stress state (transferred incrementally, Box 1) ----
    std::vector<SymmetricTensor<2, dim>> stress; ///< Cauchy stress, Pa
    std::vector<SymmetricTensor<2, dim>> strain; ///< accumulated log strain
    /// Deformation gradient with respect to the initial configuration.
    std::vector<Tensor<2, dim>>    deformation_gradient;
    std::vector<InternalVariables> internal; ///< constitutive internal vars

    // ---- labels ----
    std::vector<unsigned int> body;     ///< body index (sub-domain label)
    std::vector<unsigned int> material; ///< material index
    /// Gmsh physical groups / built-in boundary tags this particle lies on,
    /// one bit per tag; the bit of a tag is given by the Bodies room.
    std::vector<std::uint32_t> boundary_mask;
    std::vector<std::uint64_t> id; ///< persistent unique id

    // ---- geometry from the mesher ----
    std::vector<double>         alpha_size; ///< h of Eq. (1), m
    std::vector<Tensor<1, dim>> normal;     ///< outward unit normal (surface)
    std::vector<std::uint8_t>   flags;      ///< ParticleFlags bits

    // ---- every other per-particle field (contact, wear, ...), declared
    // by the room that owns it (particle_fields.h)
    ParticleFields fields;

    /// Declare a field of this cloud (or find it: see
    /// ParticleFields::declare); it starts at zero for every particle.
    template <typename T>
    std::vector<T> &
      declare_field(const ParticleFieldDescription &d)
    {
      return fields.declare<T>(d, size());
    }

    /// The id the next added particle gets. A checkpoint stores it so that
    /// particles inserted after a restart get the ids they would have got
    /// in the uninterrupted run.
    std::uint64_t
      next_particle_id() const
    {
      return next_id;
    }

    /// Restore the id counter (checkpoint restart only; must exceed every
    /// id in use).
    void
      set_next_particle_id(const std::uint64_t n)
    {
      next_id = n;
    }

  private:
    /// add_particle without the fields.
    unsigned int
      add_core_particle(const Point<dim>  &x,
                        const unsigned int body_id,
                        const unsigned int material_id,
                        const double       alpha_size);

    std::uint64_t next_id = 0;
  };

  /// The positions of the nodes of an element.
  template <int dim>
  std::array<Point<dim>, dim + 1>
    cell_vertices(const ParticleCloud<dim>                &cloud,
                  const std::array<unsigned int, dim + 1> &cell)
  {
    std::array<Point<dim>, dim + 1> x;
    for (unsigned int k = 0; k <= dim; ++k)
      x[k] = cloud.position[cell[k]];
    return x;
  }

  /// The material of an element: the one most of its nodes carry (a body
  /// can hold two, by region); a tie takes the lower index, the body's
  /// main Material.
  template <int dim>
  unsigned int
    cell_material(const ParticleCloud<dim>                &cloud,
                  const std::array<unsigned int, dim + 1> &nodes)
  {
    std::array<unsigned int, dim + 1> ids;
    for (unsigned int k = 0; k <= dim; ++k)
      ids[k] = cloud.material[nodes[k]];
    std::sort(ids.begin(), ids.end());
    unsigned int best = ids[0], best_count = 0;
    for (unsigned int k = 0; k <= dim;)
      {
        unsigned int n = 1;
        while (k + n <= dim && ids[k + n] == ids[k])
          ++n;
        if (n > best_count)
          best = ids[k], best_count = n;
        k += n;
      }
    return best;
  }
} // namespace pfem
