#include <sulcus/base/input_error.h>
#include <sulcus/morph/vertex_field_output.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>

namespace sulcus
{
  namespace
  {
    std::string
    extension(const std::string &filename)
    {
      const auto dot = filename.rfind('.');
      return dot == std::string::npos ? "" : filename.substr(dot);
    }

    std::string
    without_quotes(std::string text)
    {
      std::replace(text.begin(), text.end(), '\'', '"');
      return text;
    }

    std::ofstream
    open_for_writing(const std::string &filename)
    {
      std::ofstream out(filename);
      if (!out)
        throw InputError(filename, 0, "cannot write this file");
      out << std::setprecision(9);
      return out;
    }

    void
    write_vtu(const TriangleMesh &mesh,
              const VertexFields &fields,
              std::ostream       &out)
    {
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << mesh.n_vertices()
          << "\" NumberOfCells=\"" << mesh.n_faces() << "\">\n"
          << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n";
      for (const auto &p : mesh.vertices())
        out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      out << "</DataArray></Points>\n<Cells>\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" "
             "format=\"ascii\">\n";
      for (const auto &t : mesh.triangles())
        out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">\n";
      for (unsigned int f = 1; f <= mesh.n_faces(); ++f)
        out << 3 * f << '\n';
      out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n";
      for (unsigned int f = 0; f < mesh.n_faces(); ++f)
        out << "5\n";
      out << "</DataArray>\n</Cells>\n<PointData>\n";
      for (const auto &[name, values] : fields.scalars)
      {
        out << "<DataArray type=\"Float64\" Name=\"" << name
            << "\" format=\"ascii\">\n";
        for (const double x : *values)
          out << x << '\n';
        out << "</DataArray>\n";
      }
      for (const auto &[name, values] : fields.vectors)
      {
        out << "<DataArray type=\"Float64\" Name=\"" << name
            << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (const auto &x : *values)
          out << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
        out << "</DataArray>\n";
      }
      out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    }

    void
    write_ply(const TriangleMesh &mesh,
              const VertexFields &fields,
              std::ostream       &out)
    {
      out << "ply\nformat ascii 1.0\ncomment written by sulcus-morph\n"
          << "element vertex " << mesh.n_vertices()
          << "\nproperty double x\nproperty double y\nproperty double z\n";
      for (const auto &f : fields.scalars)
        out << "property double " << f.first << '\n';
      out << "element face " << mesh.n_faces()
          << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const auto &p = mesh.vertex(v);
        out << p[0] << ' ' << p[1] << ' ' << p[2];
        for (const auto &f : fields.scalars)
          out << ' ' << (*f.second)[v];
        out << '\n';
      }
      for (const auto &t : mesh.triangles())
        out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }

    void
    write_off(const TriangleMesh &mesh, std::ostream &out)
    {
      out << "OFF\n" << mesh.n_vertices() << ' ' << mesh.n_faces() << " 0\n";
      for (const auto &p : mesh.vertices())
        out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      for (const auto &t : mesh.triangles())
        out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }

    void
    write_csv(const TriangleMesh &mesh,
              const VertexFields &fields,
              std::ostream       &out)
    {
      out << "x,y,z";
      for (const auto &f : fields.scalars)
        out << ',' << f.first;
      out << '\n';
      // Vertices were renumbered in input order, so this is the file's
      // order with dropped vertices left out.
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const auto &p = mesh.vertex(v);
        out << p[0] << ',' << p[1] << ',' << p[2];
        for (const auto &f : fields.scalars)
          out << ',' << (*f.second)[v];
        out << '\n';
      }
    }
  } // namespace



  void
  write_vertex_fields(const TriangleMesh &mesh,
                      const VertexFields &fields,
                      const std::string  &filename)
  {
    const std::string ext = extension(filename);
    if (ext != ".vtu" && ext != ".ply" && ext != ".csv" && ext != ".off")
      throw InputError(filename,
                       0,
                       "unknown output format '" + ext
                         + "' (known: .vtu .ply .csv .off)");
    std::ofstream out = open_for_writing(filename);
    if (ext == ".vtu")
      write_vtu(mesh, fields, out);
    else if (ext == ".ply")
      write_ply(mesh, fields, out);
    else if (ext == ".off")
      write_off(mesh, out); // geometry only
    else
      write_csv(mesh, fields, out);
  }



  void
  write_histogram_csv(const Histogram &h, const std::string &filename)
  {
    std::ofstream out = open_for_writing(filename);
    out << "bin_lo,bin_hi,count,probability\n";
    for (unsigned int i = 0; i < h.count.size(); ++i)
      out << h.bin_lo(i) << ',' << h.bin_hi(i) << ',' << h.count[i] << ','
          << h.probability[i] << '\n';
  }



  bool
  plot_histograms_png(
    const std::vector<std::pair<std::string, Histogram>> &curves,
    const std::string                                    &x_label,
    const std::string                                    &title,
    const std::string                                    &filename)
  {
    // The names go into a gnuplot script and a shell command line inside
    // single quotes.
    if (filename.find('\'') != std::string::npos)
      throw InputError(filename,
                       0,
                       "a PNG file name must not contain a single quote");
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
      return false;
    const std::string data = filename + ".dat", script = filename + ".gp";
    {
      std::ofstream out = open_for_writing(data);
      for (const auto &[name, h] : curves)
      {
        for (unsigned int i = 0; i < h.count.size(); ++i)
          out << 0.5 * (h.bin_lo(i) + h.bin_hi(i)) << ' ' << h.probability[i]
              << '\n';
        out << "\n\n";
      }
    }
    {
      std::ofstream out = open_for_writing(script);
      out << "set terminal png size 900,600\nset output '" << filename
          << "'\nset title '" << without_quotes(title)
          << "' noenhanced\nset xlabel '" << x_label
          << "' noenhanced\nset ylabel 'probability'\n"
          << "set key top left noenhanced\nset grid\nplot ";
      for (unsigned int c = 0; c < curves.size(); ++c)
        out << (c ? ", " : "") << "'" << data << "' index " << c
            << " with steps lw 2 title '" << curves[c].first << "'";
      out << '\n';
    }
    const bool ok
      = std::system(("gnuplot '" + script + "' 2> /dev/null").c_str()) == 0;
    std::remove(data.c_str());
    std::remove(script.c_str());
    return ok;
  }
} // namespace sulcus
