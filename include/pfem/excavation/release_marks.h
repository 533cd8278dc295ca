// The excavation room's marks on the particles that leave their body at
// the start of the next step (§4.2 Fig. 15, §4.3): two per-particle fields
// of the room, not bits of the core's flag byte (issue 29). Core keeps
// only what the mesher reads: ParticleFlags::detached.
#pragma once

#include <pfem/core/particle_cloud.h>

#include <cstdint>
#include <vector>

namespace pfem
{
  /**
   * The two marks, declared (or found) on the cloud. Every user in the
   * room constructs this before it reads a mark, so each exists whichever
   * of the room's modules is enabled. An inserted particle gets 0 (a
   * fresh particle is marked for nothing); the marks are checkpointed
   * (they are set at the end of one step and read at the start of the
   * next) and not written to the VTU output.
   */
  template <int dim>
  struct ReleaseMarks
  {
    explicit ReleaseMarks(ParticleCloud<dim> &cloud)
        : damage_released(declare(cloud, damage_released_name))
        , excavated(declare(cloud, excavated_name))
    {
    }

    /// 1: the particle reached its law's Release damage on the free
    /// surface at the end of the last step (§4.3); it is removed before
    /// the next mesh is built.
    std::vector<std::uint8_t> &damage_released;
    /// 1: its accumulated wear or excavation volume reached its share of
    /// the body at the end of the last step (§4.2, Fig. 15); it leaves the
    /// body (deleted, or as debris) before the next mesh.
    std::vector<std::uint8_t> &excavated;

    static constexpr const char *damage_released_name = "damage_released";
    static constexpr const char *excavated_name       = "excavated";

    /// A mark, read-only (throws std::logic_error when no ReleaseMarks
    /// was constructed on the cloud).
    static const std::vector<std::uint8_t> &
      get(const ParticleCloud<dim> &cloud, const char *name)
    {
      return cloud.fields.template get<std::uint8_t>(name);
    }

  private:
    static std::vector<std::uint8_t> &
      declare(ParticleCloud<dim> &cloud, const char *name)
    {
      ParticleFieldDescription d;
      d.name         = name;
      d.owner        = "excavation";
      d.on_insertion = OnInsertion::zero;
      d.output       = false;
      d.checkpoint   = true;
      return cloud.template declare_field<std::uint8_t>(d);
    }
  };
} // namespace pfem
