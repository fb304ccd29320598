#include <sulcus/base/text_buffer.h>
#include <sulcus/surface/surface_writer.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace sulcus
{
  void
  write_vtu(std::ostream                        &out,
            const std::vector<dealii::Point<3>> &points,
            const std::vector<unsigned int>     &connectivity,
            const unsigned int                   nodes_per_cell,
            const unsigned int                   cell_type,
            const PointData                     &data)
  {
    TextBuffer        text(out);
    const std::size_t n_cells = connectivity.size() / nodes_per_cell;
    text << "<?xml version=\"1.0\"?>\n"
         << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
            "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
         << "<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
         << n_cells << "\">\n"
         << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
            "format=\"ascii\">\n";
    for (const auto &p : points)
      text << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    text << "</DataArray></Points>\n<Cells>\n"
         << "<DataArray type=\"Int64\" Name=\"connectivity\" "
            "format=\"ascii\">\n";
    for (std::size_t i = 0; i < connectivity.size(); ++i)
      text << connectivity[i] << ((i + 1) % nodes_per_cell ? ' ' : '\n');
    text << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
            "format=\"ascii\">\n";
    for (std::size_t c = 1; c <= n_cells; ++c)
      text << nodes_per_cell * c << '\n';
    text << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
            "format=\"ascii\">\n";
    for (std::size_t c = 0; c < n_cells; ++c)
      text << cell_type << '\n';
    text << "</DataArray>\n</Cells>\n<PointData>\n";
    for (const auto &[name, values] : data.scalars)
    {
      text << "<DataArray type=\"Float64\" Name=\"" << name
           << "\" format=\"ascii\">\n";
      for (const double x : *values)
        text << x << '\n';
      text << "</DataArray>\n";
    }
    for (const auto &[name, values] : data.vectors)
    {
      text << "<DataArray type=\"Float64\" Name=\"" << name
           << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto &x : *values)
        text << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
      text << "</DataArray>\n";
    }
    text << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  }



  void
  write_ply(std::ostream                                   &out,
            const std::vector<dealii::Point<3>>            &points,
            const std::vector<std::array<unsigned int, 3>> &triangles,
            const std::string                              &comment,
            const PointData                                &data)
  {
    TextBuffer text(out);
    text << "ply\nformat ascii 1.0\ncomment " << comment << "\nelement vertex "
         << points.size()
         << "\nproperty double x\nproperty double y\nproperty double z\n";
    for (const auto &f : data.scalars)
      text << "property double " << f.first << '\n';
    text << "element face " << triangles.size()
         << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t v = 0; v < points.size(); ++v)
    {
      text << points[v][0] << ' ' << points[v][1] << ' ' << points[v][2];
      for (const auto &f : data.scalars)
        text << ' ' << (*f.second)[v];
      text << '\n';
    }
    for (const auto &t : triangles)
      text << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }



  bool
  run_gnuplot(const std::string                                     &stem,
              const std::string                                     &data,
              const std::function<std::string(const std::string &)> &script)
  {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
      return false;
    const std::string data_file = stem + ".dat", script_file = stem + ".gp";
    std::ofstream(data_file) << data;
    std::ofstream(script_file) << script(data_file);
    const bool ok
      = std::system(("gnuplot '" + script_file + "' 2> /dev/null").c_str())
        == 0;
    std::remove(data_file.c_str());
    std::remove(script_file.c_str());
    return ok;
  }
} // namespace sulcus
