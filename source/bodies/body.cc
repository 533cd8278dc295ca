#include <pfem/bodies/body.h>
#include <pfem/core/input.h>

#include <unistd.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace pfem
{
  namespace
  {
    template <int dim>
    std::string
      zero_vector()
    {
      return dim == 2 ? "0, 0" : "0, 0, 0";
    }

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
  } // namespace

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

  template <int dim>
  void
    BodyDescription<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Name",
                      "",
                      Patterns::Anything(),
                      "Name of the body, used in messages and output. "
                      "Empty: 'body N'.");
    prm.declare_entry(
      "Geometry",
      dim == 2 ? "rectangle" : "box",
      Patterns::Selection(source_names()),
      "Where the body's particles come from: a built-in generator "
      "(2D: rectangle, disk, annulus; 3D: box, cylinder with its axis along "
      "z, sphere) or 'gmsh' (the nodes of the triangles/tetrahedra of "
      "'Mesh file'). Generator boundary ids: rectangle 1 x=x0, 2 x=x1, "
      "3 y=y0, 4 y=y1; box also 5 z=z0, 6 z=z1; disk/sphere 1; annulus "
      "1 inner, 2 outer; cylinder 1 lateral, 2 bottom, 3 top. Gmsh: the "
      "physical group tags of the boundary facets.");
    prm.declare_entry("Mesh file",
                      "",
                      Patterns::Anything(),
                      "Gmsh mesh (ASCII format 2.2 or 4.1), or a Gmsh "
                      "geometry (.geo) that pfem meshes itself through the "
                      "Gmsh API at the start of the run (Mesh size, Mesh "
                      "size factor); a relative path is taken from the "
                      "directory of the file that sets it (the input, or "
                      "the included file). Used when Geometry = gmsh.");
    prm.declare_entry("Mesh size",
                      "0",
                      Patterns::Double(0.),
                      "With a .geo Mesh file: a cap on the element size, m "
                      "(Gmsh's Mesh.MeshSizeMax): no element is larger, "
                      "finer sizes of the .geo are kept. 0: no cap.");
    prm.declare_entry(
      "Geometry parameters",
      "",
      Patterns::Anything(),
      "With a .geo Mesh file: numbers the .geo is read with, 'name = "
      "value; name = value' (Gmsh's -setnumber). The .geo declares each "
      "with its default as DefineConstant[ name = default ]; e.g. the mesh "
      "size or the number of picks of a cutting head.");
    prm.declare_entry("Mesh size factor",
                      "1",
                      Patterns::Double(0.),
                      "With a .geo Mesh file: every element size of the "
                      ".geo (its points' sizes and fields) is multiplied by "
                      "this factor (> 0; Gmsh's Mesh.MeshSizeFactor): 2 "
                      "gives a mesh twice as coarse everywhere, keeping "
                      "the grading.");
    prm.declare_entry("Translation",
                      zero_vector<dim>(),
                      Patterns::Anything(),
                      "Shift applied to the Gmsh mesh's nodes, m.");
    prm.declare_entry("Corner 1",
                      zero_vector<dim>(),
                      Patterns::Anything(),
                      "Lower corner of the rectangle / box, m.");
    prm.declare_entry("Corner 2",
                      dim == 2 ? "1, 1" : "1, 1, 1",
                      Patterns::Anything(),
                      "Upper corner of the rectangle / box, m.");
    prm.declare_entry("Center",
                      zero_vector<dim>(),
                      Patterns::Anything(),
                      "Center of the disk, annulus or sphere; center of "
                      "the bottom face of the cylinder, m.");
    prm.declare_entry("Radius",
                      "0.5",
                      Patterns::Double(0.),
                      "Radius of the disk, sphere or cylinder; outer "
                      "radius of the annulus, m.");
    prm.declare_entry("Inner radius",
                      "0.25",
                      Patterns::Double(0.),
                      "Inner radius of the annulus, m.");
    prm.declare_entry("Height",
                      "1",
                      Patterns::Double(0.),
                      "Height of the cylinder (along z), m.");
    prm.declare_entry("Spacing",
                      "0.1",
                      Patterns::Double(0.),
                      "Particle spacing h of the generators, m. It sets the "
                      "resolution; the alpha size of Eq. (1) is measured "
                      "from the resulting mesh.");
    prm.declare_entry("Initial velocity",
                      zero_vector<dim>(),
                      Patterns::Anything(),
                      "Velocity of every particle at t = 0, m/s.");
    prm.enter_subsection("Material");
    MaterialProperties::declare_parameters(prm);
    prm.leave_subsection();
    prm.declare_entry("Material region",
                      "",
                      Patterns::Anything(),
                      "Region (box(...), ball(...), half-space(...); see "
                      "the boundary conditions' Region) whose particles, "
                      "at t = 0, take the law of subsection 'Region "
                      "material' instead of 'Material': e.g. a damage law "
                      "in the excavation region and an elastic one far "
                      "from it (§5.1). An element takes the law most of "
                      "its particles carry (a tie: Material). Empty: the "
                      "whole body is 'Material'.");
    prm.enter_subsection("Region material");
    MaterialProperties::declare_parameters(prm);
    prm.leave_subsection();
  }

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
    initial_velocity           = parse_vector<dim>(prm.get("Initial velocity"),
                                         path + "/Initial velocity");
    radius                     = prm.get_double("Radius");
    inner_radius               = prm.get_double("Inner radius");
    height                     = prm.get_double("Height");
    spacing                    = prm.get_double("Spacing");
    mesh_file                  = prm.get("Mesh file");
    geometry_options           = GmshGeometryOptions();
    geometry_options.mesh_size = prm.get_double("Mesh size");
    geometry_options.size_factor = prm.get_double("Mesh size factor");
    if (!(geometry_options.size_factor > 0.))
      throw InputError(path + "/Mesh size factor",
                       "must be > 0, got " + prm.get("Mesh size factor"));
    const std::string parameters =
      Utilities::trim(prm.get("Geometry parameters"));
    if (!parameters.empty())
      for (const std::string &item :
           Utilities::split_string_list(parameters, ';'))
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
            throw InputError(path + "/Geometry parameters",
                             "'" + Utilities::trim(item) +
                               "' is not 'name = number'");
          geometry_options.parameters.emplace_back(name, value);
        }
    if (!geometry_options.parameters.empty() &&
        !(source == "gmsh" && is_geometry_file(mesh_file)))
      throw InputError(path + "/Geometry parameters",
                       "only a .geo Mesh file takes parameters");

    if (source != "gmsh" && spacing <= 0.)
      throw InputError(path + "/Spacing", "the spacing must be > 0");
    if (source == "rectangle" || source == "box")
      for (unsigned int d = 0; d < dim; ++d)
        if (!(corner_2[d] > corner_1[d]))
          throw InputError(path + "/Corner 2",
                           "every coordinate of Corner 2 must exceed that "
                           "of Corner 1");
    if ((source == "disk" || source == "annulus" || source == "sphere" ||
         source == "cylinder") &&
        radius <= 0.)
      throw InputError(path + "/Radius", "the radius must be > 0");
    if (source == "annulus" && !(inner_radius > 0. && inner_radius < radius))
      throw InputError(path + "/Inner radius",
                       "the inner radius must be in (0, Radius)");
    if (source == "cylinder" && height <= 0.)
      throw InputError(path + "/Height", "the height must be > 0");
    if ((source == "rectangle" || source == "box") &&
        spacing > 0.5 * (corner_2 - corner_1).norm())
      throw InputError(path + "/Spacing",
                       "the spacing is larger than the body");
    if (source == "gmsh")
      {
        if (mesh_file.empty())
          throw InputError(path + "/Mesh file",
                           "Geometry = gmsh needs a mesh file");
        if (!mesh_file.empty() && mesh_file[0] != '/')
          mesh_file = input_directory + "/" + mesh_file;
        if (std::filesystem::is_directory(mesh_file))
          throw InputError(path + "/Mesh file",
                           "'" + mesh_file +
                             "' is a directory, not a mesh file");
        if (!std::ifstream(mesh_file))
          throw InputError(path + "/Mesh file",
                           "cannot open mesh file '" + mesh_file + "'");
      }
    else
      {
        // Refuse a lattice that cannot fit before allocating it: the count
        // from the shape's measure and the spacing, at the memory a
        // particle takes at the least (its state, the mesh and the FE
        // system around it; measured 6 kB in 2D and 17 kB in 3D on
        // unloaded single-step runs, doc/performance.md).
        constexpr double pi      = numbers::PI;
        const double     h       = spacing;
        const double     lattice = dim == 2 ? 0.866 * h * h : h * h * h;
        double           measure = 0.;
        if (source == "rectangle" || source == "box")
          {
            measure = 1.;
            for (unsigned int d = 0; d < dim; ++d)
              measure *= corner_2[d] - corner_1[d] + h;
          }
        else if (source == "disk")
          measure = pi * radius * radius;
        else if (source == "annulus")
          measure = pi * (radius * radius - inner_radius * inner_radius);
        else if (source == "cylinder")
          measure = pi * radius * radius * height;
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
                << (count > 2e9 ? ", beyond pfem's 32-bit particle indices" :
                                  "")
                << "; this machine has " << available / 1e9
                << " GB. Use a larger spacing";
            throw InputError(path + "/Spacing", why.str());
          }
      }

    // The material room writes "Material: entry 'NAME' = VALUE reason";
    // the error names the entry with its full path.
    auto parse_material = [&](const std::string  &subsection,
                              MaterialProperties &properties) {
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
    };
    parse_material("Material", material);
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
        parse_material("Region material", region_material);
      }
    else
      region_material = material;
  }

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
    InitialMesh<2> mesh = is_geometry_file(mesh_file) ?
                            mesh_gmsh_geometry<2>(mesh_file, geometry_options) :
                            read_gmsh<2>(mesh_file);
    for (auto &v : mesh.vertices)
      v += translation;
    return mesh;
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
    InitialMesh<3> mesh = is_geometry_file(mesh_file) ?
                            mesh_gmsh_geometry<3>(mesh_file, geometry_options) :
                            read_gmsh<3>(mesh_file);
    for (auto &v : mesh.vertices)
      v += translation;
    return mesh;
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

  // ------------------------------------------------------------------
  template <int dim>
  void
    BoundaryCondition<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry(
      "Type",
      "fixed",
      Patterns::Selection(
        "fixed|displacement|velocity|traction|pressure|point load|"
        "rigid motion"),
      "fixed: the selected Components do not move; "
      "displacement: total displacement Value (m) of the "
      "selected particles; velocity: their velocity Value "
      "(m/s); traction: surface traction Value (Pa) on the "
      "free-surface facets whose nodes are all selected (a dead "
      "load: fixed in direction and magnitude per unit current area); "
      "pressure: a normal Pressure (Pa) on the same facets that "
      "follows the deformed surface (a follower load, with its "
      "tangent in Newton); point load: total force Value (N) shared equally by "
      "the selected particles (a dead load); rigid motion: the "
      "selected particles move as one rigid body, turning at "
      "Angular velocity about Rotation axis through a centre that "
      "starts at Rotation center and translates with Velocity "
      "schedule (all components are prescribed; the rest of the "
      "body stays free and elastic).");
    prm.declare_entry("Body",
                      "",
                      Patterns::Anything(),
                      "Name or number (1, 2, ...) of the body whose "
                      "particles are selected; empty: all bodies.");
    prm.declare_entry(
      "Region",
      "everywhere",
      Patterns::Anything(),
      "Which particles: 'box(x0, y0[, z0]; x1, y1[, z1])', "
      "'ball(cx, cy[, cz]; r)', 'half-space(px, py[, pz]; nx, ny[, nz])' "
      "(points with (x - p).n >= 0), 'everywhere', or 'boundary id(N)': "
      "the particles on the boundary facets with tag N of the body's "
      "initial mesh (needs Body). Geometric regions are tested on the "
      "initial positions, so the set is fixed during the run.");
    prm.declare_entry("Components",
                      dim == 2 ? "x, y" : "x, y, z",
                      Patterns::Anything(),
                      "For fixed / displacement / velocity: the prescribed "
                      "components, a list of x, y, z. Rigid motion always "
                      "prescribes all components and ignores this entry.");
    prm.declare_entry("Value",
                      zero_vector<dim>(),
                      Patterns::Anything(),
                      "Vector value: m (displacement), m/s (velocity), Pa "
                      "(traction) or N (point load). Ignored for fixed.");
    prm.declare_entry("Pressure",
                      "0",
                      Patterns::Double(),
                      "Pressure: the pressure on the selected free-surface "
                      "facets, Pa. Positive pushes into the body (internal "
                      "pressure, face support, a lining load); negative "
                      "pulls. It acts along the normal of the deformed "
                      "facet on its current area at every Newton "
                      "iteration, and ramps with Ramp time.");
    prm.declare_entry("Ramp time",
                      "0",
                      Patterns::Double(0.),
                      "The value grows linearly from 0 at t = 0 to Value "
                      "at t = Ramp time and stays there; 0: applied at "
                      "once, s. For rigid motion both the angular velocity "
                      "and the translation velocity are multiplied by "
                      "min(t / Ramp time, 1), so the tool starts smoothly.");
    prm.declare_entry("Angular velocity",
                      "0",
                      Patterns::Double(),
                      "Rigid motion: rotation rate about Rotation axis, "
                      "rpm (revolutions per minute); positive is "
                      "counter-clockwise seen from the tip of the axis "
                      "(right-hand rule).");
    prm.declare_entry("Rotation axis",
                      "0, 0, 1",
                      Patterns::Anything(),
                      "Rigid motion: direction of the rotation axis, three "
                      "components in 2D and 3D; it need not be of unit "
                      "length but must not be zero. In 2D the rotation is "
                      "in the plane, about z: the axis must be (0, 0, 1) or "
                      "(0, 0, -1), the sign giving the sense.");
    prm.declare_entry("Rotation center",
                      zero_vector<dim>(),
                      Patterns::Anything(),
                      "Rigid motion: a point of the rotation axis at t = 0 "
                      "(the centre, which then moves with Velocity "
                      "schedule), m.");
    prm.declare_entry(
      "Velocity schedule",
      "",
      Patterns::Anything(),
      "Rigid motion: translation velocity of the rotation centre, "
      "'t0: vx, vy[, vz]; t1: vx, vy[, vz]; ...': from time tk (s; "
      "strictly increasing, t0 >= 0) on the velocity is (vx, vy[, vz]) "
      "(m/s) until the next time; before t0 it is zero. Empty: no "
      "translation. Example (penetrate, then cut sideways): "
      "'0: 0, -0.01, 0; 2: 0.05, 0, 0'.");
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
        const auto        open  = region_text.find('(');
        const auto        close = region_text.find(')');
        const std::string digits =
          (open == std::string::npos || close == std::string::npos ||
           close < open) ?
            std::string() :
            Utilities::trim(region_text.substr(open + 1, close - open - 1));
        if (digits.empty() ||
            digits.find_first_not_of("0123456789") != std::string::npos)
          throw InputError(path + "/Region",
                           "write a boundary id as 'boundary id(N)' with N "
                           "a number >= 0");
        if (digits.size() > 10 || std::stoll(digits) > 2147483647LL)
          throw InputError(path + "/Region",
                           "the boundary id " +
                             (digits.size() > 20 ?
                                digits.substr(0, 20) + "..." :
                                digits) +
                             " is out of range (0 to 2147483647, as Gmsh "
                             "physical tags)");
        boundary_id = std::stoi(digits);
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
    value     = parse_vector<dim>(prm.get("Value"), path + "/Value");
    ramp_time = prm.get_double("Ramp time");
    pressure  = 0.;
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

  template struct BodyDescription<2>;
  template struct BodyDescription<3>;
  template struct BoundaryCondition<2>;
  template struct BoundaryCondition<3>;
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
