// The reader of VTU (VTK XML UnstructuredGrid) files, surfaces or
// tetrahedral volume meshes: ASCII or base64 inline data, zlib-compressed or
// not.

#include "reader_tools.h"
#include "xml_tools.h"

#include <zlib.h>

#include <array>
#include <limits>
#include <map>
#include <type_traits>

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      bool
      parse_vtk_type(const std::string &name, Scalar &type)
      {
        static const std::pair<const char *, Scalar> table[]
          = {{"Int8", Scalar::int8},
             {"UInt8", Scalar::uint8},
             {"Int16", Scalar::int16},
             {"UInt16", Scalar::uint16},
             {"Int32", Scalar::int32},
             {"UInt32", Scalar::uint32},
             {"Int64", Scalar::int64},
             {"UInt64", Scalar::uint64},
             {"Float32", Scalar::float32},
             {"Float64", Scalar::float64}};
        return find_scalar(table, name, type);
      }



      /** How the binary DataArrays of a file are encoded (VTKFile attributes).
       */
      struct VtuEncoding
      {
        Scalar header_type = Scalar::uint32;
        bool   swap        = false;
        bool   compressed  = false;
      };



      VtuEncoding
      vtu_encoding(const std::string &file,
                   const std::string &text,
                   const XmlTag      &root)
      {
        const unsigned int line = line_of(text, root.begin);
        VtuEncoding        e;

        const std::string header_type = root.attribute("header_type", "UInt32");
        if (header_type == "UInt64")
          e.header_type = Scalar::uint64;
        else if (header_type != "UInt32")
          fail(file,
               line,
               "header_type '" + header_type
                 + "' is not supported (UInt32 or UInt64)");

        const std::string order = root.attribute("byte_order", "LittleEndian");
        if (order != "LittleEndian" && order != "BigEndian")
          fail(file,
               line,
               "unknown byte_order '" + order
                 + "' (LittleEndian or BigEndian)");
        e.swap = (order == "LittleEndian") != host_is_little_endian();

        const std::string compressor = root.attribute("compressor");
        if (compressor == "vtkZLibDataCompressor")
          e.compressed = true;
        else if (!compressor.empty())
          fail(file,
               line,
               "compressor '" + compressor
                 + "' is not supported (only vtkZLibDataCompressor)");
        return e;
      }



      /**
       * The raw bytes of a format="binary" DataArray. Uncompressed: header
       * [nbytes], then the data. zlib: header [nblocks, block size, size of
       * the last block (0: full), compressed size of each block], then the
       * compressed blocks.
       */
      std::string
      decode_vtu_binary(const std::string &file,
                        const unsigned int line,
                        const std::string &array,
                        const char        *begin,
                        const char        *end,
                        const VtuEncoding &e)
      {
        std::string bytes;
        if (!decode_base64(begin, end, bytes))
          fail(file,
               line,
               "DataArray '" + array
                 + "' contains a character that is not base64");

        const std::size_t word_size = size_of(e.header_type);
        const auto        word      = [&](const std::size_t i) -> std::uint64_t
        {
          if ((i + 1) * word_size > bytes.size())
            fail(file,
                 line,
                 "DataArray '" + array
                   + "' is truncated (its header is incomplete)");
          return read_scalar<std::uint64_t>(bytes.data() + i * word_size,
                                            e.header_type,
                                            e.swap);
        };

        if (!e.compressed)
        {
          const std::uint64_t n_bytes = word(0);
          if (n_bytes > bytes.size() - word_size)
            fail(file,
                 line,
                 "DataArray '" + array + "' is truncated: its header gives "
                   + std::to_string(n_bytes) + " bytes, the data has "
                   + std::to_string(bytes.size() - word_size));
          return bytes.substr(word_size, n_bytes);
        }

        const std::uint64_t n_blocks = word(0);
        if (n_blocks > bytes.size())
          fail(file,
               line,
               "DataArray '" + array + "' has a corrupt compression header");
        const std::uint64_t block_size = word(1);
        const std::uint64_t last_size  = word(2);
        std::size_t         position   = (3 + n_blocks) * word_size;
        if (position > bytes.size())
          fail(file,
               line,
               "DataArray '" + array
                 + "' is truncated (its header is incomplete)");
        // zlib cannot expand by more than about 1032:1; a larger claim is a
        // corrupt header, not a reason to allocate.
        const std::uint64_t total
          = n_blocks == 0 ? 0
                          : (n_blocks - 1) * block_size
                              + (last_size ? last_size : block_size);
        if (total / 1100 > bytes.size())
          fail(file,
               line,
               "DataArray '" + array + "' has a corrupt compression header");

        std::string data(total, '\0');
        std::size_t filled = 0;
        for (std::uint64_t b = 0; b < n_blocks; ++b)
        {
          const std::uint64_t compressed = word(3 + b);
          const std::uint64_t size
            = (b + 1 == n_blocks && last_size) ? last_size : block_size;
          if (compressed > bytes.size() - position)
            fail(file,
                 line,
                 "DataArray '" + array + "' is truncated (compressed block "
                   + std::to_string(b) + ")");
          uLongf    length = static_cast<uLongf>(size);
          const int status
            = uncompress(reinterpret_cast<Bytef *>(&data[filled]),
                         &length,
                         reinterpret_cast<const Bytef *>(bytes.data()
                                                         + position),
                         static_cast<uLong>(compressed));
          if (status != Z_OK || length != size)
            fail(file,
                 line,
                 "DataArray '" + array + "': block " + std::to_string(b)
                   + " does not decompress (zlib error "
                   + std::to_string(status) + ")");
          position += compressed;
          filled += size;
        }
        return data;
      }



      constexpr std::size_t any_count = std::numeric_limits<std::size_t>::max();

      /**
       * The values of the DataArray @p tag as @p T; @p expected of them, or
       * any number if any_count.
       */
      template <typename T>
      std::vector<T>
      read_data_array(const std::string &file,
                      const std::string &text,
                      const XmlTag      &tag,
                      const VtuEncoding &encoding,
                      const std::size_t  expected)
      {
        const unsigned int line = line_of(text, tag.begin);
        const std::string  name = tag.attribute("Name", "Points");
        const std::string  what = "DataArray '" + name + "'";

        Scalar type = Scalar::float32;
        if (!parse_vtk_type(tag.attribute("type"), type))
          fail(file,
               line,
               what + " has unknown type '" + tag.attribute("type") + "'");
        if (std::is_integral<T>::value && !is_integer(type))
          fail(file,
               line,
               what + " must have an integer type, not "
                 + tag.attribute("type"));

        const std::size_t end = element_end(file, text, "DataArray", tag);

        std::vector<T>    values;
        const std::string format = tag.attribute("format", "ascii");
        if (format == "ascii")
        {
          Tokenizer in(file,
                       text.data() + tag.content,
                       text.data() + end,
                       line_of(text, tag.content));
          while (!in.at_end())
          {
            if (values.size() == expected)
              fail(file,
                   in.line(),
                   what + " has more than " + std::to_string(expected)
                     + " values");
            values.push_back(is_integer(type)
                               ? static_cast<T>(in.integer("an integer"))
                               : static_cast<T>(in.number("a number")));
          }
        }
        else if (format == "binary")
        {
          const std::string bytes = decode_vtu_binary(file,
                                                      line,
                                                      name,
                                                      text.data() + tag.content,
                                                      text.data() + end,
                                                      encoding);
          const std::size_t size  = size_of(type);
          if (bytes.size() % size != 0)
            fail(file,
                 line,
                 what + " has " + std::to_string(bytes.size())
                   + " bytes, not a multiple of " + std::to_string(size));
          values.resize(bytes.size() / size);
          for (std::size_t i = 0; i < values.size(); ++i)
            values[i]
              = read_scalar<T>(bytes.data() + i * size, type, encoding.swap);
        }
        else if (format == "appended")
          fail(
            file,
            line,
            what
              + " has format=\"appended\", which is not supported; write the "
                "file with inline "
                "data (ParaView: data mode Ascii or Binary)");
        else
          fail(file,
               line,
               what + " has unknown format '" + format + "' (ascii or binary)");

        if (expected != any_count && values.size() != expected)
          fail(file,
               line,
               what + " has " + std::to_string(values.size())
                 + " values, expected " + std::to_string(expected));
        return values;
      }



      /** The tag <@p name> inside [from, to), which must be there. */
      XmlTag
      require_tag(const std::string &file,
                  const std::string &text,
                  const std::string &name,
                  const std::size_t  from,
                  const std::size_t  to,
                  const unsigned int line)
      {
        const XmlTag tag = find_tag(file, text, name, from, to);
        if (!tag.found())
          fail(file, line, "no <" + name + "> in the <Piece>");
        return tag;
      }
    } // namespace



    void
    read_vtu_grid(const std::string      &file,
                  const std::string      &text,
                  MeshBuilder            &out,
                  CellArrays             &c,
                  std::vector<long long> &types)
    {
      const XmlTag root = find_tag(file, text, "VTKFile", 0);
      if (!root.found())
        fail(file, 0, "not a VTK XML file: no <VTKFile> tag");
      if (root.attribute("type") != "UnstructuredGrid")
        fail(file,
             line_of(text, root.begin),
             "VTKFile type '" + root.attribute("type")
               + "' is not supported; a .vtu file holds an UnstructuredGrid");
      const VtuEncoding encoding = vtu_encoding(file, text, root);
      if (text.find("<AppendedData", root.content) != std::string::npos)
        fail(file,
             line_of(text, text.find("<AppendedData")),
             "appended data is not supported; write the file with inline data "
             "(ParaView: data mode Ascii or Binary)");

      const XmlTag piece = find_tag(file, text, "Piece", root.content);
      if (!piece.found())
        fail(file, 0, "no <Piece> in the file");
      const unsigned int piece_line = line_of(text, piece.begin);
      const XmlTag second_piece = find_tag(file, text, "Piece", piece.content);
      if (second_piece.found())
        fail(file,
             line_of(text, second_piece.begin),
             "more than one <Piece> is not supported");
      const std::size_t n_points
        = count_attribute(file, text, piece, "NumberOfPoints", "<Piece>");
      const std::size_t n_cells
        = count_attribute(file, text, piece, "NumberOfCells", "<Piece>");
      const std::size_t piece_end = text.find("</Piece>", piece.content);

      // Points
      const XmlTag points = require_tag(
        file, text, "Points", piece.content, piece_end, piece_line);
      const XmlTag xyz_tag = require_tag(file,
                                         text,
                                         "DataArray",
                                         points.content,
                                         text.find("</Points>", points.content),
                                         line_of(text, points.begin));
      if (xyz_tag.attribute("NumberOfComponents", "1") != "3")
        fail(file,
             line_of(text, xyz_tag.begin),
             "the Points DataArray must have NumberOfComponents=\"3\"");
      const std::vector<double> xyz
        = read_data_array<double>(file, text, xyz_tag, encoding, 3 * n_points);
      for (std::size_t i = 0; i < n_points; ++i)
        out.add_vertex(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], 0);

      // Cells: the arrays by their names
      const XmlTag cells_tag = require_tag(
        file, text, "Cells", piece.content, piece_end, piece_line);
      const std::size_t cells_end = text.find("</Cells>", cells_tag.content);
      std::map<std::string, XmlTag> arrays;
      for (XmlTag a
           = find_tag(file, text, "DataArray", cells_tag.content, cells_end);
           a.found();
           a = find_tag(file, text, "DataArray", a.content, cells_end))
        arrays[a.attribute("Name")] = a;
      for (const char *name : {"connectivity", "offsets", "types"})
        if (arrays.count(name) == 0)
          fail(file,
               line_of(text, cells_tag.begin),
               std::string("<Cells> has no DataArray Name=\"") + name + "\"");

      c.connectivity = read_data_array<long long>(
        file, text, arrays["connectivity"], encoding, any_count);
      const std::vector<long long> ends = read_data_array<long long>(
        file, text, arrays["offsets"], encoding, n_cells);
      types = read_data_array<long long>(
        file, text, arrays["types"], encoding, n_cells);
      c.offsets.insert(c.offsets.end(), ends.begin(), ends.end());
      check_offsets(file, line_of(text, arrays["offsets"].begin), c);
    }



    SurfaceMesh
    read_vtu(const std::string &file, const std::string &text)
    {
      MeshBuilder            out(file, "cell");
      CellArrays             cells;
      std::vector<long long> types;
      read_vtu_grid(file, text, out, cells, types);
      add_cells(out, cells, &types);
      return out.finish();
    }



    TetMesh
    read_vtu_tets(const std::string &file, const std::string &text)
    {
      MeshBuilder            out(file, "tetrahedron");
      CellArrays             cells;
      std::vector<long long> types;
      read_vtu_grid(file, text, out, cells, types);
      add_tetrahedra(out, cells, types);
      return out.finish_tetrahedra();
    }
  } // namespace surface_readers
} // namespace sulcus
