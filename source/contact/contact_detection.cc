// Contact detection (§3): the contact elements of a new mesh, interface
// elements between bodies (Fig. 8) and self-contact elements between the
// surfaces of one body (Box 3), each with its geometry frozen at t (the
// formulation is summarised in include/pfem/contact/contact.h).
#include <pfem/contact/contact.h>
#include <pfem/contact/simplex_distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfem
{
  namespace
  {
    /// P1 shape-function gradients of a simplex; false when degenerate.
    template <int dim>
    bool
      shape_gradients(const std::array<Point<dim>, dim + 1> &x,
                      std::array<Tensor<1, dim>, dim + 1>   &grad,
                      double                                &volume)
    {
      Tensor<2, dim> jac; // columns x_k - x_0
      for (unsigned int k = 1; k <= dim; ++k)
        for (unsigned int d = 0; d < dim; ++d)
          jac[d][k - 1] = x[k][d] - x[0][d];
      const double det = determinant(jac);
      volume           = std::abs(det) / (dim == 2 ? 2. : 6.);
      double scale     = 0.;
      for (unsigned int k = 1; k <= dim; ++k)
        scale = std::max(scale, x[k].distance(x[0]));
      if (!(std::abs(det) > 1e-12 * std::pow(scale, dim)))
        return false;
      const Tensor<2, dim> inv = invert(jac);
      grad[0]                  = Tensor<1, dim>();
      for (unsigned int k = 1; k <= dim; ++k)
        {
          for (unsigned int d = 0; d < dim; ++d)
            grad[k][d] = inv[k - 1][d];
          grad[0] -= grad[k];
        }
      return true;
    }

    /// Unit normal of the sub-simplex of side A (a facet: its normal; in
    /// 3D two edges: their common normal), sign not fixed; zero when
    /// degenerate.
    template <int dim>
    Tensor<1, dim>
      side_normal(const std::vector<Point<dim>> &a,
                  const std::vector<Point<dim>> &b)
    {
      Tensor<1, dim> n;
      if constexpr (dim == 2)
        {
          // a is an edge (two nodes)
          const Tensor<1, 2> e = a[1] - a[0];
          n[0]                 = -e[1];
          n[1]                 = e[0];
        }
      else
        {
          if (a.size() == 3)
            n = cross_product_3d(a[1] - a[0], a[2] - a[0]);
          else
            n = cross_product_3d(a[1] - a[0], b[1] - b[0]);
        }
      const double norm = n.norm();
      return norm > 0. ? n / norm : Tensor<1, dim>();
    }

    /// Unit right-hand normal of a free-surface facet (MeshTopology::
    /// boundary_faces: out of its body); zero when degenerate.
    template <int dim>
    Tensor<1, dim>
      face_normal(const std::vector<Point<dim>> &f)
    {
      Tensor<1, dim> n;
      if constexpr (dim == 2)
        {
          const Tensor<1, 2> e = f[1] - f[0];
          n[0]                 = e[1];
          n[1]                 = -e[0];
        }
      else
        n = cross_product_3d(f[1] - f[0], f[2] - f[0]);
      const double norm = n.norm();
      return norm > 0. ? n / norm : Tensor<1, dim>();
    }

    /// How far the foot of the contact normal may lie outside a side's
    /// facet or edge, in barycentric units (see form_geometry).
    constexpr double maximum_foot_offset = 2.;

    /// The stick memory of the last step: the contact status and tangential
    /// traction of every particle (none before the first update).
    template <int dim>
    class StickMemory
    {
    public:
      explicit StickMemory(const ParticleCloud<dim> &cloud)
      {
        if (cloud.fields.has(ContactFields<dim>::status_name))
          {
            status = &cloud.fields.template get<std::uint8_t>(
              ContactFields<dim>::status_name);
            traction = &cloud.fields.template get<Tensor<1, dim>>(
              ContactFields<dim>::traction_name);
          }
      }

      /// The tangential traction the element's nodes carried at the end of
      /// the last step (stored as acting on each node's own body; side A's
      /// view here), and whether they were slipping.
      void
        recall(ContactElement<dim> &e) const
      {
        const Tensor<1, dim> &n = e.normal;
        Tensor<1, dim>        t;
        unsigned int          n_memory = 0, n_slip = 0;
        for (unsigned int k = 0; k <= dim && status != nullptr; ++k)
          {
            const unsigned int p = e.nodes[k];
            if ((*status)[p] == ContactStatus::open)
              continue;
            t += e.on_side_b[k] ? -(*traction)[p] : (*traction)[p];
            ++n_memory;
            if ((*status)[p] == ContactStatus::slip)
              ++n_slip;
          }
        if (n_memory > 0)
          {
            t /= double(n_memory);
            e.traction_old = t - (t * n) * n;
            e.was_slipping = 2 * n_slip >= n_memory;
          }
      }

    private:
      const std::vector<std::uint8_t>   *status   = nullptr;
      const std::vector<Tensor<1, dim>> *traction = nullptr;
    };

    /// Surface connectivity for Box 3 step 2: pairs of particles joined by
    /// an edge of a free-surface facet of the mesh.
    class SurfaceEdges
    {
    public:
      template <int dim>
      explicit SurfaceEdges(const MeshTopology<dim> &topology)
      {
        for (const auto &face : topology.boundary_faces)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = a + 1; b < dim; ++b)
              edges.emplace_back(std::min(face[a], face[b]),
                                 std::max(face[a], face[b]));
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      }

      bool
        connected(const unsigned int i, const unsigned int j) const
      {
        return std::binary_search(edges.begin(),
                                  edges.end(),
                                  std::make_pair(std::min(i, j),
                                                 std::max(i, j)));
      }

    private:
      std::vector<std::pair<unsigned int, unsigned int>> edges;
    };

    /// For the gap of a node beside a facet (form_geometry): the node's
    /// signed distance from the surface of body A around it, over the
    /// free-surface facets at its neighbours in A across the interface
    /// elements. The search structures are built on the first such node of
    /// a detection; each node's distance is computed once.
    template <int dim>
    class SurfaceGap
    {
    public:
      SurfaceGap(const ParticleCloud<dim> &cloud,
                 const MeshTopology<dim>  &topology)
          : cloud(cloud)
          , topology(topology)
      {
      }

      double
        operator()(const unsigned int p, const unsigned int body_a)
      {
        if (across.empty())
          build();
        if (surface_gap_body[p] == body_a)
          return surface_gap_of[p];
        const Point<dim>       &y       = cloud.position[p];
        double                  surface = -std::numeric_limits<double>::max();
        double                  nearest = 0.;
        bool                    found   = false;
        std::vector<Point<dim>> fx(dim);
        // The sign is the nearest facet's: behind it and over it, the node
        // has penetrated by its height. A node behind some other facet's
        // plane and over that facet is not inside the body when a nearer
        // facet has it in front (a crease of a crushed groove's wall, a
        // thin piece): taking the least signed value over all facets made
        // such a node a penetration as deep as the far facet (measured
        // beside the 17-inch disc's rim: -0.65 mm, 1e8 N).
        for (const unsigned int q : across[p])
          if (cloud.body[q] == body_a)
            for (unsigned int f = faces_at_start[q]; f < faces_at_start[q + 1];
                 ++f)
              {
                const auto &face = topology.boundary_faces[faces_at[f]];
                for (unsigned int k = 0; k < dim; ++k)
                  fx[k] = cloud.position[face[k]];
                const double distance = simplex::hull_distance<dim>({y}, fx);
                const double height   = (y - fx[0]) * face_normal<dim>(fx);
                // behind the facet, over it
                const double signed_distance =
                  (height < 0. && distance <= -height * (1. + 1e-9)) ? height :
                                                                       distance;
                const double tie = 1e-12 * distance;
                if (!found || distance < nearest - tie)
                  {
                    nearest = distance;
                    surface = signed_distance;
                  }
                else if (distance <= nearest + tie)
                  surface = std::min(surface, signed_distance);
                found = true;
              }
        surface_gap_of[p]   = surface;
        surface_gap_body[p] = body_a;
        return surface;
      }

    private:
      void
        build()
      {
        const unsigned int n_particles = cloud.size();
        // the free-surface facets at each particle (CSR)
        faces_at_start.assign(n_particles + 1, 0);
        for (const auto &face : topology.boundary_faces)
          for (const unsigned int q : face)
            ++faces_at_start[q + 1];
        for (unsigned int q = 0; q < n_particles; ++q)
          faces_at_start[q + 1] += faces_at_start[q];
        faces_at.resize(faces_at_start.back());
        std::vector<unsigned int> fill(faces_at_start.begin(),
                                       faces_at_start.end() - 1);
        for (unsigned int f = 0; f < topology.boundary_faces.size(); ++f)
          for (const unsigned int q : topology.boundary_faces[f])
            faces_at[fill[q]++] = f;
        // each particle's neighbours in other bodies
        across.resize(n_particles);
        for (const auto &c : topology.interface_cells)
          for (const unsigned int a : c)
            for (const unsigned int b : c)
              if (cloud.body[a] != cloud.body[b])
                across[a].push_back(b);
        for (auto &v : across)
          {
            std::sort(v.begin(), v.end());
            v.erase(std::unique(v.begin(), v.end()), v.end());
          }
        surface_gap_of.assign(n_particles, 0.);
        surface_gap_body.assign(n_particles, numbers::invalid_unsigned_int);
      }

      const ParticleCloud<dim>              &cloud;
      const MeshTopology<dim>               &topology;
      std::vector<unsigned int>              faces_at_start, faces_at;
      std::vector<std::vector<unsigned int>> across;
      std::vector<double>                    surface_gap_of;
      std::vector<unsigned int>              surface_gap_body;
    };

    /// The nodes of a candidate element split into its sides: their
    /// positions, the sums of their particle normals, and h_e (the mean
    /// alpha size of the nodes).
    template <int dim>
    struct Sides
    {
      Sides(const ParticleCloud<dim>                &cloud,
            const std::array<unsigned int, dim + 1> &cell,
            const std::array<bool, dim + 1>         &side_b)
      {
        for (unsigned int k = 0; k <= dim; ++k)
          {
            const unsigned int p = cell[k];
            x[k]                 = cloud.position[p];
            h += cloud.alpha_size[p] / (dim + 1);
            if (side_b[k])
              {
                xb.push_back(x[k]);
                nb += cloud.normal[p];
                ++n_b;
              }
            else
              {
                xa.push_back(x[k]);
                na += cloud.normal[p];
                ++n_a;
              }
          }
      }

      std::array<Point<dim>, dim + 1> x;
      std::vector<Point<dim>>         xa, xb;
      Tensor<1, dim>                  na, nb;
      double                          h   = 0.;
      unsigned int                    n_a = 0, n_b = 0;
    };

    /// The contact normal: the geometric normal of side A, pointing the way
    /// the particle normals say A faces B (outward of A, inward of B); when
    /// they say nothing, towards side B's centroid. Zero when side A is
    /// degenerate, or when the two sides do not face each other along it (a
    /// Delaunay element at the corner of a contact zone can rest on a
    /// lateral facet, across which there is no gap to close).
    template <int dim>
    Tensor<1, dim>
      contact_normal(const Sides<dim> &s, const double minimum_facing)
    {
      Tensor<1, dim> n = side_normal<dim>(s.xa, s.xb);
      if (n.norm_square() == 0.)
        return n;
      const Tensor<1, dim> facing = s.na / double(s.n_a) - s.nb / double(s.n_b);
      double               orient = n * facing;
      if (std::abs(orient) < 0.1)
        {
          Point<dim> ca, cb;
          for (const auto &y : s.xa)
            ca += y / double(s.n_a);
          for (const auto &y : s.xb)
            cb += y / double(s.n_b);
          orient = n * (cb - ca);
        }
      if (orient < 0.)
        n = -n;
      if (minimum_facing > -1. &&
          ((s.n_a > 0 && s.na.norm() > 0. &&
            n * s.na / s.na.norm() < minimum_facing) ||
           (s.n_b > 0 && s.nb.norm() > 0. &&
            -(n * s.nb) / s.nb.norm() < minimum_facing)))
        return Tensor<1, dim>();
      return n;
    }

    /// The geometry of the contact element on a cell whose nodes are split
    /// into sides: nodes, normal, gap g0, area and the gap shares w_I of
    /// the file comment of contact.h. False when the cell fails the gap
    /// tests.
    template <int dim>
    bool
      form_geometry(const ParticleCloud<dim>                &cloud,
                    const ContactParameters                 &parameters,
                    SurfaceGap<dim>                         &surface_gap,
                    const std::array<unsigned int, dim + 1> &cell,
                    const std::array<bool, dim + 1>         &side_b,
                    const bool                               self,
                    ContactElement<dim>                     &e)
    {
      const Sides<dim>                    s(cloud, cell, side_b);
      std::array<Tensor<1, dim>, dim + 1> grad;
      double                              volume = 0.;
      if (!shape_gradients<dim>(s.x, grad, volume))
        return false;
      const Tensor<1, dim> n = contact_normal(s, parameters.minimum_facing);
      if (n.norm_square() == 0.)
        return false;

      // Gap along n: 1 / (n . grad phi), phi = sum of the B shape functions.
      double d = 0.;
      for (unsigned int k = 0; k <= dim; ++k)
        if (side_b[k])
          d += n * grad[k];
      if (!(std::abs(d) * s.h > 1e-8))
        return false;
      // The gap along n: the height of side B over the plane of side A.
      // For a node over a facet (3 + 1, 2D 2 + 1) whose foot lies outside
      // the facet, that height may not be the node's distance from body A:
      // a pick's tip in its groove beside the untouched face, level with
      // the face's plane, is not in contact with the face, though its
      // height over the plane is zero. There the gap is the node's signed
      // distance from A's surface around it (surface_gap), when that is
      // larger. Where A's
      // surface is plane under the node (two non-matching flat blocks) the
      // two are the same and the elements tile the gap exactly.
      const double g_normal = 1. / d;
      double       g0       = g_normal;
      // the barycentric coordinates of the foot of the normal in each
      // node's side (B: the shares w_I; A: minus them), and the two bodies
      std::array<double, dim + 1> lambda;
      unsigned int                body_of_side[2] = {0, 0};
      for (unsigned int k = 0; k <= dim; ++k)
        {
          const double w          = g_normal * (n * grad[k]);
          lambda[k]               = side_b[k] ? w : -w;
          body_of_side[side_b[k]] = cloud.body[cell[k]];
        }
      // the foot lies in the nodes of that side (the upper bound checked too
      // or not: a facet's coordinates sum to 1, so the lower one decides)
      const auto feet_inside = [&](const bool side, const bool upper) {
        for (unsigned int k = 0; k <= dim; ++k)
          if (side_b[k] == side &&
              !(lambda[k] >= -1e-12 && (!upper || lambda[k] <= 1. + 1e-12)))
            return false;
        return true;
      };
      if (s.n_b == 1 && !self && !feet_inside(false, false))
        {
          unsigned int b_node = 0;
          for (unsigned int k = 0; k <= dim; ++k)
            if (side_b[k])
              b_node = k;
          g0 = std::max(g0, surface_gap(cell[b_node], body_of_side[0]));
        }
      // An edge-to-edge element (3D 2 + 2) whose feet lie outside its
      // edges measures its gap between the two edge lines, which at a
      // convex edge of a body (a disc's rounded rim) cross behind the
      // surfaces: a negative gap (measured: -0.86 mm, J = -2.1, 1.7e8 N on
      // a rock particle 0.6 mm outside the disc, in contact with nothing).
      // There the gap is the least of its nodes' distances from the other
      // body's surface, when that is larger. Between two plane surfaces (the
      // patch test) both are the separation of the planes.
      if (dim == 3 && s.n_b == 2 && !self &&
          !(feet_inside(false, true) && feet_inside(true, true)))
        {
          double nearest = std::numeric_limits<double>::max();
          for (unsigned int k = 0; k <= dim; ++k)
            nearest =
              std::min(nearest, surface_gap(cell[k], body_of_side[!side_b[k]]));
          g0 = std::max(g0, nearest);
        }
      if (!(g0 < parameters.detection_distance * s.h) || g0 < -0.5 * s.h)
        return false;

      e.nodes     = cell;
      e.on_side_b = side_b;
      e.normal    = n;
      e.gap0      = g0;
      e.area      = volume * std::abs(d) * parameters.thickness;
      // The shares are the barycentric coordinates of the foot of the
      // normal, which may lie outside a side's facet or edge (a 2 + 2
      // tetrahedron whose edges do not cross as seen along n): such an
      // element still belongs to the tessellation of the gap, and leaving
      // it out would break the exact tiling the patch test needs (there the
      // coordinates reach -1.5). Far outside (beyond -2 or 3) the element
      // joins edges that do not face each other: a spurious element of two
      // edge lines that pass close to each other far from the edges
      // (measured in 3D: coordinates -1.83 and -3.11, forces outside the
      // contact zone).
      for (unsigned int k = 0; k <= dim; ++k)
        {
          e.share[k] = side_b[k] ? lambda[k] : -lambda[k];
          if (lambda[k] < -maximum_foot_offset ||
              lambda[k] > 1. + maximum_foot_offset)
            return false;
        }
      return true;
    }

    /// Interface elements (Fig. 8): nodes of exactly two bodies, all in the
    /// mesh. Side A is the body with more nodes in the element (its facet);
    /// in a 2 + 2 tetrahedron (edge to edge) the lower body number. False
    /// for a cell that is no candidate (counting those of 3+ bodies).
    template <int dim>
    bool
      interface_sides(const ParticleCloud<dim>                &cloud,
                      const MeshTopology<dim>                 &topology,
                      const std::array<unsigned int, dim + 1> &cell,
                      std::array<bool, dim + 1>               &side_b,
                      unsigned int                            &multi_body)
    {
      bool in_mesh = true;
      for (const unsigned int p : cell)
        in_mesh = in_mesh && topology.particle_in_mesh[p];
      if (!in_mesh)
        return false;
      std::vector<unsigned int> bodies;
      for (const unsigned int p : cell)
        bodies.push_back(cloud.body[p]);
      std::sort(bodies.begin(), bodies.end());
      bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
      if (bodies.size() != 2)
        {
          ++multi_body;
          return false;
        }
      unsigned int count0 = 0;
      for (const unsigned int p : cell)
        count0 += (cloud.body[p] == bodies[0]);
      const unsigned int body_a =
        (count0 >= dim + 1 - count0) ? bodies[0] : bodies[1];
      for (unsigned int k = 0; k <= dim; ++k)
        side_b[k] = cloud.body[cell[k]] != body_a;
      return true;
    }

    /// Self-contact elements (Box 3) among the elements left out of the
    /// bodies: (1) all nodes on the surface of one body; (2) the nodes split
    /// into groups connected along the surface: 2 + 1 in 2D, 3 + 1 (node to
    /// face) or 2 + 2 (edge to edge) in 3D; (3) every node's outward normal
    /// points into the element (the element lies outside the body as seen
    /// from each of its nodes). False for a cell that is no candidate.
    template <int dim>
    bool
      self_contact_sides(const ParticleCloud<dim>                &cloud,
                         const MeshTopology<dim>                 &topology,
                         const SurfaceEdges                      &surface,
                         const std::array<unsigned int, dim + 1> &cell,
                         std::array<bool, dim + 1>               &side_b)
    {
      bool ok = true;
      for (const unsigned int p : cell)
        ok = ok && topology.particle_in_mesh[p] &&
             cloud.has_flag(p, ParticleFlags::free_surface) &&
             cloud.normal[p].norm_square() > 0.;
      if (!ok)
        return false;
      Point<dim> c;
      for (const unsigned int p : cell)
        c += cloud.position[p] / double(dim + 1);
      for (const unsigned int p : cell)
        ok = ok && (c - cloud.position[p]) * cloud.normal[p] > 0.;
      if (!ok)
        return false;

      // connected groups among the element's nodes
      std::array<unsigned int, dim + 1> group;
      for (unsigned int k = 0; k <= dim; ++k)
        group[k] = k;
      for (unsigned int pass = 0; pass < dim; ++pass)
        for (unsigned int a = 0; a <= dim; ++a)
          for (unsigned int b = a + 1; b <= dim; ++b)
            if (surface.connected(cell[a], cell[b]))
              group[a] = group[b] = std::min(group[a], group[b]);
      std::array<unsigned int, dim + 1> size{};
      for (unsigned int k = 0; k <= dim; ++k)
        ++size[group[k]];
      unsigned int n_groups = 0, largest = 0, largest_group = 0;
      for (unsigned int k = 0; k <= dim; ++k)
        if (size[k] > 0)
          {
            ++n_groups;
            if (size[k] > largest)
              {
                largest       = size[k];
                largest_group = k;
              }
          }
      if (n_groups != 2)
        return false;
      // 2D: 2 + 1; 3D: 3 + 1 or 2 + 2 (then the group of the lowest local
      // node is side A)
      if (dim == 2 && largest != 2)
        return false;
      if (dim == 3 && largest == 2)
        largest_group = group[0];
      for (unsigned int k = 0; k <= dim; ++k)
        side_b[k] = group[k] != largest_group;
      return true;
    }

    /// What the element's body pair sets: bodies, prior gap g^ (Eq. 7), K of
    /// Eq. (11) with the penalty factor, k_T and the friction.
    template <int dim>
    void
      set_body_pair(const Contact<dim>        &contact,
                    const std::vector<double> &bulk_moduli,
                    const ParticleCloud<dim>  &cloud,
                    const bool                 self,
                    ContactElement<dim>       &e)
    {
      const ContactParameters &parameters = contact.get_parameters();
      unsigned int             pa = cloud.body[e.nodes[0]], pb = pa;
      for (unsigned int k = 0; k <= dim; ++k)
        (e.on_side_b[k] ? pb : pa) = cloud.body[e.nodes[k]];
      e.body_a    = pa;
      e.body_b    = pb;
      e.self      = self;
      e.prior_gap = contact.prior_gap(pa, pb);
      e.bulk_modulus =
        parameters.penalty_factor * std::min(bulk_moduli[pa], bulk_moduli[pb]);
      e.tangential_stiffness =
        parameters.tangential_factor * e.bulk_modulus / e.prior_gap;
      const auto mu             = parameters.friction(pa, pb);
      e.static_friction         = mu[0];
      e.dynamic_friction        = mu[1];
      e.friction_decay_velocity = parameters.friction_decay_velocity;
    }
  } // namespace

  template <int dim>
  std::vector<ContactElement<dim>>
    Contact<dim>::detect(const ParticleCloud<dim> &cloud,
                         const MeshTopology<dim>  &topology,
                         ContactStatistics        &statistics) const
  {
    statistics = ContactStatistics();
    std::vector<ContactElement<dim>> result;
    if (!parameters.enabled)
      return result;
    const StickMemory<dim> memory(cloud);
    SurfaceGap<dim>        surface_gap(cloud, topology);

    // Forms the element from a cell whose nodes are split into sides;
    // false when it fails the gap tests.
    auto form = [&](const std::array<unsigned int, dim + 1> &cell,
                    const std::array<bool, dim + 1>         &side_b,
                    const bool                               self,
                    ContactElement<dim>                     &e) -> bool {
      if (!form_geometry(cloud, parameters, surface_gap, cell, side_b, self, e))
        return false;
      set_body_pair(*this, bulk_moduli, cloud, self, e);
      memory.recall(e);
      return true;
    };

    for (const auto &cell : topology.interface_cells)
      {
        std::array<bool, dim + 1> side_b;
        if (!interface_sides(
              cloud, topology, cell, side_b, statistics.multi_body))
          continue;
        ContactElement<dim> e;
        if (form(cell, side_b, false, e))
          result.push_back(e);
        else
          ++statistics.rejected;
      }

    if (parameters.self_contact)
      {
        const SurfaceEdges surface(topology);
        for (const auto &cell : topology.open_cells)
          {
            std::array<bool, dim + 1> side_b;
            if (!self_contact_sides(cloud, topology, surface, cell, side_b))
              continue;
            ContactElement<dim> e;
            if (form(cell, side_b, true, e))
              {
                result.push_back(e);
                ++statistics.self_contact;
              }
            else
              ++statistics.rejected;
          }
      }

    statistics.elements = result.size();
    return result;
  }

  template std::vector<ContactElement<2>>
    Contact<2>::detect(const ParticleCloud<2> &,
                       const MeshTopology<2> &,
                       ContactStatistics &) const;
  template std::vector<ContactElement<3>>
    Contact<3>::detect(const ParticleCloud<3> &,
                       const MeshTopology<3> &,
                       ContactStatistics &) const;
} // namespace pfem
