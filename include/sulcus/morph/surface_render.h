#ifndef sulcus_morph_surface_render_h
#define sulcus_morph_surface_render_h

#include <sulcus/surface/triangle_mesh.h>

#include <string>
#include <vector>

namespace sulcus
{
  /**
   * A picture of a surface coloured by a per-vertex field, rendered here
   * without any graphics library: orthographic projection along a chosen
   * axis, a z-buffer, colours interpolated across each triangle on a
   * diverging blue-white-red map over [lo, hi], Lambert shading with a
   * head light, written as an 8-bit RGB PNG through zlib. Deterministic,
   * so pictures can be compared between runs.
   */
  struct RenderOptions
  {
    /** View direction: "x", "-x", "y", "-y", "z" or "-z" (looking along). */
    std::string  view   = "-x";
    unsigned int width  = 900;
    unsigned int height = 700;
    double       lo = -1, hi = 1;
    /** Curves drawn on top in black, e.g. landmarks on a disk map. */
    std::vector<std::vector<dealii::Point<3>>> polylines;
  };

  void
  render_surface_png(const TriangleMesh        &mesh,
                     const std::vector<double> &field,
                     const RenderOptions       &options,
                     const std::string         &filename);
} // namespace sulcus

#endif
