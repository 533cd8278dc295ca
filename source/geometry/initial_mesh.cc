// InitialMesh: the measures every consumer of an initial mesh needs (volume,
// orientation, tagged vertices, element quality).

#include <pfem/geometry/initial_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pfem
{
  namespace
  {
    double
      signed_simplex_volume(const std::array<Point<2>, 3> &p)
    {
      return 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                    (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
    }

    double
      signed_simplex_volume(const std::array<Point<3>, 4> &p)
    {
      const Tensor<1, 3> a = p[1] - p[0];
      const Tensor<1, 3> b = p[2] - p[0];
      const Tensor<1, 3> c = p[3] - p[0];
      return (a * cross_product_3d(b, c)) / 6.;
    }

    // Triangle: r = 2A / P and R = abc / (4A), so 2r/R = 16 A^2 / (P abc).
    double
      simplex_quality(const std::array<Point<2>, 3> &p)
    {
      const double area = std::abs(signed_simplex_volume(p));
      const double a    = p[0].distance(p[1]);
      const double b    = p[1].distance(p[2]);
      const double c    = p[2].distance(p[0]);
      const double den  = (a + b + c) * a * b * c;
      return den > 0. ? 16. * area * area / den : 0.;
    }

    // Tetrahedron: r = 3V / S (S the total face area) and, with (a, a'),
    // (b, b'), (c, c') the lengths of the three pairs of opposite edges,
    // 24 V R = sqrt((aa'+bb'+cc')(aa'+bb'-cc')(aa'-bb'+cc')(-aa'+bb'+cc'))
    // (Crelle's formula), so 3r/R = 216 V^2 / (S sqrt(...)).
    double
      simplex_quality(const std::array<Point<3>, 4> &p)
    {
      const double volume    = std::abs(signed_simplex_volume(p));
      double       face_area = 0.;
      for (unsigned int skip = 0; skip < 4; ++skip)
        {
          std::array<Point<3>, 3> f;
          unsigned int            n = 0;
          for (unsigned int v = 0; v < 4; ++v)
            if (v != skip)
              f[n++] = p[v];
          face_area += 0.5 * cross_product_3d(f[1] - f[0], f[2] - f[0]).norm();
        }
      const double aa = p[0].distance(p[1]) * p[2].distance(p[3]);
      const double bb = p[0].distance(p[2]) * p[1].distance(p[3]);
      const double cc = p[0].distance(p[3]) * p[1].distance(p[2]);
      const double crelle =
        (aa + bb + cc) * (aa + bb - cc) * (aa - bb + cc) * (-aa + bb + cc);
      if (!(face_area > 0.) || !(crelle > 0.))
        return 0.;
      return 216. * volume * volume / (face_area * std::sqrt(crelle));
    }
  } // namespace

  namespace
  {
    /// The positions of the vertices of a cell.
    template <int dim>
    std::array<Point<dim>, dim + 1>
      cell_vertices(const InitialMesh<dim> &mesh, const unsigned int cell)
    {
      std::array<Point<dim>, dim + 1> p;
      for (unsigned int v = 0; v < dim + 1; ++v)
        p[v] = mesh.vertices[mesh.cells[cell][v]];
      return p;
    }
  } // namespace

  template <int dim>
  double
    InitialMesh<dim>::signed_cell_volume(const unsigned int cell) const
  {
    return signed_simplex_volume(cell_vertices(*this, cell));
  }

  template <int dim>
  double
    InitialMesh<dim>::cell_quality(const unsigned int cell) const
  {
    return simplex_quality(cell_vertices(*this, cell));
  }

  template <int dim>
  double
    InitialMesh<dim>::min_quality() const
  {
    double q = 1.;
    for (unsigned int c = 0; c < cells.size(); ++c)
      q = std::min(q, cell_quality(c));
    return q;
  }

  template <int dim>
  double
    InitialMesh<dim>::volume() const
  {
    double v = 0.;
    for (unsigned int c = 0; c < cells.size(); ++c)
      v += std::abs(signed_cell_volume(c));
    return v;
  }

  template <int dim>
  void
    InitialMesh<dim>::orient_cells()
  {
    for (unsigned int c = 0; c < cells.size(); ++c)
      if (signed_cell_volume(c) < 0.)
        std::swap(cells[c][dim - 1], cells[c][dim]);
  }

  template <int dim>
  std::vector<unsigned int>
    InitialMesh<dim>::vertices_with_tag(const int tag) const
  {
    std::vector<unsigned int> result;
    for (unsigned int f = 0; f < boundary_faces.size(); ++f)
      if (boundary_face_tags[f] == tag)
        result.insert(result.end(),
                      boundary_faces[f].begin(),
                      boundary_faces[f].end());
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }

  template struct InitialMesh<2>;
  template struct InitialMesh<3>;
} // namespace pfem
