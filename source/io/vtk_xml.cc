#include <pfem/io/vtk_xml.h>

#include <zlib.h>

#include <cstring>
#include <stdexcept>

namespace pfem
{
  namespace vtk_xml
  {
    namespace
    {
      /// The host's byte order: binary arrays are written as they lie in
      /// memory, and the file says which order that is.
      bool
        little_endian()
      {
        const std::uint16_t one = 1;
        unsigned char       first;
        std::memcpy(&first, &one, 1);
        return first == 1;
      }

      template <typename T>
      void
        append(std::vector<unsigned char> &bytes, const T value)
      {
        const std::size_t at = bytes.size();
        bytes.resize(at + sizeof(T));
        std::memcpy(bytes.data() + at, &value, sizeof(T));
      }

      std::vector<unsigned char>
        raw_bytes(const Type type, const std::vector<double> &values)
      {
        std::vector<unsigned char> bytes;
        std::size_t                width = 8;
        if (type == Type::Int32)
          width = 4;
        else if (type == Type::UInt8)
          width = 1;
        bytes.reserve(values.size() * width);
        for (const double v : values)
          switch (type)
            {
              case Type::Float64:
                append(bytes, v);
                break;
              case Type::Int32:
                append(bytes, static_cast<std::int32_t>(v));
                break;
              case Type::Int64:
                append(bytes, static_cast<std::int64_t>(v));
                break;
              case Type::UInt8:
                append(bytes, static_cast<std::uint8_t>(v));
                break;
            }
        return bytes;
      }

      /// Base64 (RFC 4648, with padding) of `size` bytes.
      std::string
        base64(const unsigned char *bytes, const std::size_t size)
      {
        static const char alphabet[] =
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        out.reserve((size + 2) / 3 * 4);
        for (std::size_t i = 0; i < size; i += 3)
          {
            const std::size_t   n = size - i < 3 ? size - i : 3;
            const std::uint32_t word =
              (std::uint32_t(bytes[i]) << 16) |
              (n > 1 ? std::uint32_t(bytes[i + 1]) << 8 : 0u) |
              (n > 2 ? std::uint32_t(bytes[i + 2]) : 0u);
            out += alphabet[(word >> 18) & 63];
            out += alphabet[(word >> 12) & 63];
            out += n > 1 ? alphabet[(word >> 6) & 63] : '=';
            out += n > 2 ? alphabet[word & 63] : '=';
          }
        return out;
      }

      /// The bytes of a binary data array as VTK stores them: the
      /// zlib-compressed data in one block behind its header {1, n, n, c}
      /// (UInt64: blocks, block size, last block size, compressed size),
      /// the header and the data each base64-encoded (what
      /// vtkXMLDataParser reads for header_type="UInt64").
      std::string
        compressed_base64(const std::vector<unsigned char> &bytes)
      {
        uLongf                     size = compressBound(bytes.size());
        std::vector<unsigned char> compressed(size);
        // level 1: on a 3d160k step the arrays compress to 32 % instead of
        // 31 % at zlib's default level 6, 2.3 times faster (doc/performance.md,
        // "Output")
        if (compress2(compressed.data(),
                      &size,
                      bytes.data(),
                      bytes.size(),
                      Z_BEST_SPEED) != Z_OK)
          throw std::runtime_error("zlib could not compress a VTU data array");
        std::vector<unsigned char> header;
        for (const std::uint64_t word : {std::uint64_t(1),
                                         std::uint64_t(bytes.size()),
                                         std::uint64_t(bytes.size()),
                                         std::uint64_t(size)})
          append(header, word);
        return base64(header.data(), header.size()) +
               base64(compressed.data(), size);
      }
    } // namespace

    const char *
      type_name(const Type type)
    {
      switch (type)
        {
          case Type::Float64:
            return "Float64";
          case Type::Int32:
            return "Int32";
          case Type::Int64:
            return "Int64";
          case Type::UInt8:
            return "UInt8";
        }
      return "";
    }

    std::string
      vtk_file_attributes(const Encoding encoding)
    {
      const std::string order = little_endian() ? "LittleEndian" : "BigEndian";
      if (encoding == Encoding::ascii)
        return "version=\"0.1\" byte_order=\"" + order + "\"";
      return "version=\"1.0\" byte_order=\"" + order +
             "\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"";
    }

    void
      write_data_array(std::ostream              &out,
                       const std::string         &attributes,
                       const Type                 type,
                       const std::vector<double> &values,
                       const unsigned int         n_components,
                       const Encoding             encoding)
    {
      out << "<DataArray " << attributes;
      if (encoding == Encoding::binary && !values.empty())
        {
          out << " format=\"binary\">\n"
              << compressed_base64(raw_bytes(type, values)) << "\n";
        }
      else
        {
          out << " format=\"ascii\">\n";
          for (std::size_t i = 0; i < values.size(); ++i)
            {
              if (type == Type::Float64)
                out << values[i];
              else
                out << static_cast<long long>(values[i]);
              out << ((i + 1) % n_components == 0 ? '\n' : ' ');
            }
        }
      out << "</DataArray>\n";
    }
  } // namespace vtk_xml
} // namespace pfem
