#include <sulcus/base/input_error.h>
#include <sulcus/base/text_buffer.h>
#include <sulcus/morph/vertex_field_output.h>
#include <sulcus/surface/surface_writer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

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
      std::ofstream out(filename, std::ios::binary);
      if (!out)
        throw InputError(filename, 0, "cannot write this file");
      out << std::setprecision(9);
      return out;
    }

    void
    write_off(const TriangleMesh &mesh, std::ostream &out)
    {
      TextBuffer text(out);
      text << "OFF\n" << mesh.n_vertices() << ' ' << mesh.n_faces() << " 0\n";
      for (const auto &p : mesh.vertices())
        text << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      for (const auto &t : mesh.triangles())
        text << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }

    void
    write_csv(const TriangleMesh &mesh,
              const VertexFields &fields,
              std::ostream       &out)
    {
      TextBuffer text(out);
      text << "x,y,z";
      for (const auto &f : fields.scalars)
        text << ',' << f.first;
      text << '\n';
      // Vertices were renumbered in input order, so this is the file's
      // order with dropped vertices left out.
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const auto &p = mesh.vertex(v);
        text << p[0] << ',' << p[1] << ',' << p[2];
        for (const auto &f : fields.scalars)
          text << ',' << (*f.second)[v];
        text << '\n';
      }
    }
  } // namespace



  void
  write_vertex_fields(const TriangleMesh &mesh,
                      const VertexFields &fields,
                      const std::string  &filename)
  {
    const std::string ext       = extension(filename);
    const auto        ends_with = [&](const std::string &tail)
    {
      return filename.size() >= tail.size()
             && filename.compare(filename.size() - tail.size(),
                                 tail.size(),
                                 tail)
                  == 0;
    };
    static const std::string freesurfer[]
      = {".pial", ".white", ".inflated", ".sphere", ".orig", ".smoothwm"};
    const bool is_freesurfer
      = std::find(std::begin(freesurfer), std::end(freesurfer), ext)
        != std::end(freesurfer);
    if (ext != ".vtu" && ext != ".ply" && ext != ".csv" && ext != ".off"
        && ext != ".gii" && ext != ".curv" && !is_freesurfer)
      throw InputError(filename,
                       0,
                       "unknown output format '" + ext
                         + "' (known: .vtu .ply .csv .off .gii .curv, and "
                           "FreeSurfer surfaces .pial .white .inflated "
                           ".sphere .orig .smoothwm)");
    if (ext == ".curv")
    {
      // One curv file per field: STEM.FIELD.curv.
      const std::string stem = filename.substr(0, filename.size() - 5);
      for (const auto &[name, values] : fields.scalars)
      {
        std::ofstream out = open_for_writing(stem + "." + name + ".curv");
        write_freesurfer_curv(out, *values, mesh.n_faces());
      }
      return;
    }
    std::ofstream out = open_for_writing(filename);
    if (ext == ".vtu")
    {
      std::vector<unsigned int> connectivity;
      connectivity.reserve(3 * mesh.n_faces());
      for (const auto &t : mesh.triangles())
        connectivity.insert(connectivity.end(), t.begin(), t.end());
      write_vtu(out, mesh.vertices(), connectivity, 3, 5, fields);
    }
    else if (ext == ".ply")
      write_ply(out,
                mesh.vertices(),
                mesh.triangles(),
                "written by sulcus-morph",
                fields);
    else if (ext == ".off")
      write_off(mesh, out); // geometry only
    else if (ext == ".gii")
    {
      // Workbench's conventions: .surf.gii the surface only, .shape.gii
      // and .func.gii the data only; any other .gii both.
      const bool data_only = ends_with(".shape.gii") || ends_with(".func.gii");
      write_gifti(out,
                  mesh.vertices(),
                  data_only ? nullptr : &mesh.triangles(),
                  ends_with(".surf.gii") ? VertexFields() : fields);
    }
    else if (is_freesurfer)
      write_freesurfer_surface(out, mesh.vertices(), mesh.triangles());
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
    std::ostringstream data;
    data << std::setprecision(9);
    for (const auto &[name, h] : curves)
    {
      for (unsigned int i = 0; i < h.count.size(); ++i)
        data << 0.5 * (h.bin_lo(i) + h.bin_hi(i)) << ' ' << h.probability[i]
             << '\n';
      data << "\n\n";
    }
    return run_gnuplot(filename,
                       data.str(),
                       [&](const std::string &file)
                       {
                         std::ostringstream out;
                         out << "set terminal png size 900,600\nset output '"
                             << filename << "'\nset title '"
                             << without_quotes(title)
                             << "' noenhanced\nset xlabel '" << x_label
                             << "' noenhanced\nset ylabel 'probability'\n"
                             << "set key top left noenhanced\nset grid\nplot ";
                         for (unsigned int c = 0; c < curves.size(); ++c)
                           out << (c ? ", " : "") << "'" << file << "' index "
                               << c << " with steps lw 2 title '"
                               << curves[c].first << "'";
                         out << '\n';
                         return out.str();
                       });
  }
} // namespace sulcus
