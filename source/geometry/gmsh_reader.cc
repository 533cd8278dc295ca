// Reader of Gmsh ASCII meshes, formats 2.2 and 4.1 (the two that Gmsh 4
// writes), for the initial particle clouds.
//
// The reader works line by line so that every error can name its line. It
// keeps the raw node tags until the end, because the sections may refer to
// each other in any order and because only the nodes of the cells survive.

#include <pfem/geometry/initial_mesh.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace pfem
{
  namespace
  {
    /// Below this |volume| / (longest edge)^dim a cell counts as degenerate:
    /// far below any cell a mesher would produce (quality ~1e-12), far above
    /// the round-off of the volume of a good cell (~1e-16).
    constexpr double zero_volume_tolerance = 1e-12;
    /// Two nodes closer than this times the mesh's extent are one position.
    constexpr double coincidence_tolerance = 1e-10;

    /// A 2D mesh must lie in z = 0; this is the round-off allowed, relative
    /// to the extent of the mesh.
    constexpr double planarity_tolerance = 1e-10;

    class GmshLines
    {
    public:
      explicit GmshLines(const std::string &filename)
          : filename(filename)
          , in(filename)
      {
        if (!in)
          throw std::runtime_error("read_gmsh: " + filename +
                                   ": cannot open the file");
      }

      /// Read the next line (without trailing white space); false at the end.
      bool
        next()
      {
        if (!std::getline(in, line))
          return false;
        ++line_number;
        while (!line.empty() &&
               std::isspace(static_cast<unsigned char>(line.back())) != 0)
          line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        line.erase(0, std::min(first, line.size()));
        split();
        return true;
      }

      /// Read the next line, which must exist because `what` is not done.
      void
        require(const std::string &what)
      {
        if (!next())
          fail("the file ends inside " + what);
      }

      [[noreturn]] void
        fail(const std::string &reason) const
      {
        fail_at(line_number, reason);
      }

      [[noreturn]] void
        fail_at(const unsigned int at_line, const std::string &reason) const
      {
        throw std::runtime_error("read_gmsh: " + filename + ":" +
                                 std::to_string(at_line) + ": " + reason);
      }

      /// The line must hold at least n numbers.
      void
        expect_tokens(const unsigned int n, const std::string &what) const
      {
        if (tokens.size() < n)
          fail("expected " + std::to_string(n) + " numbers (" + what +
               "), found " + std::to_string(tokens.size()));
      }

      /// Column i (from 0) of the line, which must have it; `what` the
      /// value expected there, for the message.
      const std::string &
        column(const unsigned int i, const std::string &what) const
      {
        if (i >= tokens.size())
          fail("expected " + what + " in column " + std::to_string(i + 1) +
               ", the line is too short");
        return tokens[i];
      }

      long long
        integer(const unsigned int i) const
      {
        const char *begin = column(i, "an integer").c_str();
        char       *end   = nullptr;
        errno             = 0;
        const long long v = std::strtoll(begin, &end, 10);
        if (end == begin || *end != '\0' || errno == ERANGE)
          fail("expected an integer, found '" + tokens[i] + "'");
        return v;
      }

      double
        real(const unsigned int i) const
      {
        const char  *begin = column(i, "a number").c_str();
        char        *end   = nullptr;
        const double v     = std::strtod(begin, &end);
        if (end == begin || *end != '\0' || !std::isfinite(v))
          fail("expected a finite number, found '" + tokens[i] + "'");
        return v;
      }

      /// A count: a non-negative integer.
      std::size_t
        count(const unsigned int i) const
      {
        const long long v = integer(i);
        if (v < 0)
          fail("expected a count >= 0, found " + std::to_string(v));
        return static_cast<std::size_t>(v);
      }

      /// Skip to the end of a section we do not read.
      void
        skip_section(const std::string &name)
      {
        const std::string  end   = "$End" + name.substr(1);
        const unsigned int start = line_number;
        while (next())
          if (line == end)
            return;
        fail_at(start, "section " + name + " is never closed by " + end);
      }

      void
        expect_end(const std::string &name)
      {
        require(name);
        if (line != "$End" + name.substr(1))
          fail("expected $End" + name.substr(1) + ", found '" + line + "'");
      }

      const std::string        filename;
      std::ifstream            in;
      std::string              line;
      std::vector<std::string> tokens;
      unsigned int             line_number = 0;

    private:
      void
        split()
      {
        tokens.clear();
        std::istringstream s(line);
        std::string        t;
        while (s >> t)
          tokens.push_back(t);
      }
    };

    /// What we need to know of a Gmsh element type: its dimension, its
    /// number of corner nodes (the first nodes in Gmsh's numbering) and its
    /// total number of nodes. Returns false for types we do not know.
    bool
      element_type_info(const long long type,
                        int            &dimension,
                        unsigned int   &n_corners,
                        unsigned int   &n_nodes)
    {
      struct Info
      {
        long long    type;
        int          dimension;
        unsigned int corners, nodes;
      };
      // Gmsh's element types (Gmsh reference manual, "MSH file format").
      static const Info table[] = {{15, 0, 1, 1},  // point
                                   {1, 1, 2, 2},   // line
                                   {8, 1, 2, 3},   // 3-node line
                                   {2, 2, 3, 3},   // triangle
                                   {9, 2, 3, 6},   // 6-node triangle
                                   {3, 2, 4, 4},   // quadrangle
                                   {10, 2, 4, 9},  // 9-node quadrangle
                                   {16, 2, 4, 8},  // 8-node quadrangle
                                   {4, 3, 4, 4},   // tetrahedron
                                   {11, 3, 4, 10}, // 10-node tetrahedron
                                   {5, 3, 8, 8},   // hexahedron
                                   {6, 3, 6, 6},   // prism
                                   {7, 3, 5, 5}};  // pyramid
      for (const Info &i : table)
        if (i.type == type)
          {
            dimension = i.dimension;
            n_corners = i.corners;
            n_nodes   = i.nodes;
            return true;
          }
      return false;
    }

    bool
      is_simplex(const long long type)
    {
      return type == 1 || type == 8 || type == 2 || type == 9 || type == 4 ||
             type == 11;
    }

    /// An element as read: raw node tags, physical tag and where it was.
    template <int n>
    struct RawElement
    {
      std::array<long long, n> nodes;
      int                      tag;
      unsigned int             line;
      long long                id;
    };

    template <int dim>
    class GmshReader
    {
    public:
      explicit GmshReader(const std::string &filename)
          : in(filename)
      {
      }

      InitialMesh<dim>
        read()
      {
        while (in.next())
          {
            const std::string &l = in.line;
            if (l.empty())
              continue;
            if (l == "$MeshFormat")
              read_format();
            else if (version.empty())
              in.fail("expected $MeshFormat first, found '" + l +
                      "': not a Gmsh ASCII mesh");
            else if (l == "$Entities")
              read_entities();
            else if (l == "$Nodes")
              read_nodes();
            else if (l == "$Elements")
              read_elements();
            else if (l[0] == '$' && l.rfind("$End", 0) != 0)
              in.skip_section(l);
            else
              in.fail("unexpected line '" + l + "' outside a section");
          }
        if (version.empty())
          in.fail("no $MeshFormat section: not a Gmsh ASCII mesh");
        return assemble();
      }

    private:
      GmshLines   in;
      std::string version; // "2.2" or "4.1" (2.0 and 2.1 read as 2.2)
      // Physical tag of each (dimension, entity tag) of format 4.1.
      std::map<std::pair<int, int>, int> entity_physical;
      // Raw nodes in file order, and the index of each raw tag.
      std::vector<Point<3>>                       node_x;
      std::vector<unsigned int>                   node_line;
      std::vector<long long>                      node_tag;
      std::unordered_map<long long, unsigned int> node_index;
      std::vector<RawElement<dim + 1>>            raw_cells;
      std::vector<RawElement<dim>>                raw_facets;
      unsigned int                                n_ignored_same_dimension = 0;
      unsigned int first_ignored_line = 0; ///< of that kind of element
      long long    first_ignored_type = 0;

      bool
        v4() const
      {
        return version == "4.1";
      }

      void
        read_format()
      {
        in.require("$MeshFormat");
        in.expect_tokens(3, "version, file type, data size");
        const std::string v = in.tokens[0];
        if (v != "4.1" && v != "2.2" && v != "2.1" && v != "2")
          in.fail("unsupported Gmsh format version " + v +
                  " (2.2 and 4.1 are read; gmsh -format msh22 or msh41)");
        if (in.integer(1) != 0)
          in.fail("binary Gmsh files are not read; write ASCII (gmsh "
                  "-bin 0 or Mesh.Binary = 0)");
        version = (v == "4.1") ? "4.1" : "2.2";
        in.expect_end("$MeshFormat");
      }

      void
        read_entities()
      {
        if (!v4())
          in.fail("$Entities in a format " + version + " file");
        in.require("$Entities");
        in.expect_tokens(4, "numbers of points, curves, surfaces, volumes");
        std::array<std::size_t, 4> n;
        for (unsigned int d = 0; d < 4; ++d)
          n[d] = in.count(d);
        for (int d = 0; d < 4; ++d)
          for (std::size_t e = 0; e < n[d]; ++e)
            {
              in.require("$Entities");
              // A point has its coordinates, the others a bounding box.
              const unsigned int n_physical_column = (d == 0) ? 4 : 7;
              const std::size_t  n_physical = in.count(n_physical_column);
              const int          tag        = int(in.integer(0));
              // An entity in several physical groups: the first one wins,
              // as in a format 2.2 file where the first tag is the physical.
              entity_physical[{d, tag}] =
                (n_physical > 0) ? int(in.integer(n_physical_column + 1)) : 0;
            }
        in.expect_end("$Entities");
      }

      void
        add_node(const long long    tag,
                 const Point<3>    &x,
                 const unsigned int line)
      {
        if (!node_index.emplace(tag, node_x.size()).second)
          in.fail_at(line, "node " + std::to_string(tag) + " defined twice");
        node_x.push_back(x);
        node_line.push_back(line);
        node_tag.push_back(tag);
      }

      /// A section of $Nodes or $Elements: in format 2 a count, then
      /// that many records, each read by `record`; in format 4 a header of
      /// four numbers (`header`: what they are), the first the count of
      /// blocks, each read by `block` from its first line on.
      template <typename Record, typename Block>
      void
        read_counted_section(const std::string &section,
                             const char        *header,
                             const Record      &record,
                             const Block       &block)
      {
        in.require(section);
        if (!v4())
          {
            const std::size_t n = in.count(0);
            for (std::size_t i = 0; i < n; ++i)
              {
                in.require(section);
                record();
              }
          }
        else
          {
            in.expect_tokens(4, header);
            const std::size_t n_blocks = in.count(0);
            for (std::size_t b = 0; b < n_blocks; ++b)
              {
                in.require(section);
                block();
              }
          }
        in.expect_end(section);
      }

      void
        read_nodes()
      {
        read_counted_section(
          "$Nodes",
          "blocks, nodes, min tag, max tag",
          [this]() {
            in.expect_tokens(4, "node tag and x y z");
            add_node(in.integer(0),
                     Point<3>(in.real(1), in.real(2), in.real(3)),
                     in.line_number);
          },
          [this]() {
            in.expect_tokens(4,
                             "entity dim, entity tag, parametric, "
                             "number of nodes");
            const std::size_t      n = in.count(3);
            std::vector<long long> tags(n);
            for (std::size_t i = 0; i < n; ++i)
              {
                in.require("$Nodes");
                tags[i] = in.integer(0);
              }
            for (std::size_t i = 0; i < n; ++i)
              {
                in.require("$Nodes");
                in.expect_tokens(3, "x y z");
                add_node(tags[i],
                         Point<3>(in.real(0), in.real(1), in.real(2)),
                         in.line_number);
              }
          });
      }

      /// One element line; `first_node` is the column of its first node.
      void
        add_element(const long long    type,
                    const int          physical,
                    const unsigned int first_node)
      {
        int          d;
        unsigned int n_corners, n_nodes;
        if (!element_type_info(type, d, n_corners, n_nodes))
          return; // another element type: ignored, as documented
        if (d > dim)
          in.fail("element of dimension " + std::to_string(d) + " (type " +
                  std::to_string(type) + ") in a mesh read as " +
                  std::to_string(dim) + "D");
        if (d < dim - 1)
          return;
        if (!is_simplex(type))
          {
            if (d == dim && n_ignored_same_dimension++ == 0)
              {
                first_ignored_line = in.line_number;
                first_ignored_type = type;
              }
            return;
          }
        in.expect_tokens(first_node + n_nodes,
                         "element tag, " +
                           std::string(v4() ? "" : "type, tags, ") +
                           std::to_string(n_nodes) + " nodes");
        if (d == dim)
          raw_cells.push_back(element_of_line<dim + 1>(physical, first_node));
        else
          raw_facets.push_back(element_of_line<dim>(physical, first_node));
      }

      /// The element of n nodes on the current line.
      template <int n>
      RawElement<n>
        element_of_line(const int physical, const unsigned int first_node) const
      {
        RawElement<n> e;
        for (unsigned int v = 0; v < n; ++v)
          e.nodes[v] = in.integer(first_node + v);
        e.tag  = physical;
        e.line = in.line_number;
        e.id   = in.integer(0);
        return e;
      }

      void
        read_elements()
      {
        read_counted_section(
          "$Elements",
          "blocks, elements, min tag, max tag",
          [this]() {
            in.expect_tokens(3, "element tag, type, number of tags");
            const std::size_t n_tags = in.count(2);
            // The first tag is the physical group (0: none).
            const int physical = (n_tags > 0) ? int(in.integer(3)) : 0;
            add_element(in.integer(1), physical, 3 + n_tags);
          },
          [this]() {
            in.expect_tokens(4,
                             "entity dim, entity tag, element type, "
                             "number of elements");
            const int         entity_dim = int(in.integer(0));
            const int         entity_tag = int(in.integer(1));
            const long long   type       = in.integer(2);
            const std::size_t n          = in.count(3);
            const auto it      = entity_physical.find({entity_dim, entity_tag});
            const int physical = (it != entity_physical.end()) ? it->second : 0;
            for (std::size_t i = 0; i < n; ++i)
              {
                in.require("$Elements");
                add_element(type, physical, 1);
              }
          });
      }

      unsigned int
        raw_node(const long long tag, const RawElement<dim + 1> &e) const
      {
        const auto it = node_index.find(tag);
        if (it == node_index.end())
          in.fail_at(e.line,
                     "element " + std::to_string(e.id) + " uses node " +
                       std::to_string(tag) +
                       ", which is not in $Nodes (node index out of range)");
        return it->second;
      }

      /// The mesh from what was read, checked: simplices only, every node
      /// at its own position, no element of zero volume, no two elements
      /// on one side of a face they share.
      InitialMesh<dim>
        assemble()
      {
        check_simplices_only();
        const std::vector<const RawElement<dim + 1> *> cells = unique_cells();
        InitialMesh<dim>                               mesh;
        Point<3>                                       lo, hi;
        const std::vector<unsigned int>                new_index =
          add_vertices(cells, mesh, lo, hi);
        if (dim == 2)
          check_planar(new_index, lo, hi);
        check_coincident_nodes(new_index, lo, hi);
        add_cells(cells, new_index, mesh);
        mesh.orient_cells();
        check_shared_faces(cells, new_index, mesh);
        add_boundary_facets(new_index, mesh);
        return mesh;
      }

      /// The name of a cell in messages.
      static constexpr const char *cell_name =
        (dim == 2) ? "triangle" : "tetrahedron";

      /// Quadrilaterals, hexahedra, prisms or pyramids beside (or instead
      /// of) the simplices: dropping them would run on part of the body.
      void
        check_simplices_only() const
      {
        if (n_ignored_same_dimension > 0)
          in.fail_at(first_ignored_line,
                     std::to_string(n_ignored_same_dimension) + " " +
                       std::to_string(dim) + "D elements that are not " +
                       (dim == 2 ? "triangles" : "tetrahedra") +
                       " (the first of Gmsh type " +
                       std::to_string(first_ignored_type) + " here), beside " +
                       std::to_string(raw_cells.size()) +
                       " that are: pfem reads simplices only. Mesh without "
                       "recombination (Gmsh: Mesh.RecombineAll = 0, no "
                       "Recombine / Transfinite ... Recombine)");
        if (raw_cells.empty())
          in.fail(std::string("no ") + (dim == 2 ? "triangles" : "tetrahedra") +
                  " in the file");
      }

      /// The cells, each once: a format 2.2 file repeats an element once
      /// per physical group it is in; the first copy is kept.
      std::vector<const RawElement<dim + 1> *>
        unique_cells() const
      {
        std::vector<const RawElement<dim + 1> *>                  cells;
        std::map<std::array<unsigned int, dim + 1>, unsigned int> seen;
        for (const auto &e : raw_cells)
          {
            std::array<unsigned int, dim + 1> key;
            for (unsigned int v = 0; v < dim + 1; ++v)
              key[v] = raw_node(e.nodes[v], e);
            std::sort(key.begin(), key.end());
            if (seen.emplace(key, 0).second)
              cells.push_back(&e);
          }
        return cells;
      }

      /// The vertices of the mesh: only the nodes of cells survive, in file
      /// order. Returns the vertex of each raw node (invalid for the
      /// others); lo and hi bound the vertices.
      std::vector<unsigned int>
        add_vertices(const std::vector<const RawElement<dim + 1> *> &cells,
                     InitialMesh<dim>                               &mesh,
                     Point<3>                                       &lo,
                     Point<3>                                       &hi) const
      {
        std::vector<unsigned int> new_index(node_x.size(),
                                            numbers::invalid_unsigned_int);
        for (const auto *e : cells)
          for (const long long t : e->nodes)
            new_index[node_index.at(t)] = 0;

        lo = node_x[node_index.at(cells[0]->nodes[0])];
        hi = lo;
        for (unsigned int i = 0; i < node_x.size(); ++i)
          if (new_index[i] == 0)
            {
              new_index[i] = mesh.vertices.size();
              Point<dim> x;
              for (unsigned int d = 0; d < dim; ++d)
                x[d] = node_x[i][d];
              mesh.vertices.push_back(x);
              for (unsigned int d = 0; d < 3; ++d)
                {
                  lo[d] = std::min(lo[d], node_x[i][d]);
                  hi[d] = std::max(hi[d], node_x[i][d]);
                }
            }
        return new_index;
      }

      /// A 2D mesh must lie in z = 0.
      void
        check_planar(const std::vector<unsigned int> &new_index,
                     const Point<3>                  &lo,
                     const Point<3>                  &hi) const
      {
        const double extent = lo.distance(hi);
        for (unsigned int i = 0; i < node_x.size(); ++i)
          if (new_index[i] != numbers::invalid_unsigned_int &&
              std::abs(node_x[i][2]) > planarity_tolerance * extent)
            in.fail_at(node_line[i],
                       "node " + std::to_string(node_tag[i]) +
                         " has z != 0: a 2D mesh must lie in the plane "
                         "z = 0");
      }

      /// Two nodes at one position (an unmerged seam: the elements on its
      /// two sides are not connected, or fold over each other).
      void
        check_coincident_nodes(const std::vector<unsigned int> &new_index,
                               const Point<3>                  &lo,
                               const Point<3>                  &hi) const
      {
        std::vector<unsigned int> used;
        for (unsigned int i = 0; i < node_x.size(); ++i)
          if (new_index[i] != numbers::invalid_unsigned_int)
            used.push_back(i);
        std::sort(used.begin(), used.end(), [&](const auto a, const auto b) {
          return node_x[a][0] < node_x[b][0];
        });
        const double tolerance =
          coincidence_tolerance * std::max(lo.distance(hi), 1e-300);
        for (std::size_t a = 0; a < used.size(); ++a)
          for (std::size_t b = a + 1;
               b < used.size() &&
               node_x[used[b]][0] - node_x[used[a]][0] <= tolerance;
               ++b)
            if (node_x[used[a]].distance(node_x[used[b]]) <= tolerance)
              {
                const unsigned int i = std::min(used[a], used[b]),
                                   j = std::max(used[a], used[b]);
                std::ostringstream where;
                where << node_x[i];
                in.fail_at(node_line[j],
                           "nodes " + std::to_string(node_tag[i]) + " and " +
                             std::to_string(node_tag[j]) +
                             " are at the same position (" + where.str() +
                             "); merge them (Gmsh: Coherence, or "
                             "Geometry.AutoCoherence)");
              }
      }

      /// The cells in vertex numbers, with their physical tags; none of
      /// zero volume.
      void
        add_cells(const std::vector<const RawElement<dim + 1> *> &cells,
                  const std::vector<unsigned int>                &new_index,
                  InitialMesh<dim>                               &mesh) const
      {
        for (const auto *e : cells)
          {
            std::array<unsigned int, dim + 1> c;
            for (unsigned int v = 0; v < dim + 1; ++v)
              c[v] = new_index[node_index.at(e->nodes[v])];
            mesh.cells.push_back(c);
            mesh.cell_tags.push_back(e->tag);
            const unsigned int k       = mesh.cells.size() - 1;
            double             longest = 0.;
            for (unsigned int a = 0; a < dim + 1; ++a)
              for (unsigned int b = a + 1; b < dim + 1; ++b)
                longest =
                  std::max(longest,
                           mesh.vertices[c[a]].distance(mesh.vertices[c[b]]));
            if (!(std::abs(mesh.signed_cell_volume(k)) >
                  zero_volume_tolerance * std::pow(longest, dim)))
              in.fail_at(e->line,
                         std::string("zero-volume ") + cell_name +
                           " (element " + std::to_string(e->id) + ")");
          }
      }

      /// A facet of two elements has their other nodes on its two sides; on
      /// one side the two overlap (a folded or inverted element), and a
      /// facet of three or more elements is not a mesh of a solid.
      void
        check_shared_faces(
          const std::vector<const RawElement<dim + 1> *> &cells,
          const std::vector<unsigned int>                &new_index,
          const InitialMesh<dim>                         &mesh) const
      {
        std::vector<long long> tag_of(mesh.vertices.size());
        for (unsigned int i = 0; i < node_x.size(); ++i)
          if (new_index[i] != numbers::invalid_unsigned_int)
            tag_of[new_index[i]] = node_tag[i];
        std::map<std::array<unsigned int, dim>, std::vector<unsigned int>>
          elements_of;
        for (unsigned int k = 0; k < mesh.cells.size(); ++k)
          for (unsigned int skip = 0; skip < dim + 1; ++skip)
            {
              std::array<unsigned int, dim> f;
              for (unsigned int v = 0, n = 0; v < dim + 1; ++v)
                if (v != skip)
                  f[n++] = mesh.cells[k][v];
              std::sort(f.begin(), f.end());
              elements_of[f].push_back(k);
            }
        const auto side = [&](const std::array<unsigned int, dim> &f,
                              const unsigned int                   k) {
          unsigned int opposite = 0;
          for (const unsigned int v : mesh.cells[k])
            if (std::find(f.begin(), f.end(), v) == f.end())
              opposite = v;
          const auto &x = mesh.vertices;
          if constexpr (dim == 2)
            return cross_product_2d(x[f[1]] - x[f[0]]) *
                   (x[opposite] - x[f[0]]);
          else
            return cross_product_3d(x[f[1]] - x[f[0]], x[f[2]] - x[f[0]]) *
                   (x[opposite] - x[f[0]]);
        };
        for (const auto &[f, elements] : elements_of)
          {
            if (elements.size() < 2)
              continue;
            std::string nodes;
            for (const unsigned int v : f)
              nodes += (nodes.empty() ? "" : ", ") + std::to_string(tag_of[v]);
            const auto *e0 = cells[elements[0]], *e1 = cells[elements[1]];
            if (elements.size() > 2)
              in.fail_at(cells[elements[2]]->line,
                         std::to_string(elements.size()) + " " + cell_name +
                           "s (elements " + std::to_string(e0->id) + ", " +
                           std::to_string(e1->id) + ", " +
                           std::to_string(cells[elements[2]]->id) +
                           ") share the face of nodes " + nodes +
                           ": the elements overlap");
            if (side(f, elements[0]) * side(f, elements[1]) > 0.)
              in.fail_at(e1->line,
                         std::string(cell_name) + "s " +
                           std::to_string(e0->id) + " and " +
                           std::to_string(e1->id) +
                           " lie on the same side of their common face "
                           "(nodes " +
                           nodes +
                           "): the mesh folds over itself there (an "
                           "inverted element)");
          }
      }

      /// The boundary facets in vertex numbers, each once, with their
      /// physical tags; their nodes must be nodes of cells.
      void
        add_boundary_facets(const std::vector<unsigned int> &new_index,
                            InitialMesh<dim>                &mesh) const
      {
        std::map<std::array<unsigned int, dim>, unsigned int> seen_facets;
        for (const auto &e : raw_facets)
          {
            std::array<unsigned int, dim> f;
            for (unsigned int v = 0; v < dim; ++v)
              {
                const auto it = node_index.find(e.nodes[v]);
                if (it == node_index.end())
                  in.fail_at(e.line,
                             "element " + std::to_string(e.id) + " uses node " +
                               std::to_string(e.nodes[v]) +
                               ", which is not in $Nodes (node index out of "
                               "range)");
                f[v] = new_index[it->second];
                if (f[v] == numbers::invalid_unsigned_int)
                  in.fail_at(e.line,
                             "boundary element " + std::to_string(e.id) +
                               " uses node " + std::to_string(e.nodes[v]) +
                               ", which is in no " + cell_name);
              }
            std::array<unsigned int, dim> key = f;
            std::sort(key.begin(), key.end());
            if (seen_facets.emplace(key, 0).second)
              {
                mesh.boundary_faces.push_back(f);
                mesh.boundary_face_tags.push_back(e.tag);
              }
          }
      }
    };
  } // namespace

  template <int dim>
  InitialMesh<dim>
    read_gmsh(const std::string &filename)
  {
    GmshReader<dim> reader(filename);
    return reader.read();
  }

  template InitialMesh<2>
    read_gmsh<2>(const std::string &);
  template InitialMesh<3>
    read_gmsh<3>(const std::string &);
} // namespace pfem
