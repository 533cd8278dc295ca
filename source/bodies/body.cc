// Bodies (subsections "Body N"): what each is made of and where its
// particles come from (a generator or a Gmsh file), and the particles of
// its initial mesh in the cloud. The boundary conditions are in
// boundary_condition.cc.
#include <pfem/bodies/body.h>
#include <pfem/core/input.h>
#include <pfem/core/parameter_table.h>

#include <unistd.h>

#include <deal.II/base/utilities.h>

#include "bodies_internal.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

namespace pfem
{
  using bodies_internal::zero_vector;

  namespace
  {
    /// A Gmsh geometry (meshed through the API), not a mesh.
    bool
      is_geometry_file(const std::string &file)
    {
      return file.size() > 4 && file.compare(file.size() - 4, 4, ".geo") == 0;
    }
  } // namespace

  template <int dim>
  std::string
    BodyDescription<dim>::source_names()
  {
    return dim == 2 ? "rectangle|disk|annulus|gmsh" :
                      "box|cylinder|sphere|gmsh";
  }

  namespace
  {
    /// The entries of a "Body N" subsection, but for its materials.
    template <int dim>
    const auto &
      body_entries()
    {
      static const ParameterEntry<BodyDescription<dim>> entries[] = {
        {"Name",
         "",
         Patterns::Anything().clone(),
         "Name of the body, used in messages and output. Empty: 'body N'.",
         nullptr},
        {"Geometry",
         dim == 2 ? "rectangle" : "box",
         Patterns::Selection(BodyDescription<dim>::source_names()).clone(),
         "Where the body's particles come from: a built-in generator (2D: "
         "rectangle, disk, annulus; 3D: box, cylinder with its axis along z, "
         "sphere) or 'gmsh' (the nodes of the triangles/tetrahedra of 'Mesh "
         "file'). Generator boundary ids: rectangle 1 x=x0, 2 x=x1, 3 y=y0, 4 "
         "y=y1; box also 5 z=z0, 6 z=z1; disk/sphere 1; annulus 1 inner, 2 "
         "outer; cylinder 1 lateral, 2 bottom, 3 top. Gmsh: the physical group "
         "tags of the boundary facets.",
         nullptr},
        {"Mesh file",
         "",
         Patterns::Anything().clone(),
         "Gmsh mesh (ASCII format 2.2 or 4.1), or a Gmsh geometry (.geo) that "
         "pfem meshes itself through the Gmsh API at the start of the run "
         "(Mesh size, Mesh size factor); a relative path is taken from the "
         "directory of the file that sets it (the input, or the included "
         "file). Used when Geometry = gmsh.",
         nullptr},
        {"Mesh size",
         "0",
         Patterns::Double(0.).clone(),
         "With a .geo Mesh file: a cap on the element size, m (Gmsh's "
         "Mesh.MeshSizeMax): no element is larger, finer sizes of the .geo are "
         "kept. 0: no cap.",
         nullptr},
        {"Geometry parameters",
         "",
         Patterns::Anything().clone(),
         "With a .geo Mesh file: numbers the .geo is read with, 'name = value; "
         "name = value' (Gmsh's -setnumber). The .geo declares each with its "
         "default as DefineConstant[ name = default ]; e.g. the mesh size or "
         "the number of picks of a cutting head.",
         nullptr},
        {"Mesh size factor",
         "1",
         Patterns::Double(0.).clone(),
         "With a .geo Mesh file: every element size of the .geo (its points' "
         "sizes and fields) is multiplied by this factor (> 0; Gmsh's "
         "Mesh.MeshSizeFactor): 2 gives a mesh twice as coarse everywhere, "
         "keeping the grading.",
         nullptr},
        {"Translation",
         zero_vector<dim>(),
         Patterns::Anything().clone(),
         "Shift applied to the Gmsh mesh's nodes, m.",
         nullptr},
        {"Corner 1",
         zero_vector<dim>(),
         Patterns::Anything().clone(),
         "Lower corner of the rectangle / box, m.",
         nullptr},
        {"Corner 2",
         dim == 2 ? "1, 1" : "1, 1, 1",
         Patterns::Anything().clone(),
         "Upper corner of the rectangle / box, m.",
         nullptr},
        {"Center",
         zero_vector<dim>(),
         Patterns::Anything().clone(),
         "Center of the disk, annulus or sphere; center of the bottom face of "
         "the cylinder, m.",
         nullptr},
        {"Radius",
         "0.5",
         Patterns::Double(0.).clone(),
         "Radius of the disk, sphere or cylinder; outer radius of the annulus, "
         "m.",
         &BodyDescription<dim>::radius},
        {"Inner radius",
         "0.25",
         Patterns::Double(0.).clone(),
         "Inner radius of the annulus, m.",
         &BodyDescription<dim>::inner_radius},
        {"Height",
         "1",
         Patterns::Double(0.).clone(),
         "Height of the cylinder (along z), m.",
         &BodyDescription<dim>::height},
        {"Spacing",
         "0.1",
         Patterns::Double(0.).clone(),
         "Particle spacing h of the generators, m. It sets the resolution; the "
         "alpha size of Eq. (1) is measured from the resulting mesh.",
         &BodyDescription<dim>::spacing},
        {"Initial velocity",
         zero_vector<dim>(),
         Patterns::Anything().clone(),
         "Velocity of every particle at t = 0, m/s.",
         nullptr},
        {"Material region",
         "",
         Patterns::Anything().clone(),
         "Region (box(...), ball(...), half-space(...); see the boundary "
         "conditions' Region) whose particles, at t = 0, take the law of "
         "subsection 'Region material' instead of 'Material': e.g. a damage "
         "law in the excavation region and an elastic one far from it (§5.1). "
         "An element takes the law most of its particles carry (a tie: "
         "Material). Empty: the whole body is 'Material'.",
         nullptr},
      };
      return entries;
    }
  } // namespace

  template <int dim>
  void
    BodyDescription<dim>::declare_parameters(ParameterHandler &prm)
  {
    declare_entries(prm, body_entries<dim>());
    for (const char *subsection : {"Material", "Region material"})
      {
        prm.enter_subsection(subsection);
        MaterialProperties::declare_parameters(prm);
        prm.leave_subsection();
      }
  }

  namespace
  {
    /// The Geometry parameters of a .geo, "name = value; name = value"
    /// (Gmsh's -setnumber).
    std::vector<std::pair<std::string, double>>
      parse_geometry_parameters(const std::string &text,
                                const std::string &entry)
    {
      std::vector<std::pair<std::string, double>> parameters;
      if (text.empty())
        return parameters;
      for (const std::string &item : Utilities::split_string_list(text, ';'))
        {
          const auto        eq   = item.find('=');
          const std::string name = Utilities::trim(item.substr(0, eq));
          const bool        identifier =
            !name.empty() &&
            (std::isalpha(static_cast<unsigned char>(name[0])) ||
             name[0] == '_') &&
            std::all_of(name.begin(), name.end(), [](const char c) {
              return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
            });
          double value  = 0.;
          bool   number = false;
          if (eq != std::string::npos)
            {
              const std::string text = Utilities::trim(item.substr(eq + 1));
              char             *end  = nullptr;
              value                  = std::strtod(text.c_str(), &end);
              number = !text.empty() && end == text.c_str() + text.size() &&
                       std::isfinite(value);
            }
          if (!identifier || !number)
            throw InputError(entry,
                             "'" + Utilities::trim(item) +
                               "' is not 'name = number'");
          parameters.emplace_back(name, value);
        }
      return parameters;
    }

    /// The checks of a generator's shape: a positive spacing and a shape
    /// that is not empty.
    template <int dim>
    void
      check_generator_shape(const BodyDescription<dim> &body,
                            const std::string          &path)
    {
      const std::string &source = body.source;
      if (source != "gmsh" && body.spacing <= 0.)
        throw InputError(path + "/Spacing", "the spacing must be > 0");
      if (source == "rectangle" || source == "box")
        for (unsigned int d = 0; d < dim; ++d)
          if (!(body.corner_2[d] > body.corner_1[d]))
            throw InputError(path + "/Corner 2",
                             "every coordinate of Corner 2 must exceed that "
                             "of Corner 1");
      if ((source == "disk" || source == "annulus" || source == "sphere" ||
           source == "cylinder") &&
          body.radius <= 0.)
        throw InputError(path + "/Radius", "the radius must be > 0");
      if (source == "annulus" &&
          !(body.inner_radius > 0. && body.inner_radius < body.radius))
        throw InputError(path + "/Inner radius",
                         "the inner radius must be in (0, Radius)");
      if (source == "cylinder" && body.height <= 0.)
        throw InputError(path + "/Height", "the height must be > 0");
      if ((source == "rectangle" || source == "box") &&
          body.spacing > 0.5 * (body.corner_2 - body.corner_1).norm())
        throw InputError(path + "/Spacing",
                         "the spacing is larger than the body");
    }

    /// The Mesh file of Geometry = gmsh, relative to input_directory unless
    /// absolute; it must be a file that opens.
    std::string
      resolve_mesh_file(const std::string &mesh_file,
                        const std::string &path,
                        const std::string &input_directory)
    {
      if (mesh_file.empty())
        throw InputError(path + "/Mesh file",
                         "Geometry = gmsh needs a mesh file");
      const std::string file =
        mesh_file[0] != '/' ? input_directory + "/" + mesh_file : mesh_file;
      if (std::filesystem::is_directory(file))
        throw InputError(path + "/Mesh file",
                         "'" + file + "' is a directory, not a mesh file");
      if (!std::ifstream(file))
        throw InputError(path + "/Mesh file",
                         "cannot open mesh file '" + file + "'");
      return file;
    }

    /// Refuses a lattice that cannot fit before allocating it: the count
    /// from the shape's measure and the spacing, at the memory a particle
    /// takes at the least (its state, the mesh and the FE system around
    /// it; measured 6 kB in 2D and 17 kB in 3D on unloaded single-step
    /// runs, doc/performance.md).
    template <int dim>
    void
      check_lattice_memory(const BodyDescription<dim> &body,
                           const std::string          &path)
    {
      const std::string &source  = body.source;
      const double      &radius  = body.radius;
      constexpr double   pi      = numbers::PI;
      const double       h       = body.spacing;
      const double       lattice = dim == 2 ? 0.866 * h * h : h * h * h;
      double             measure = 0.;
      if (source == "rectangle" || source == "box")
        {
          measure = 1.;
          for (unsigned int d = 0; d < dim; ++d)
            measure *= body.corner_2[d] - body.corner_1[d] + h;
        }
      else if (source == "disk")
        measure = pi * radius * radius;
      else if (source == "annulus")
        measure =
          pi * (radius * radius - body.inner_radius * body.inner_radius);
      else if (source == "cylinder")
        measure = pi * radius * radius * body.height;
      else if (source == "sphere")
        measure = 4. / 3. * pi * radius * radius * radius;
      const double count     = measure / lattice;
      const double per_point = dim == 2 ? 5e3 : 15e3;
      const double available =
        double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
      if (count * per_point > available || count > 2e9)
        {
          std::ostringstream why;
          why << std::setprecision(3) << "the spacing " << h
              << " would make about " << count
              << " particles, which need at least " << count * per_point / 1e9
              << " GB (" << per_point / 1e3 << " kB a particle)"
              << (count > 2e9 ? ", beyond pfem's 32-bit particle indices" : "")
              << "; this machine has " << available / 1e9
              << " GB. Use a larger spacing";
          throw InputError(path + "/Spacing", why.str());
        }
    }

    /// Reads one material subsection of "Body N". The material room writes
    /// "Material: entry 'NAME' = VALUE reason"; the error names the entry
    /// with its full path.
    void
      parse_material(ParameterHandler   &prm,
                     const std::string  &path,
                     const std::string  &subsection,
                     MaterialProperties &properties)
    {
      prm.enter_subsection(subsection);
      try
        {
          properties.parse_parameters(prm);
        }
      catch (const InputError &e)
        {
          prm.leave_subsection();
          throw InputError(path + "/" + subsection + "/" + e.entry, e.what());
        }
      catch (const std::invalid_argument &e)
        {
          prm.leave_subsection();
          const std::string what  = e.what();
          const auto        open  = what.find("entry '");
          const auto        close = open == std::string::npos ?
                                      std::string::npos :
                                      what.find("' =", open + 7);
          const std::string entry = close == std::string::npos ?
                                      "Model" :
                                      what.substr(open + 7, close - open - 7);
          const auto        colon = what.find(':');
          const std::string reason =
            close != std::string::npos ?
              "the value " + Utilities::trim(what.substr(close + 3)) :
            colon == std::string::npos ?
              what :
              Utilities::trim(what.substr(colon + 1));
          throw InputError(path + "/" + subsection + "/" + entry, reason);
        }
      prm.leave_subsection();
    }
  } // namespace

  template <int dim>
  void
    BodyDescription<dim>::parse_parameters(ParameterHandler  &prm,
                                           const std::string &path,
                                           const std::string &input_directory)
  {
    name   = prm.get("Name");
    source = prm.get("Geometry");
    if (name.empty())
      name = path;
    corner_1 = parse_point<dim>(prm.get("Corner 1"), path + "/Corner 1");
    corner_2 = parse_point<dim>(prm.get("Corner 2"), path + "/Corner 2");
    center   = parse_point<dim>(prm.get("Center"), path + "/Center");
    translation =
      parse_vector<dim>(prm.get("Translation"), path + "/Translation");
    initial_velocity = parse_vector<dim>(prm.get("Initial velocity"),
                                         path + "/Initial velocity");
    read_numbers(prm, body_entries<dim>(), *this);
    mesh_file                    = prm.get("Mesh file");
    geometry_options             = GmshGeometryOptions();
    geometry_options.mesh_size   = prm.get_double("Mesh size");
    geometry_options.size_factor = prm.get_double("Mesh size factor");
    if (!(geometry_options.size_factor > 0.))
      throw InputError(path + "/Mesh size factor",
                       "must be > 0, got " + prm.get("Mesh size factor"));
    geometry_options.parameters =
      parse_geometry_parameters(Utilities::trim(prm.get("Geometry parameters")),
                                path + "/Geometry parameters");
    if (!geometry_options.parameters.empty() &&
        !(source == "gmsh" && is_geometry_file(mesh_file)))
      throw InputError(path + "/Geometry parameters",
                       "only a .geo Mesh file takes parameters");

    check_generator_shape(*this, path);
    if (source == "gmsh")
      mesh_file = resolve_mesh_file(mesh_file, path, input_directory);
    else
      check_lattice_memory(*this, path);

    parse_material(prm, path, "Material", material);
    const std::string region_text = Utilities::trim(prm.get("Material region"));
    has_material_region           = !region_text.empty();
    if (has_material_region)
      {
        try
          {
            material_region = Region<dim>::parse(region_text);
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(path + "/Material region", e.what());
          }
        parse_material(prm, path, "Region material", region_material);
      }
    else
      region_material = material;
  }

  namespace
  {
    /// The mesh of a Gmsh Mesh file (a .geo meshed through the Gmsh API, or
    /// a mesh), shifted by Translation.
    template <int dim>
    InitialMesh<dim>
      gmsh_initial_mesh(const BodyDescription<dim> &body)
    {
      InitialMesh<dim> mesh =
        is_geometry_file(body.mesh_file) ?
          mesh_gmsh_geometry<dim>(body.mesh_file, body.geometry_options) :
          read_gmsh<dim>(body.mesh_file);
      for (auto &v : mesh.vertices)
        v += body.translation;
      return mesh;
    }
  } // namespace

  template <>
  InitialMesh<2>
    BodyDescription<2>::make_initial_mesh() const
  {
    if (source == "rectangle")
      return generators::rectangle(corner_1, corner_2, spacing);
    if (source == "disk")
      return generators::disk(center, radius, spacing);
    if (source == "annulus")
      return generators::annulus(center, inner_radius, radius, spacing);
    return gmsh_initial_mesh(*this);
  }

  template <>
  InitialMesh<3>
    BodyDescription<3>::make_initial_mesh() const
  {
    if (source == "box")
      return generators::box(corner_1, corner_2, spacing);
    if (source == "cylinder")
      return generators::cylinder(center, radius, height, spacing);
    if (source == "sphere")
      return generators::sphere(center, radius, spacing);
    return gmsh_initial_mesh(*this);
  }

  unsigned int
    BoundaryTagRegistry::bit(const unsigned int body, const int tag)
  {
    const auto key = std::make_pair(body, tag);
    const auto it  = bits.find(key);
    if (it != bits.end())
      return it->second;
    if (bits.size() >= 32)
      throw InputError("Boundary condition",
                       "at most 32 different (body, boundary id) pairs can "
                       "be used by boundary conditions");
    const unsigned int b = static_cast<unsigned int>(bits.size());
    bits[key]            = b;
    return b;
  }

  int
    BoundaryTagRegistry::find(const unsigned int body, const int tag) const
  {
    const auto it = bits.find(std::make_pair(body, tag));
    return it == bits.end() ? -1 : static_cast<int>(it->second);
  }

  template <int dim>
  std::vector<std::array<unsigned int, dim + 1>>
    add_body_particles(ParticleCloud<dim>         &cloud,
                       const unsigned int          body_index,
                       const BodyDescription<dim> &body,
                       const InitialMesh<dim>     &mesh,
                       const BoundaryTagRegistry  &registry)
  {
    const unsigned int first = cloud.size();
    cloud.reserve(first + mesh.vertices.size());
    for (const auto &v : mesh.vertices)
      {
        const unsigned int i = cloud.add_particle(
          v, body_index, body.material_index(body_index, v), body.spacing);
        cloud.velocity[i] = body.initial_velocity;
      }
    for (unsigned int f = 0; f < mesh.boundary_faces.size(); ++f)
      {
        const int bit = registry.find(body_index, mesh.boundary_face_tags[f]);
        if (bit < 0)
          continue;
        for (const unsigned int v : mesh.boundary_faces[f])
          cloud.boundary_mask[first + v] |= (1u << bit);
      }
    // The Gmsh physical group of each particle (tools by group, Wear and
    // excavation/Tools): the lowest nonzero group of its cells. Declared
    // only for meshes with more than one group.
    std::vector<int> groups(mesh.cell_tags.begin(), mesh.cell_tags.end());
    std::sort(groups.begin(), groups.end());
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    if (groups.size() > 1 || cloud.fields.has("physical_group"))
      {
        ParticleFieldDescription d;
        d.name         = "physical_group";
        d.owner        = "bodies";
        d.on_insertion = OnInsertion::interpolate;
        auto &group    = cloud.template declare_field<double>(d);
        for (unsigned int c = 0; c < mesh.cells.size(); ++c)
          if (mesh.cell_tags[c] != 0)
            for (const unsigned int v : mesh.cells[c])
              {
                double &g = group[first + v];
                if (g == 0. || mesh.cell_tags[c] < g)
                  g = mesh.cell_tags[c];
              }
      }
    std::vector<std::array<unsigned int, dim + 1>> cells(mesh.cells.size());
    for (unsigned int c = 0; c < mesh.cells.size(); ++c)
      for (unsigned int v = 0; v < dim + 1; ++v)
        cells[c][v] = first + mesh.cells[c][v];
    return cells;
  }

  template struct BodyDescription<2>;
  template struct BodyDescription<3>;
  template std::vector<std::array<unsigned int, 3>>
    add_body_particles(ParticleCloud<2> &,
                       const unsigned int,
                       const BodyDescription<2> &,
                       const InitialMesh<2> &,
                       const BoundaryTagRegistry &);
  template std::vector<std::array<unsigned int, 4>>
    add_body_particles(ParticleCloud<3> &,
                       const unsigned int,
                       const BodyDescription<3> &,
                       const InitialMesh<3> &,
                       const BoundaryTagRegistry &);
} // namespace pfem
