// Gmsh geometries (.geo) meshed through the Gmsh API: the same mesh as the
// .msh the Gmsh program writes from the same file (the committed prm/*.msh
// were made with `gmsh -2|-3 -format msh41 file.geo`, Gmsh 4.8, and are
// byte-identical to what it writes today), the mesh-size entries, and the
// errors.
#include <pfem/geometry/initial_mesh.h>

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

using namespace pfem;

namespace
{
  const std::string prm_dir = std::string(PFEM_SOURCE_DIR) + "/prm";

  template <int dim>
  void
    expect_same(const InitialMesh<dim> &a, const InitialMesh<dim> &b)
  {
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.cells.size(), b.cells.size());
    for (unsigned int v = 0; v < a.vertices.size(); ++v)
      EXPECT_EQ(a.vertices[v], b.vertices[v]) << "vertex " << v;
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.boundary_faces, b.boundary_faces);
    EXPECT_EQ(a.boundary_face_tags, b.boundary_face_tags);
    EXPECT_EQ(a.cell_tags, b.cell_tags);
  }

  template <int dim>
  double
    volume(const InitialMesh<dim> &m)
  {
    double v = 0.;
    for (unsigned int c = 0; c < m.cells.size(); ++c)
      v += m.signed_cell_volume(c);
    return v;
  }
} // namespace

// Exact equality: the API and the program run the same Gmsh with the same
// options on the same file.
TEST(GmshGeometry, SameMeshAsTheGmshProgram2D)
{
  expect_same(mesh_gmsh_geometry<2>(prm_dir + "/thick_cylinder_2d.geo"),
              read_gmsh<2>(prm_dir + "/thick_cylinder_2d.msh"));
  expect_same(mesh_gmsh_geometry<2>(prm_dir +
                                    "/cylinder_on_block_2d_block.geo"),
              read_gmsh<2>(prm_dir + "/cylinder_on_block_2d_block.msh"));
}

TEST(GmshGeometry, SameMeshAsTheGmshProgram3D)
{
  expect_same(mesh_gmsh_geometry<3>(prm_dir + "/sphere_on_block_3d_sphere.geo"),
              read_gmsh<3>(prm_dir + "/sphere_on_block_3d_sphere.msh"));
}

// The quarter ring a = 0.1 <= r <= b = 0.2 m (h = 0.005 m in the .geo):
// a size factor 2 meshes it twice as coarse (a quarter of the triangles,
// within 20 %: Gmsh's frontal mesher does not give exact counts); a cap of
// 0.0025 m twice as fine; a cap above 0.005 m changes nothing. The area
// stays pi (b^2 - a^2) / 4 less the polygonal defect of the arcs, O(h^2)
// relative: 1e-3.
TEST(GmshGeometry, MeshSizeEntries)
{
  const std::string   geo  = prm_dir + "/thick_cylinder_2d.geo";
  const auto          fine = mesh_gmsh_geometry<2>(geo);
  GmshGeometryOptions factor, cap, loose;
  factor.size_factor  = 2.;
  cap.mesh_size       = 0.0025;
  loose.mesh_size     = 0.01;
  const double n      = fine.cells.size();
  const auto   coarse = mesh_gmsh_geometry<2>(geo, factor);
  const auto   finer  = mesh_gmsh_geometry<2>(geo, cap);
  EXPECT_NEAR(coarse.cells.size() / n, 0.25, 0.05);
  EXPECT_NEAR(finer.cells.size() / n, 4., 0.8);
  for (const auto *m : {&fine, &coarse, &finer})
    EXPECT_NEAR(volume(*m), M_PI * (0.04 - 0.01) / 4., 1e-3 * 0.0236);
  expect_same(mesh_gmsh_geometry<2>(geo, loose), fine);
}

// A parameter of the .geo (DefineConstant) set from the input: a triangle
// of side 1 with h = 0.1 and with h = 0.05 (-setnumber h 0.05): about 4
// times the triangles, area 1/2 exactly (straight edges).
TEST(GmshGeometry, Parameters)
{
  const std::string file = "pfem_test_parameter.geo";
  std::ofstream(file) << "DefineConstant[ h = 0.1 ];\n"
                         "Point(1) = {0, 0, 0, h};\n"
                         "Point(2) = {1, 0, 0, h};\n"
                         "Point(3) = {0, 1, 0, h};\n"
                         "Line(1) = {1, 2};\nLine(2) = {2, 3};\n"
                         "Line(3) = {3, 1};\nCurve Loop(1) = {1, 2, 3};\n"
                         "Plane Surface(1) = {1};\n";
  GmshGeometryOptions half;
  half.parameters = {{"h", 0.05}};
  const auto a    = mesh_gmsh_geometry<2>(file);
  const auto b    = mesh_gmsh_geometry<2>(file, half);
  EXPECT_NEAR(double(b.cells.size()) / a.cells.size(), 4., 0.8);
  EXPECT_NEAR(volume(a), 0.5, 1e-12);
  EXPECT_NEAR(volume(b), 0.5, 1e-12);
  // the default again: the parameter does not stick to the next mesh
  expect_same(mesh_gmsh_geometry<2>(file), a);
}

TEST(GmshGeometry, Errors)
{
  const auto error_of = [](const std::string &text, const int dim) {
    const std::string file = "pfem_test_broken.geo";
    std::ofstream(file) << text;
    try
      {
        if (dim == 2)
          mesh_gmsh_geometry<2>(file);
        else
          mesh_gmsh_geometry<3>(file);
      }
    catch (const std::runtime_error &e)
      {
        return std::string(e.what());
      }
    return std::string("no exception");
  };
  // a syntax error: Gmsh's message with the file and the line
  std::string m = error_of("Point(1) = {0, 0, 0, 0.1;\n", 2);
  EXPECT_NE(m.find("Gmsh could not mesh pfem_test_broken.geo"),
            std::string::npos)
    << m;
  EXPECT_NE(m.find("line 1"), std::string::npos) << m;
  // a geometry without a surface: no triangles to read
  m = error_of("Point(1) = {0, 0, 0, 0.1};\nPoint(2) = {1, 0, 0, 0.1};\n"
               "Line(1) = {1, 2};\n",
               2);
  EXPECT_NE(m.find("is not usable"), std::string::npos) << m;
  EXPECT_NE(m.find("no triangles"), std::string::npos) << m;
  // a 2D geometry meshed as 3D: no tetrahedra
  m = error_of("Point(1) = {0, 0, 0, 0.5};\nPoint(2) = {1, 0, 0, 0.5};\n"
               "Point(3) = {0, 1, 0, 0.5};\nLine(1) = {1, 2};\n"
               "Line(2) = {2, 3};\nLine(3) = {3, 1};\n"
               "Curve Loop(1) = {1, 2, 3};\nPlane Surface(1) = {1};\n",
               3);
  EXPECT_NE(m.find("no tetrahedra"), std::string::npos) << m;
}
