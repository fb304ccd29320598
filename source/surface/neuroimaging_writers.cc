// Writers of the neuroimaging formats: GIfTI, FreeSurfer surfaces and curv
// files, so that per-vertex results open in freeview, Workbench or nibabel.

#include <sulcus/surface/surface_writer.h>

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace sulcus
{
  namespace
  {
    std::string
    base64(const std::string &bytes)
    {
      static const char *alphabet
        = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      std::string out;
      out.reserve((bytes.size() + 2) / 3 * 4);
      for (std::size_t i = 0; i < bytes.size(); i += 3)
      {
        std::uint32_t word = 0;
        for (std::size_t k = 0; k < 3; ++k)
          word
            = (word << 8)
              | (i + k < bytes.size() ? static_cast<unsigned char>(bytes[i + k])
                                      : 0u);
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        for (std::size_t k = 0; k < 4; ++k)
          out.push_back(k <= n ? alphabet[(word >> (18 - 6 * k)) & 0x3F] : '=');
      }
      return out;
    }

    std::string
    deflate(const std::string &bytes)
    {
      uLongf      size = compressBound(static_cast<uLong>(bytes.size()));
      std::string out(size, '\0');
      if (compress2(reinterpret_cast<Bytef *>(out.data()),
                    &size,
                    reinterpret_cast<const Bytef *>(bytes.data()),
                    static_cast<uLong>(bytes.size()),
                    Z_DEFAULT_COMPRESSION)
          != Z_OK)
        throw std::runtime_error("zlib could not compress a GIfTI array");
      out.resize(size);
      return out;
    }

    /** @p value's bytes appended to @p bytes, big-endian if @p big. */
    template <typename T>
    void
    append(std::string &bytes, const T value, const bool big)
    {
      static const bool little = []()
      {
        const std::uint16_t one = 1;
        char                first;
        std::memcpy(&first, &one, 1);
        return first == 1;
      }();
      char b[sizeof(T)];
      std::memcpy(b, &value, sizeof(T));
      if (little == big)
        std::reverse(b, b + sizeof(T));
      bytes.append(b, sizeof(T));
    }

    void
    write_array(std::ostream      &out,
                const char        *intent,
                const char        *type,
                const std::size_t  rows,
                const std::size_t  columns,
                const std::string &bytes,
                const std::string &name)
    {
      out << "  <DataArray Intent=\"" << intent << "\" DataType=\"" << type
          << "\" ArrayIndexingOrder=\"RowMajorOrder\" Dimensionality=\""
          << (columns > 1 ? 2 : 1) << "\" Dim0=\"" << rows << '"';
      if (columns > 1)
        out << " Dim1=\"" << columns << '"';
      out << " Encoding=\"GZipBase64Binary\" Endian=\"LittleEndian\" "
             "ExternalFileName=\"\" ExternalFileOffset=\"\">\n";
      if (!name.empty())
        out << "   <MetaData><MD><Name><![CDATA[Name]]></Name><Value><![CDATA["
            << name << "]]></Value></MD></MetaData>\n";
      else
        out << "   <MetaData/>\n";
      if (std::string(intent) == "NIFTI_INTENT_POINTSET")
        out << "   <CoordinateSystemTransformMatrix>\n"
               "    <DataSpace><![CDATA[NIFTI_XFORM_UNKNOWN]]></DataSpace>\n"
               "    <TransformedSpace><![CDATA[NIFTI_XFORM_UNKNOWN]]>"
               "</TransformedSpace>\n"
               "    <MatrixData>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</MatrixData>\n"
               "   </CoordinateSystemTransformMatrix>\n";
      out << "   <Data>" << base64(deflate(bytes)) << "</Data>\n"
          << "  </DataArray>\n";
    }
  } // namespace



  void
  write_gifti(std::ostream                                   &out,
              const std::vector<dealii::Point<3>>            &points,
              const std::vector<std::array<unsigned int, 3>> *triangles,
              const PointData                                &data)
  {
    const std::size_t n_arrays = (triangles ? 2 : 0) + data.scalars.size();
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<!DOCTYPE GIFTI SYSTEM "
           "\"http://www.nitrc.org/frs/download.php/115/gifti.dtd\">\n"
        << "<GIFTI Version=\"1.0\" NumberOfDataArrays=\"" << n_arrays
        << "\">\n <MetaData/>\n <LabelTable/>\n";
    std::string bytes;
    if (triangles)
    {
      for (const auto &p : points)
        for (unsigned int c = 0; c < 3; ++c)
          append(bytes, static_cast<float>(p[c]), false);
      write_array(out,
                  "NIFTI_INTENT_POINTSET",
                  "NIFTI_TYPE_FLOAT32",
                  points.size(),
                  3,
                  bytes,
                  "");
      bytes.clear();
      for (const auto &t : *triangles)
        for (const unsigned int v : t)
          append(bytes, static_cast<std::int32_t>(v), false);
      write_array(out,
                  "NIFTI_INTENT_TRIANGLE",
                  "NIFTI_TYPE_INT32",
                  triangles->size(),
                  3,
                  bytes,
                  "");
    }
    for (const auto &[name, values] : data.scalars)
    {
      bytes.clear();
      for (const double x : *values)
        append(bytes, static_cast<float>(x), false);
      write_array(out,
                  "NIFTI_INTENT_SHAPE",
                  "NIFTI_TYPE_FLOAT32",
                  values->size(),
                  1,
                  bytes,
                  name);
    }
    out << "</GIFTI>\n";
  }



  void
  write_freesurfer_surface(
    std::ostream                                   &out,
    const std::vector<dealii::Point<3>>            &points,
    const std::vector<std::array<unsigned int, 3>> &triangles)
  {
    std::string bytes("\xFF\xFF\xFE", 3);
    bytes += "created by sulcus\n\n";
    append(bytes, static_cast<std::int32_t>(points.size()), true);
    append(bytes, static_cast<std::int32_t>(triangles.size()), true);
    for (const auto &p : points)
      for (unsigned int c = 0; c < 3; ++c)
        append(bytes, static_cast<float>(p[c]), true);
    for (const auto &t : triangles)
      for (const unsigned int v : t)
        append(bytes, static_cast<std::int32_t>(v), true);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }



  void
  write_freesurfer_curv(std::ostream              &out,
                        const std::vector<double> &values,
                        const std::size_t          n_faces)
  {
    std::string bytes("\xFF\xFF\xFF", 3);
    append(bytes, static_cast<std::int32_t>(values.size()), true);
    append(bytes, static_cast<std::int32_t>(n_faces), true);
    append(bytes, std::int32_t(1), true);
    for (const double x : values)
      append(bytes, static_cast<float>(x), true);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
} // namespace sulcus
