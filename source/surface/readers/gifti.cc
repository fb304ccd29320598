// The reader of GIfTI files (.surf.gii, .shape.gii, .func.gii, .gii): the
// point set and triangle arrays of a surface and the per-vertex data
// arrays, in ASCII, base64 and gzipped base64 encodings, either byte order,
// row- or column-major.

#include "reader_tools.h"
#include "xml_tools.h"

#include <limits>

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      bool
      parse_nifti_type(const std::string &name, Scalar &type)
      {
        static const std::pair<const char *, Scalar> table[]
          = {{"NIFTI_TYPE_INT8", Scalar::int8},
             {"NIFTI_TYPE_UINT8", Scalar::uint8},
             {"NIFTI_TYPE_INT16", Scalar::int16},
             {"NIFTI_TYPE_UINT16", Scalar::uint16},
             {"NIFTI_TYPE_INT32", Scalar::int32},
             {"NIFTI_TYPE_UINT32", Scalar::uint32},
             {"NIFTI_TYPE_INT64", Scalar::int64},
             {"NIFTI_TYPE_UINT64", Scalar::uint64},
             {"NIFTI_TYPE_FLOAT32", Scalar::float32},
             {"NIFTI_TYPE_FLOAT64", Scalar::float64}};
        return find_scalar(table, name, type);
      }



      /** The text of element <@p name> in [from, to), CDATA unwrapped. */
      std::string
      element_text(const std::string &file,
                   const std::string &text,
                   const std::string &name,
                   const std::size_t  from,
                   const std::size_t  to)
      {
        const XmlTag tag = find_tag(file, text, name, from, to);
        if (!tag.found())
          return "";
        std::string value
          = text.substr(tag.content,
                        element_end(file, text, name, tag) - tag.content);
        const std::size_t open = value.find("<![CDATA[");
        if (open != std::string::npos)
        {
          const std::size_t close = value.find("]]>", open);
          value
            = value.substr(open + 9,
                           (close == std::string::npos ? value.size() : close)
                             - open - 9);
        }
        const auto first = value.find_first_not_of(" \t\r\n");
        const auto last  = value.find_last_not_of(" \t\r\n");
        return first == std::string::npos
                 ? ""
                 : value.substr(first, last - first + 1);
      }



      /** The value of the MetaData entry @p key of [from, to), if any. */
      std::string
      metadata(const std::string &file,
               const std::string &text,
               const std::string &key,
               const std::size_t  from,
               const std::size_t  to)
      {
        for (XmlTag md = find_tag(file, text, "MD", from, to); md.found();
             md        = find_tag(file, text, "MD", md.content, to))
        {
          const std::size_t end = element_end(file, text, "MD", md);
          if (element_text(file, text, "Name", md.content, end) == key)
            return element_text(file, text, "Value", md.content, end);
        }
        return "";
      }



      /** One DataArray: its intent, name, shape and values (row-major). */
      struct Array
      {
        std::string         intent;
        std::string         name;
        unsigned int        line = 0;
        std::size_t         rows = 0, columns = 1;
        bool                integer = false;
        std::vector<double> values;
      };



      Array
      read_array(const std::string &file,
                 const std::string &text,
                 const XmlTag      &tag,
                 const std::size_t  number)
      {
        Array a;
        a.line                = line_of(text, tag.begin);
        const std::string w   = "DataArray " + std::to_string(number);
        a.intent              = tag.attribute("Intent", "NIFTI_INTENT_NONE");
        const std::size_t end = element_end(file, text, "DataArray", tag);

        Scalar type = Scalar::float32;
        if (!parse_nifti_type(tag.attribute("DataType"), type))
          fail(file,
               a.line,
               w + " has unknown DataType '" + tag.attribute("DataType") + "'");
        a.integer = is_integer(type);

        const std::size_t rank
          = count_attribute(file, text, tag, "Dimensionality", w);
        if (rank < 1 || rank > 2)
          fail(file,
               a.line,
               w + " has Dimensionality " + std::to_string(rank)
                 + "; surfaces and per-vertex data have 1 or 2");
        a.rows = count_attribute(file, text, tag, "Dim0", w);
        if (rank == 2)
          a.columns = count_attribute(file, text, tag, "Dim1", w);
        if (a.columns != 0
            && a.rows > std::numeric_limits<std::size_t>::max() / 8 / a.columns)
          fail(file, a.line, w + " has impossibly large dimensions");
        const std::size_t n = a.rows * a.columns;

        const std::string order
          = tag.attribute("ArrayIndexingOrder", "RowMajorOrder");
        if (order != "RowMajorOrder" && order != "ColumnMajorOrder")
          fail(file,
               a.line,
               w + " has unknown ArrayIndexingOrder '" + order
                 + "' (RowMajorOrder or ColumnMajorOrder)");
        const std::string endian = tag.attribute("Endian", "LittleEndian");
        if (endian != "LittleEndian" && endian != "BigEndian")
          fail(file,
               a.line,
               w + " has unknown Endian '" + endian
                 + "' (LittleEndian or BigEndian)");

        const XmlTag data = find_tag(file, text, "Data", tag.content, end);
        if (!data.found())
          fail(file, a.line, w + " has no <Data>");
        const std::size_t   data_end = element_end(file, text, "Data", data);
        const std::string   encoding = tag.attribute("Encoding");
        std::vector<double> values;
        values.reserve(std::min(n, text.size()));
        if (encoding == "ASCII")
        {
          Tokenizer in(file,
                       text.data() + data.content,
                       text.data() + data_end,
                       line_of(text, data.content));
          while (!in.at_end())
          {
            if (values.size() == n)
              fail(file,
                   in.line(),
                   w + " has more than its " + std::to_string(n) + " values");
            values.push_back(a.integer
                               ? static_cast<double>(in.integer("an integer"))
                               : in.number("a number"));
          }
        }
        else if (encoding == "Base64Binary" || encoding == "GZipBase64Binary")
        {
          std::string bytes;
          if (!decode_base64(text.data() + data.content,
                             text.data() + data_end,
                             bytes))
            fail(file,
                 line_of(text, data.content),
                 w + " contains a character that is not base64");
          const std::size_t size = n * size_of(type);
          if (encoding == "GZipBase64Binary")
          {
            std::string raw;
            if (!inflate_exactly(bytes, size, raw))
              fail(file,
                   line_of(text, data.content),
                   w + " does not decompress to its " + std::to_string(size)
                     + " bytes (Dim0 x Dim1 x the size of its DataType)");
            bytes.swap(raw);
          }
          if (bytes.size() != size)
            fail(file,
                 line_of(text, data.content),
                 w + " has " + std::to_string(bytes.size())
                   + " bytes of data, its dimensions and DataType need "
                   + std::to_string(size));
          const bool swap
            = (endian == "LittleEndian") != host_is_little_endian();
          for (std::size_t i = 0; i < n; ++i)
            values.push_back(read_scalar<double>(
              bytes.data() + i * size_of(type), type, swap));
        }
        else if (encoding == "ExternalFileBinary")
          fail(file,
               a.line,
               w
                 + " keeps its data in an external file, which is not "
                   "supported; write the data inline (Base64Binary)");
        else
          fail(file,
               a.line,
               w + " has unknown Encoding '" + encoding
                 + "' (ASCII, Base64Binary, GZipBase64Binary)");
        if (values.size() != n)
          fail(file,
               a.line,
               w + " has " + std::to_string(values.size())
                 + " values, its dimensions need " + std::to_string(n));
        for (std::size_t i = 0; i < n; ++i)
          if (!std::isfinite(values[i]))
            fail(file,
                 a.line,
                 w + ": value " + std::to_string(i) + " is not finite");

        if (order == "ColumnMajorOrder" && a.columns > 1)
        {
          a.values.resize(n);
          for (std::size_t i = 0; i < a.rows; ++i)
            for (std::size_t j = 0; j < a.columns; ++j)
              a.values[i * a.columns + j] = values[j * a.rows + i];
        }
        else
          a.values = std::move(values);
        a.name = metadata(file, text, "Name", tag.content, data.begin);
        return a;
      }
    } // namespace



    GiftiContent
    read_gifti(const std::string &file, const std::string &text)
    {
      const XmlTag root = find_tag(file, text, "GIFTI", 0);
      if (!root.found())
        fail(file, 0, "not a GIfTI file: no <GIFTI> tag");
      GiftiContent       result;
      MeshBuilder        out(file);
      const Array       *points    = nullptr;
      const Array       *triangles = nullptr;
      std::vector<Array> arrays;
      for (XmlTag tag = find_tag(file, text, "DataArray", root.content);
           tag.found();
           tag = find_tag(file,
                          text,
                          "DataArray",
                          element_end(file, text, "DataArray", tag)))
        arrays.push_back(read_array(file, text, tag, arrays.size()));
      const std::string declared = root.attribute("NumberOfDataArrays");
      if (!declared.empty() && declared != std::to_string(arrays.size()))
        fail(file,
             line_of(text, root.begin),
             "NumberOfDataArrays is " + declared + " but the file has "
               + std::to_string(arrays.size()) + " DataArrays");

      for (const Array &a : arrays)
      {
        const auto twice = [&](const Array *seen)
        {
          if (seen)
            fail(file, a.line, "a second " + a.intent + " DataArray");
        };
        if (a.intent == "NIFTI_INTENT_POINTSET")
        {
          twice(points);
          if (a.columns != 3)
            fail(file,
                 a.line,
                 "the NIFTI_INTENT_POINTSET DataArray must have 3 columns "
                 "(Dim1=\"3\")");
          points = &a;
        }
        else if (a.intent == "NIFTI_INTENT_TRIANGLE")
        {
          twice(triangles);
          if (a.columns != 3 || !a.integer)
            fail(file,
                 a.line,
                 "the NIFTI_INTENT_TRIANGLE DataArray must have 3 integer "
                 "columns");
          triangles = &a;
        }
        else
        {
          if (a.columns != 1)
            fail(file,
                 a.line,
                 "DataArray " + std::to_string(&a - arrays.data()) + " ("
                   + a.intent + ") has " + std::to_string(a.columns)
                   + " values per vertex; per-vertex data must have one");
          std::string name = a.name;
          if (name.empty())
          {
            name = a.intent.rfind("NIFTI_INTENT_", 0) == 0
                     ? to_lower(a.intent.substr(13))
                     : to_lower(a.intent);
            name += "_" + std::to_string(result.fields.size());
          }
          result.fields.emplace_back(name, a.values);
        }
      }

      if (points)
        for (std::size_t i = 0; i < points->rows; ++i)
          out.add_vertex(points->values[3 * i],
                         points->values[3 * i + 1],
                         points->values[3 * i + 2],
                         points->line);
      if (triangles)
        for (std::size_t k = 0; k < triangles->rows; ++k)
        {
          out.polygons.start(k, triangles->line);
          for (unsigned int v = 0; v < 3; ++v)
            out.polygons.push(
              static_cast<long long>(triangles->values[3 * k + v]));
        }
      if (points && triangles)
        result.surface = out.finish();
      else if (points || triangles)
        fail(file,
             0,
             std::string("the file has a ")
               + (points ? "NIFTI_INTENT_POINTSET" : "NIFTI_INTENT_TRIANGLE")
               + " DataArray but no "
               + (points ? "NIFTI_INTENT_TRIANGLE" : "NIFTI_INTENT_POINTSET"));
      return result;
    }
  } // namespace surface_readers
} // namespace sulcus
