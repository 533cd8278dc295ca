#include <pfem/io/collective.h>
#include <pfem/io/columns.h>
#include <pfem/io/run_files.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    struct ColumnRow
    {
      std::string pattern, unit_2d, unit_3d, meaning;
    };

    // clang-format off
    std::vector<ColumnRow> &
      table()
    {
      static std::vector<ColumnRow> rows = {
#include "column_table.inc"
      };
      return rows;
    }
    // clang-format on

    /// Whether `name` is `pattern` with its placeholders (<b>, <c>, <k>,
    /// <t>: a number; <axis>: x, y or z) filled in.
    bool
      matches(const std::string &pattern, const std::string &name)
    {
      std::size_t p = 0, n = 0;
      while (p < pattern.size())
        {
          if (pattern.compare(p, 6, "<axis>") == 0)
            {
              if (n >= name.size() ||
                  (name[n] != 'x' && name[n] != 'y' && name[n] != 'z'))
                return false;
              p += 6, ++n;
            }
          else if (pattern[p] == '<' && p + 2 < pattern.size() &&
                   pattern[p + 2] == '>')
            {
              const std::size_t start = n;
              while (n < name.size() && name[n] >= '0' && name[n] <= '9')
                ++n;
              if (n == start)
                return false;
              p += 3;
            }
          else
            {
              if (n >= name.size() || name[n] != pattern[p])
                return false;
              ++p, ++n;
            }
        }
      return n == name.size();
    }

    /// JSON string escaping of plain text.
    std::string
      json_string(const std::string &text)
    {
      std::string out = "\"";
      for (const char c : text)
        if (c == '"' || c == '\\')
          out += std::string("\\") + c;
        else if (static_cast<unsigned char>(c) < 0x20)
          {
            std::ostringstream hex;
            hex << "\\u" << std::hex << std::setw(4) << std::setfill('0')
                << static_cast<int>(c);
            out += hex.str();
          }
        else
          out += c;
      return out + "\"";
    }
  } // namespace

  void
    describe_columns(const std::string &pattern,
                     const std::string &unit_2d,
                     const std::string &unit_3d,
                     const std::string &meaning)
  {
    for (const ColumnRow &row : table())
      if (row.pattern == pattern)
        return;
    table().push_back({pattern, unit_2d, unit_3d, meaning});
  }

  ColumnDescription
    describe_column(const std::string &name, const int dim)
  {
    for (const ColumnRow &row : table())
      if (matches(row.pattern, name))
        return {name, dim == 2 ? row.unit_2d : row.unit_3d, row.meaning};
    throw std::logic_error("the CSV column '" + name +
                           "' is not described in source/io/column_table.inc "
                           "(add its unit and meaning there)");
  }

  std::string
    columns_json(const std::string              &csv_name,
                 const std::vector<std::string> &columns,
                 const int                       dim,
                 const double                    thickness)
  {
    std::ostringstream out;
    out << std::setprecision(17) << "{\n  \"csv\": " << json_string(csv_name)
        << ",\n  \"dimension\": " << dim;
    if (dim == 2)
      out << ",\n  \"thickness\": " << thickness;
    out << ",\n  \"columns\": [";
    for (std::size_t i = 0; i < columns.size(); ++i)
      {
        const ColumnDescription d = describe_column(columns[i], dim);
        out << (i ? "," : "") << "\n    {\"name\": " << json_string(d.name)
            << ", \"unit\": " << json_string(d.unit)
            << ", \"meaning\": " << json_string(d.meaning) << "}";
      }
    out << "\n  ]\n}\n";
    return out.str();
  }

  void
    write_columns_file(const MPI_Comm                  comm,
                       const std::string              &directory,
                       const std::string              &base,
                       const std::vector<std::string> &columns,
                       const int                       dim,
                       const double                    thickness)
  {
    // described on every rank: a missing row fails everywhere alike
    const std::string text =
      columns_json(base + ".csv", columns, dim, thickness);
    run_on_root(comm, [&]() {
      const std::string file = directory + "/" + base + ".columns.json";
      const std::string tmp  = file + ".tmp";
      write_text_file(tmp, text);
      std::error_code error;
      std::filesystem::rename(tmp, file, error);
      if (error)
        throw std::runtime_error("cannot write '" + file +
                                 "': " + error.message());
    });
  }
} // namespace pfem
