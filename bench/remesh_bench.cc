// Remesh benchmark: the cost of pfem's full remesh of a particle cloud
// (Delaunay + alpha test + Box 2 + classification, deal.II triangulation +
// DoFs, particle -> integration point transfer) against a bare CGAL
// Delaunay of the same points, measured side by side in one process; and
// the same remesh when the last step's tessellation and FE space are kept
// (Meshing/Reuse Delaunay and Reuse FE space: the particles moved a little).
//
//   remesh_bench DIM SPACING REPEATS LX LY [LZ]
//
// The cloud is the box / rectangle [0, L] filled at SPACING, jittered.
#include <pfem/geometry/initial_mesh.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/system/fe_space.h>
#include <pfem/transfer/transfer.h>

#include <deal.II/base/mpi.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace pfem;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace
{
  double
    seconds_since(const std::chrono::steady_clock::time_point &start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         start)
      .count();
  }

  double
    median(std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

  double
    bare_delaunay(const std::vector<Point<2>> &x)
  {
    using Vb  = CGAL::Triangulation_vertex_base_with_info_2<unsigned, Kernel>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb>;
    std::vector<std::pair<Kernel::Point_2, unsigned>> p;
    p.reserve(x.size());
    for (unsigned i = 0; i < x.size(); ++i)
      p.emplace_back(Kernel::Point_2(x[i][0], x[i][1]), i);
    const auto start = std::chrono::steady_clock::now();
    CGAL::Delaunay_triangulation_2<Kernel, Tds> t(p.begin(), p.end());
    const double                                s = seconds_since(start);
    if (t.number_of_faces() == 0)
      std::printf("empty\n");
    return s;
  }

  double
    bare_delaunay(const std::vector<Point<3>> &x)
  {
    using Vb  = CGAL::Triangulation_vertex_base_with_info_3<unsigned, Kernel>;
    using Cb  = CGAL::Delaunay_triangulation_cell_base_3<Kernel>;
    using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
    std::vector<std::pair<Kernel::Point_3, unsigned>> p;
    p.reserve(x.size());
    for (unsigned i = 0; i < x.size(); ++i)
      p.emplace_back(Kernel::Point_3(x[i][0], x[i][1], x[i][2]), i);
    const auto start = std::chrono::steady_clock::now();
    CGAL::Delaunay_triangulation_3<Kernel, Tds> t(p.begin(), p.end());
    const double                                s = seconds_since(start);
    if (t.number_of_cells() == 0)
      std::printf("empty\n");
    return s;
  }

  InitialMesh<2>
    make_mesh(const double h, const Point<2> &L)
  {
    return generators::rectangle(Point<2>(), L, h);
  }
  InitialMesh<3>
    make_mesh(const double h, const Point<3> &L)
  {
    return generators::box(Point<3>(), L, h);
  }

  template <int dim>
  void
    run(const double h, const unsigned repeats, const Point<dim> &L)
  {
    const InitialMesh<dim> mesh = make_mesh(h, L);
    ParticleCloud<dim>     cloud;
    for (const auto &v : mesh.vertices)
      cloud.add_particle(v, 0, 0, h);
    std::vector<std::array<unsigned int, dim + 1>> cells = mesh.cells;
    AlphaShapeMesher<dim>                          mesher;
    compute_alpha_sizes(mesher.from_cells(cloud, cells), cloud);
    const ParticleCloud<dim> lattice = cloud;
    // a small deterministic jitter, as after a step of motion
    std::mt19937                           rng(42);
    std::uniform_real_distribution<double> jitter(-0.05 * h, 0.05 * h);
    for (auto &x : cloud.position)
      for (unsigned d = 0; d < dim; ++d)
        x[d] += jitter(rng);

    // The kept remesh (Meshing/Reuse Delaunay, Reuse FE space): the last
    // mesh of the lattice, the particles moved by up to 1e-3 h (a step of
    // a solid that started on the lattice, as bench/run.sh's problems),
    // the tessellation checked and kept, the FE space moved. (After the
    // jitter of 5 % of h above, the tessellation is not kept: the flat
    // elements between the boundary particles, outside the body, change
    // their orientation or their circumsphere with any motion.)
    ParticleCloud<dim>      moved = lattice;
    const MeshTopology<dim> last  = mesher.build(moved);
    FESpace<dim>            last_space(MPI_COMM_WORLD);
    last_space.reinit(moved, last);
    {
      std::uniform_real_distribution<double> step(-1e-3 * h, 1e-3 * h);
      for (auto &x : moved.position)
        for (unsigned d = 0; d < dim; ++d)
          x[d] += step(rng);
    }
    std::vector<double> t_kept, t_move;
    unsigned int        n_kept = 0, n_moved = 0;
    for (unsigned r = 0; r < repeats; ++r)
      {
        auto              start = std::chrono::steady_clock::now();
        MeshTopology<dim> kept  = mesher.build(moved, &last);
        t_kept.push_back(seconds_since(start));
        n_kept += kept.n_bodies_reused;
        start = std::chrono::steady_clock::now();
        n_moved += last_space.move_to(moved, kept);
        t_move.push_back(seconds_since(start));
      }

    std::vector<double>     t_bare, t_mesher, t_fe, t_transfer;
    types::global_dof_index n_dofs  = 0;
    std::size_t             n_cells = 0;
    for (unsigned r = 0; r < repeats; ++r)
      {
        t_bare.push_back(bare_delaunay(cloud.position));
        auto              start    = std::chrono::steady_clock::now();
        MeshTopology<dim> topology = mesher.build(cloud);
        t_mesher.push_back(seconds_since(start));
        start = std::chrono::steady_clock::now();
        FESpace<dim> space(MPI_COMM_WORLD);
        space.reinit(cloud, topology);
        t_fe.push_back(seconds_since(start));
        start             = std::chrono::steady_clock::now();
        const auto states = particles_to_integration_points(cloud, space);
        t_transfer.push_back(seconds_since(start));
        n_dofs  = space.n_dofs();
        n_cells = topology.cells.size() + states.size() * 0;
      }
    const double bare = median(t_bare), m = median(t_mesher), fe = median(t_fe),
                 tr = median(t_transfer);
    std::printf("remesh %dD: %u particles, %zu elements, %u DoFs, median of "
                "%u\n",
                dim,
                cloud.size(),
                n_cells,
                static_cast<unsigned>(n_dofs),
                repeats);
    std::printf("  bare CGAL Delaunay          %8.3f s\n", bare);
    std::printf("  pfem mesher (Delaunay+alpha+Box2+classify) %8.3f s\n", m);
    std::printf("  deal.II tria + DoFs + maps  %8.3f s\n", fe);
    std::printf("  particle -> integration pt  %8.3f s\n", tr);
    std::printf("  full remesh / bare Delaunay %8.2f\n", (m + fe + tr) / bare);
    const double k = median(t_kept), mv = median(t_move);
    std::printf("  kept: mesher (check+alpha+Box2+classify) %8.3f s "
                "(tessellation kept %u of %u)\n",
                k,
                n_kept,
                repeats);
    std::printf("  kept: FE space moved       %8.3f s (moved %u of %u)\n",
                mv,
                n_moved,
                repeats);
    std::printf("  kept remesh / bare Delaunay %8.2f\n", (k + mv + tr) / bare);
  }
} // namespace

int
  main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const int                        dim = argc > 1 ? std::stoi(argv[1]) : 0;
  if ((dim != 2 && dim != 3) || argc < 4 + dim)
    {
      std::fprintf(stderr,
                   "usage: remesh_bench DIM SPACING REPEATS LX LY [LZ]\n");
      return 2;
    }
  const double   h       = std::stod(argv[2]);
  const unsigned repeats = std::stoi(argv[3]);
  if (dim == 2)
    run<2>(h, repeats, Point<2>(std::stod(argv[4]), std::stod(argv[5])));
  else
    run<3>(h,
           repeats,
           Point<3>(std::stod(argv[4]),
                    std::stod(argv[5]),
                    std::stod(argv[6])));
  return 0;
}
