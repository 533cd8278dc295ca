// Built-in initial meshes. The mesher rebuilds every body from its vertices
// alone (Delaunay + alpha shape, §2.3), so what matters here is the vertex
// set: uniform spacing h, boundary vertices exactly on the nominal boundary,
// and cells that cover what a Delaunay triangulation of the same vertices
// covers. The straight-sided shapes are structured lattices (every
// triangulation of a square or a cube of a lattice is Delaunay); the disk
// and the annulus are rings triangulated by CGAL; the cylinder extrudes the
// disk; the ball is a geodesic (icosahedral) lattice of concentric shells.

#include <pfem/geometry/initial_mesh.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace pfem
{
  namespace generators
  {
    namespace
    {
      /// Rows of an equilateral lattice of spacing h are sqrt(3)/2 h apart;
      /// rings at this distance give near-equilateral triangles of side h.
      constexpr double ring_spacing_factor = 0.86602540378443864676;

      /// Layers of the cylinder, in units of h. Prisms of an equilateral
      /// base of side h split into three tetrahedra best (highest minimum
      /// radius ratio) for a height of about 0.8 h; see
      /// tests/unit/test_geometry_generators.cc for the measured quality.
      constexpr double layer_height_factor = 0.8;

      /// The self-checks below compare volumes computed two ways; they agree
      /// to round-off, this is a generous bound on it.
      constexpr double volume_check_tolerance = 1e-10;

      void
        check_spacing(const double h, const char *generator)
      {
        if (!(h > 0.) || !std::isfinite(h))
          throw std::invalid_argument(std::string(generator) +
                                      ": the spacing h must be > 0");
      }

      /// The checks of every generator's arguments: a positive spacing and
      /// the shape's own condition (the message says what it needs).
      void
        check_shape(const double h,
                    const bool   shape_ok,
                    const char  *generator,
                    const char  *needs)
      {
        check_spacing(h, generator);
        if (!shape_ok)
          throw std::invalid_argument(std::string(generator) + ": " + needs);
      }

      /// The checks of a round shape: a positive spacing and radius.
      void
        check_radius(const double h, const double radius, const char *generator)
      {
        check_shape(h, radius > 0., generator, "the radius must be > 0");
      }

      unsigned int
        n_intervals(const double length, const double h)
      {
        return std::max<long>(1, std::lround(length / h));
      }

      /// i-th of n+1 equidistant values from a to b, the ends exactly.
      double
        lattice(const double       a,
                const double       b,
                const unsigned int i,
                const unsigned int n)
      {
        if (i == 0)
          return a;
        if (i == n)
          return b;
        return a + (b - a) * (double(i) / n);
      }

      /// The facets of exactly one cell, oriented outward (right-hand
      /// normal out of the cell, the cells being positively oriented), each
      /// tagged by `tag_of`, which returns <= 0 for a facet it does not
      /// recognise as lying on the nominal boundary (a bug here).
      template <int dim>
      void
        make_boundary_faces(
          InitialMesh<dim> &mesh,
          const std::function<int(const std::array<unsigned int, dim> &)>
                     &tag_of,
          const char *generator)
      {
        // Outward facets of a positively oriented simplex.
        static const unsigned int local_2d[3][2] = {{0, 1}, {1, 2}, {2, 0}};
        static const unsigned int local_3d[4][3] = {{0, 2, 1},
                                                    {0, 1, 3},
                                                    {0, 3, 2},
                                                    {1, 2, 3}};
        std::map<std::array<unsigned int, dim>,
                 std::pair<unsigned int, std::array<unsigned int, dim>>>
          facets;
        for (const auto &c : mesh.cells)
          for (unsigned int f = 0; f < dim + 1; ++f)
            {
              std::array<unsigned int, dim> facet;
              for (unsigned int v = 0; v < dim; ++v)
                facet[v] = c[dim == 2 ? local_2d[f][v] : local_3d[f][v]];
              std::array<unsigned int, dim> key = facet;
              std::sort(key.begin(), key.end());
              auto &entry = facets[key];
              ++entry.first;
              entry.second = facet;
            }
        mesh.boundary_faces.clear();
        mesh.boundary_face_tags.clear();
        for (const auto &[key, entry] : facets)
          if (entry.first == 1)
            {
              const int tag = tag_of(entry.second);
              if (tag <= 0)
                throw std::logic_error(std::string(generator) +
                                       ": a boundary facet off the nominal "
                                       "boundary (internal error)");
              mesh.boundary_faces.push_back(entry.second);
              mesh.boundary_face_tags.push_back(tag);
            }
          else if (entry.first > 2)
            throw std::logic_error(std::string(generator) +
                                   ": a facet of more than two cells "
                                   "(internal error)");
      }

      /// A ring of n points of radius r about c; the odd rings are turned by
      /// half a step, so that points of neighbouring rings interleave.
      void
        add_ring(std::vector<Point<2>> &vertices,
                 std::vector<int>      &ring_of_vertex,
                 const Point<2>        &c,
                 const double           r,
                 const unsigned int     n,
                 const int              ring)
      {
        const double offset = (ring % 2 == 0) ? 0. : 0.5;
        for (unsigned int j = 0; j < n; ++j)
          {
            const double theta = 2. * numbers::PI * (j + offset) / n;
            vertices.emplace_back(c[0] + r * std::cos(theta),
                                  c[1] + r * std::sin(theta));
            ring_of_vertex.push_back(ring);
          }
      }

      /// Points on a circle of radius r at spacing about h (at least a
      /// triangle).
      unsigned int
        n_on_circle(const double r, const double h)
      {
        return std::max<long>(3, std::lround(2. * numbers::PI * r / h));
      }

      /// The CGAL Delaunay triangles of the points (counter-clockwise).
      std::vector<std::array<unsigned int, 3>>
        delaunay_2d(const std::vector<Point<2>> &vertices)
      {
        using K  = CGAL::Exact_predicates_inexact_constructions_kernel;
        using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned int, K>;
        using Tds      = CGAL::Triangulation_data_structure_2<Vb>;
        using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
        std::vector<std::pair<K::Point_2, unsigned int>> points;
        points.reserve(vertices.size());
        for (unsigned int i = 0; i < vertices.size(); ++i)
          points.emplace_back(K::Point_2(vertices[i][0], vertices[i][1]), i);
        const Delaunay dt(points.begin(), points.end());
        std::vector<std::array<unsigned int, 3>> cells;
        for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
          cells.push_back({{f->vertex(0)->info(),
                            f->vertex(1)->info(),
                            f->vertex(2)->info()}});
        return cells;
      }

      /// Area of the polygon of the vertices of one ring (their order).
      double
        ring_area(const std::vector<Point<2>> &vertices,
                  const std::vector<int>      &ring_of_vertex,
                  const int                    ring)
      {
        std::vector<Point<2>> p;
        for (unsigned int i = 0; i < vertices.size(); ++i)
          if (ring_of_vertex[i] == ring)
            p.push_back(vertices[i]);
        double a = 0.;
        for (unsigned int i = 0; i < p.size(); ++i)
          {
            const Point<2> &q0 = p[i], &q1 = p[(i + 1) % p.size()];
            a += 0.5 * (q0[0] * q1[1] - q1[0] * q0[1]);
          }
        return a;
      }

      void
        check_volume(const double got,
                     const double expected,
                     const char  *generator)
      {
        if (!(std::abs(got - expected) <=
              volume_check_tolerance * std::abs(expected)))
          throw std::logic_error(std::string(generator) + ": the cells cover " +
                                 std::to_string(got) + " instead of " +
                                 std::to_string(expected) +
                                 " (the spacing is too coarse for the shape?)");
      }

      /// The cell tags (none) and the boundary edges of a mesh of rings
      /// 0 .. n_rings: the edges along the outer ring, tag 1; with an inner
      /// boundary (the annulus) those along ring 0, tag 1, and the outer
      /// ones tag 2. Checks that the cells cover the polygon of the outer
      /// ring (less that of ring 0 with an inner boundary).
      void
        finish_rings(InitialMesh<2>         &mesh,
                     const std::vector<int> &ring_of_vertex,
                     const unsigned int      n_rings,
                     const bool              inner_boundary,
                     const char             *generator)
      {
        mesh.cell_tags.assign(mesh.cells.size(), 0);
        make_boundary_faces<2>(
          mesh,
          [&](const std::array<unsigned int, 2> &f) {
            const int r0 = ring_of_vertex[f[0]], r1 = ring_of_vertex[f[1]];
            if (inner_boundary && r0 == 0 && r1 == 0)
              return 1;
            if (r0 == int(n_rings) && r1 == int(n_rings))
              return inner_boundary ? 2 : 1;
            return 0;
          },
          generator);
        const double outer = ring_area(mesh.vertices, ring_of_vertex, n_rings);
        check_volume(mesh.volume(),
                     inner_boundary ?
                       outer - ring_area(mesh.vertices, ring_of_vertex, 0) :
                       outer,
                     generator);
      }
    } // namespace

    InitialMesh<2>
      rectangle(const Point<2> &p0, const Point<2> &p1, const double h)
    {
      check_shape(h,
                  p1[0] > p0[0] && p1[1] > p0[1],
                  "rectangle",
                  "needs p0 < p1 on both axes");
      const unsigned int nx = n_intervals(p1[0] - p0[0], h);
      const unsigned int ny = n_intervals(p1[1] - p0[1], h);
      InitialMesh<2>     mesh;
      for (unsigned int j = 0; j <= ny; ++j)
        for (unsigned int i = 0; i <= nx; ++i)
          mesh.vertices.emplace_back(lattice(p0[0], p1[0], i, nx),
                                     lattice(p0[1], p1[1], j, ny));
      const auto index = [nx](const unsigned int i, const unsigned int j) {
        return j * (nx + 1) + i;
      };
      for (unsigned int j = 0; j < ny; ++j)
        for (unsigned int i = 0; i < nx; ++i)
          {
            mesh.cells.push_back(
              {{index(i, j), index(i + 1, j), index(i + 1, j + 1)}});
            mesh.cells.push_back(
              {{index(i, j), index(i + 1, j + 1), index(i, j + 1)}});
          }
      mesh.cell_tags.assign(mesh.cells.size(), 0);
      const auto &x = mesh.vertices;
      make_boundary_faces<2>(
        mesh,
        [&](const std::array<unsigned int, 2> &f) {
          for (unsigned int d = 0; d < 2; ++d)
            {
              if (x[f[0]][d] == p0[d] && x[f[1]][d] == p0[d])
                return int(2 * d + 1);
              if (x[f[0]][d] == p1[d] && x[f[1]][d] == p1[d])
                return int(2 * d + 2);
            }
          return 0;
        },
        "rectangle");
      return mesh;
    }

    InitialMesh<3>
      box(const Point<3> &p0, const Point<3> &p1, const double h)
    {
      check_shape(h,
                  p1[0] > p0[0] && p1[1] > p0[1] && p1[2] > p0[2],
                  "box",
                  "needs p0 < p1 on every axis");
      std::array<unsigned int, 3> n;
      for (unsigned int d = 0; d < 3; ++d)
        n[d] = n_intervals(p1[d] - p0[d], h);
      InitialMesh<3> mesh;
      for (unsigned int k = 0; k <= n[2]; ++k)
        for (unsigned int j = 0; j <= n[1]; ++j)
          for (unsigned int i = 0; i <= n[0]; ++i)
            mesh.vertices.emplace_back(lattice(p0[0], p1[0], i, n[0]),
                                       lattice(p0[1], p1[1], j, n[1]),
                                       lattice(p0[2], p1[2], k, n[2]));
      const auto index = [&n](const std::array<unsigned int, 3> &ijk) {
        return (ijk[2] * (n[1] + 1) + ijk[1]) * (n[0] + 1) + ijk[0];
      };
      // Kuhn's triangulation: each cube split into the six tetrahedra
      // along its main diagonal, one per order in which the path from the
      // lower to the upper corner walks the axes. The same split in every
      // cube makes it conforming.
      static const unsigned int orders[6][3] = {
        {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      for (unsigned int k = 0; k < n[2]; ++k)
        for (unsigned int j = 0; j < n[1]; ++j)
          for (unsigned int i = 0; i < n[0]; ++i)
            for (const auto &order : orders)
              {
                std::array<unsigned int, 3> ijk = {{i, j, k}};
                std::array<unsigned int, 4> cell;
                cell[0] = index(ijk);
                for (unsigned int s = 0; s < 3; ++s)
                  {
                    ++ijk[order[s]];
                    cell[s + 1] = index(ijk);
                  }
                mesh.cells.push_back(cell);
              }
      mesh.cell_tags.assign(mesh.cells.size(), 0);
      mesh.orient_cells();
      const auto &x = mesh.vertices;
      make_boundary_faces<3>(
        mesh,
        [&](const std::array<unsigned int, 3> &f) {
          for (unsigned int d = 0; d < 3; ++d)
            {
              if (x[f[0]][d] == p0[d] && x[f[1]][d] == p0[d] &&
                  x[f[2]][d] == p0[d])
                return int(2 * d + 1);
              if (x[f[0]][d] == p1[d] && x[f[1]][d] == p1[d] &&
                  x[f[2]][d] == p1[d])
                return int(2 * d + 2);
            }
          return 0;
        },
        "box");
      return mesh;
    }

    /// Rings first..n_rings of n_rings + 1 at equidistant radii from r0
    /// to r1 (lattice: the ends exactly), about h apart along each.
    void
      add_rings(InitialMesh<2>    &mesh,
                std::vector<int>  &ring_of_vertex,
                const Point<2>    &center,
                const double       r0,
                const double       r1,
                const unsigned int first,
                const unsigned int n_rings,
                const double       h)
    {
      for (unsigned int k = first; k <= n_rings; ++k)
        {
          const double r = lattice(r0, r1, k, n_rings);
          add_ring(
            mesh.vertices, ring_of_vertex, center, r, n_on_circle(r, h), k);
        }
    }

    /// A disk (inner_radius 0: its centre, then rings) or an annulus, as
    /// rings of vertices about h apart and their Delaunay triangles.
    InitialMesh<2>
      ring_mesh(const Point<2> &center,
                const double    inner_radius,
                const double    outer_radius,
                const double    h,
                const char     *shape)
    {
      const bool         hole = inner_radius > 0.;
      const unsigned int n_rings =
        n_intervals(outer_radius - inner_radius, ring_spacing_factor * h);
      InitialMesh<2>   mesh;
      std::vector<int> ring_of_vertex;
      if (!hole)
        {
          mesh.vertices.push_back(center);
          ring_of_vertex.push_back(0);
        }
      add_rings(mesh,
                ring_of_vertex,
                center,
                inner_radius,
                outer_radius,
                hole ? 0 : 1,
                n_rings,
                h);
      // The Delaunay triangulation covers the convex hull: all of a disk;
      // of an annulus the hole too, whose triangles are exactly those with
      // three vertices on the inner circle (any three points of a circle
      // span a triangle inside it, and the inner ring's edges are Delaunay
      // edges because the next ring is about h away).
      for (const auto &c : delaunay_2d(mesh.vertices))
        if (!hole || ring_of_vertex[c[0]] != 0 || ring_of_vertex[c[1]] != 0 ||
            ring_of_vertex[c[2]] != 0)
          mesh.cells.push_back(c);
      finish_rings(mesh, ring_of_vertex, n_rings, hole, shape);
      return mesh;
    }

    InitialMesh<2>
      disk(const Point<2> &center, const double radius, const double h)
    {
      check_radius(h, radius, "disk");
      return ring_mesh(center, 0., radius, h, "disk");
    }

    InitialMesh<2>
      annulus(const Point<2> &center,
              const double    inner_radius,
              const double    outer_radius,
              const double    h)
    {
      check_shape(h,
                  inner_radius > 0. && outer_radius > inner_radius,
                  "annulus",
                  "needs 0 < inner_radius < outer_radius");
      return ring_mesh(center, inner_radius, outer_radius, h, "annulus");
    }

    InitialMesh<3>
      cylinder(const Point<3> &base_center,
               const double    radius,
               const double    height,
               const double    h)
    {
      check_shape(h,
                  radius > 0. && height > 0.,
                  "cylinder",
                  "the radius and the height must be > 0");
      const InitialMesh<2> section =
        disk(Point<2>(base_center[0], base_center[1]), radius, h);
      const unsigned int n_layers =
        n_intervals(height, layer_height_factor * h);
      const unsigned int n2 = section.vertices.size();
      const double       z0 = base_center[2], z1 = base_center[2] + height;

      InitialMesh<3> mesh;
      for (unsigned int l = 0; l <= n_layers; ++l)
        for (const Point<2> &p : section.vertices)
          mesh.vertices.emplace_back(p[0], p[1], lattice(z0, z1, l, n_layers));

      // Each prism into three tetrahedra; the diagonal of every side quad
      // joins the bottom of its lower-numbered edge end to the top of the
      // other, so that the two prisms sharing a quad split it alike.
      for (unsigned int l = 0; l < n_layers; ++l)
        for (auto t : section.cells)
          {
            std::sort(t.begin(), t.end());
            const auto b = [&](const unsigned int v) { return l * n2 + v; };
            const auto u = [&](const unsigned int v) {
              return (l + 1) * n2 + v;
            };
            mesh.cells.push_back({{b(t[0]), b(t[1]), b(t[2]), u(t[2])}});
            mesh.cells.push_back({{b(t[0]), b(t[1]), u(t[1]), u(t[2])}});
            mesh.cells.push_back({{b(t[0]), u(t[0]), u(t[1]), u(t[2])}});
          }
      mesh.cell_tags.assign(mesh.cells.size(), 0);
      mesh.orient_cells();

      std::vector<bool> on_circle(n2, false);
      for (const unsigned int v : section.vertices_with_tag(1))
        on_circle[v] = true;
      const auto &x = mesh.vertices;
      make_boundary_faces<3>(
        mesh,
        [&](const std::array<unsigned int, 3> &f) {
          if (x[f[0]][2] == z0 && x[f[1]][2] == z0 && x[f[2]][2] == z0)
            return 2;
          if (x[f[0]][2] == z1 && x[f[1]][2] == z1 && x[f[2]][2] == z1)
            return 3;
          if (on_circle[f[0] % n2] && on_circle[f[1] % n2] &&
              on_circle[f[2] % n2])
            return 1;
          return 0;
        },
        "cylinder");
      check_volume(mesh.volume(), section.volume() * height, "cylinder");
      return mesh;
    }

    InitialMesh<3>
      sphere(const Point<3> &center, const double radius, const double h)
    {
      check_radius(h, radius, "sphere");

      // The icosahedron: 12 vertices on the unit sphere, 20 faces (the
      // triples at mutual distance 2 before normalisation).
      const double          phi = 0.5 * (1. + std::sqrt(5.));
      std::vector<Point<3>> ico;
      for (const double s : {-1., 1.})
        for (const double t : {-phi, phi})
          {
            ico.emplace_back(0., s, t);
            ico.emplace_back(s, t, 0.);
            ico.emplace_back(t, 0., s);
          }
      std::vector<std::array<unsigned int, 3>> faces;
      for (unsigned int a = 0; a < 12; ++a)
        for (unsigned int b = a + 1; b < 12; ++b)
          for (unsigned int c = b + 1; c < 12; ++c)
            if (std::abs(ico[a].distance(ico[b]) - 2.) < 1e-9 &&
                std::abs(ico[a].distance(ico[c]) - 2.) < 1e-9 &&
                std::abs(ico[b].distance(ico[c]) - 2.) < 1e-9)
              faces.push_back({{a, b, c}});
      for (Point<3> &p : ico)
        p /= p.norm();

      // The ball is 20 sectors (the centre and a face). Each sector is
      // split like Kuhn's simplex {N >= y1 >= y2 >= y3 >= 0} into the N^3
      // Kuhn tetrahedra of its unit cubes (Freudenthal's subdivision); the
      // lattice point y has the weights N - y1, y1 - y2, y2 - y3, y3 of the
      // centre and the three face vertices. Layer k = y1 is pushed out to
      // the sphere of radius k R / N: the shells are geodesic spheres of
      // frequency k, and the outer one lies exactly on the sphere. The
      // subdivision of a face shared by two sectors is the triangular
      // lattice either way, so the sectors are conforming; points are
      // shared through their integer weights, not their coordinates.
      //
      // The shell spacing R / N is h; along a shell the points are
      // 1.05-1.3 times further apart (the icosahedron's edge is 1.05 R, and
      // the projection stretches the face centres), so N is chosen for a
      // mean spacing of about h.
      constexpr double   tangential_stretch = 1.15;
      const unsigned int N = n_intervals(tangential_stretch * radius, h);

      InitialMesh<3> mesh;
      // (face vertex, weight) pairs with nonzero weight, sorted: the
      // identity of a lattice point, the same from every sector.
      using Key = std::array<std::pair<unsigned int, unsigned int>, 3>;
      std::map<Key, unsigned int> index_of;
      const auto vertex = [&](const std::array<unsigned int, 3> &face,
                              const std::array<unsigned int, 3> &y) {
        const std::array<unsigned int, 3> w = {
          {y[0] - y[1], y[1] - y[2], y[2]}};
        Key key;
        key.fill({numbers::invalid_unsigned_int, 0});
        unsigned int n = 0;
        for (unsigned int i = 0; i < 3; ++i)
          if (w[i] > 0)
            key[n++] = {face[i], w[i]};
        std::sort(key.begin(), key.end());
        const auto it = index_of.find(key);
        if (it != index_of.end())
          return it->second;
        const unsigned int layer = y[0];
        Point<3>           p     = center;
        if (layer > 0)
          {
            Tensor<1, 3> q;
            for (unsigned int i = 0; i < 3; ++i)
              q += double(w[i]) * ico[face[i]];
            // layer / N is exactly 1 on the outer shell.
            p += (radius * (double(layer) / N) / q.norm()) * q;
          }
        index_of.emplace(key, mesh.vertices.size());
        mesh.vertices.push_back(p);
        return static_cast<unsigned int>(mesh.vertices.size() - 1);
      };
      static const unsigned int orders[6][3] = {
        {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      const auto in_simplex = [N](const std::array<unsigned int, 3> &y) {
        return y[0] <= N && y[0] >= y[1] && y[1] >= y[2];
      };
      for (const auto &face : faces)
        for (unsigned int i = 0; i < N; ++i)
          for (unsigned int j = 0; j <= i; ++j)
            for (unsigned int k = 0; k <= j; ++k)
              for (const auto &order : orders)
                {
                  std::array<std::array<unsigned int, 3>, 4> y;
                  y[0]        = {{i, j, k}};
                  bool inside = true;
                  for (unsigned int s = 0; s < 3; ++s)
                    {
                      y[s + 1] = y[s];
                      ++y[s + 1][order[s]];
                      inside = inside && in_simplex(y[s + 1]);
                    }
                  if (!inside)
                    continue;
                  mesh.cells.push_back({{vertex(face, y[0]),
                                         vertex(face, y[1]),
                                         vertex(face, y[2]),
                                         vertex(face, y[3])}});
                }
      mesh.cell_tags.assign(mesh.cells.size(), 0);
      mesh.orient_cells();

      std::vector<bool> on_sphere(mesh.vertices.size(), false);
      for (const auto &[key, v] : index_of)
        {
          unsigned int layer = 0;
          for (const auto &kw : key)
            layer += kw.second;
          on_sphere[v] = (layer == N);
        }
      make_boundary_faces<3>(
        mesh,
        [&](const std::array<unsigned int, 3> &f) {
          return (on_sphere[f[0]] && on_sphere[f[1]] && on_sphere[f[2]]) ? 1 :
                                                                           0;
        },
        "sphere");
      return mesh;
    }
  } // namespace generators
} // namespace pfem
