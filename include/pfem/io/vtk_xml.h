// The data arrays of VTK's XML formats (VTU, PVTU), in either encoding VTK
// reads: "ascii" (text, a tuple a line) or "binary" (inline, zlib-compressed
// and base64-encoded, with a UInt64 header: the files must then declare
// header_type="UInt64" and compressor="vtkZLibDataCompressor" in their
// VTKFile element, see vtk_file_attributes).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace pfem
{
  namespace vtk_xml
  {
    /// The value types pfem writes, by their VTK names.
    enum class Type
    {
      Float64,
      Int32,
      Int64,
      UInt8
    };

    const char *
      type_name(const Type type);

    /// The encodings of the "VTU format" entry.
    enum class Encoding
    {
      ascii,
      binary
    };

    /// The attributes of the VTKFile element that the encoding needs after
    /// type="...": version, byte order and, for binary, the header type and
    /// the compressor.
    std::string
      vtk_file_attributes(const Encoding encoding);

    /// Writes one <DataArray> element, start tag to end tag: `attributes`
    /// are those before format= (type, Name, NumberOfComponents), `values`
    /// the tuples one after the other, n_components each (ascii: a tuple a
    /// line). Integers are stored in doubles: exact up to 2^53. An empty
    /// array is written as ascii, whatever the encoding.
    void
      write_data_array(std::ostream              &out,
                       const std::string         &attributes,
                       const Type                 type,
                       const std::vector<double> &values,
                       const unsigned int         n_components,
                       const Encoding             encoding);

  } // namespace vtk_xml
} // namespace pfem
