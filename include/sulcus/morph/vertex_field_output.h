#ifndef sulcus_morph_vertex_field_output_h
#define sulcus_morph_vertex_field_output_h

#include <deal.II/base/tensor.h>

#include <sulcus/morph/surface_statistics.h>
#include <sulcus/surface/surface_writer.h>
#include <sulcus/surface/triangle_mesh.h>

#include <string>
#include <vector>

namespace sulcus
{
  /** Per-vertex data to write with a surface (vectors only in VTU). */
  using VertexFields = PointData;

  /**
   * Writes @p mesh with @p fields, the format chosen by the extension:
   * .vtu (ParaView, point data), .ply (ASCII, scalars as float vertex
   * properties), .csv (one row per vertex, columns x, y, z and the
   * scalars, in the input file's vertex order), .off (geometry only),
   * .gii (GIfTI: .surf.gii the surface, .shape.gii and .func.gii the
   * scalars, any other .gii both), .curv (FreeSurfer: one curv file
   * STEM.FIELD.curv per scalar) or a FreeSurfer surface name (.pial,
   * .white, .inflated, .sphere, .orig, .smoothwm; geometry only). Throws
   * InputError naming the file if it cannot be written.
   */
  void
  write_vertex_fields(const TriangleMesh &mesh,
                      const VertexFields &fields,
                      const std::string  &filename);

  /** bin_lo,bin_hi,count,probability, one row per bin. */
  void
  write_histogram_csv(const Histogram &histogram, const std::string &filename);

  /**
   * Plots histograms (probability per bin) with gnuplot into a PNG.
   * Returns false, writing nothing, if gnuplot is not installed or fails.
   */
  bool
  plot_histograms_png(
    const std::vector<std::pair<std::string, Histogram>> &curves,
    const std::string                                    &x_label,
    const std::string                                    &title,
    const std::string                                    &filename);
} // namespace sulcus

#endif
