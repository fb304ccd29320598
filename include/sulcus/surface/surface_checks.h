#ifndef sulcus_surface_surface_checks_h
#define sulcus_surface_surface_checks_h

#include <deal.II/base/point.h>

#include <sulcus/surface/repair_options.h>
#include <sulcus/surface/surface_mesh.h>

#include <array>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * A closed, manifold, outward-oriented, self-intersection free surface of
   * one component: what a volume mesher can fill.
   */
  struct ClosedSurface
  {
    std::vector<dealii::Point<3>>            vertices;
    std::vector<std::array<unsigned int, 3>> triangles;
    int                                      genus = 0;
    /** What was found and changed, one line each. */
    std::vector<std::string> report;
  };

  /**
   * Merge vertices with exactly equal coordinates (files that store a
   * vertex per face corner), renumbering the triangles. Returns the number
   * of vertices merged away.
   */
  unsigned int
  weld_coincident_vertices(SurfaceMesh &surface);

  /**
   * Check and repair @p surface read from @p file for volume meshing:
   * coincident vertices merged, degenerate and duplicate faces dropped,
   * non-manifold edges refused or repaired, floating fragments dropped,
   * several large components refused (or the largest kept), consistent
   * outward orientation, closedness, genus, and self-intersections (pairs
   * of triangles that cross, refused with the first pair). Refusals are
   * InputErrors naming the file and the faces or vertices (numbers of the
   * file, 0-based as in the file's own lists).
   */
  ClosedSurface
  check_closed_surface(const SurfaceMesh         &surface,
                       const std::string         &file,
                       const SurfaceRepairOptions &options);
} // namespace sulcus

#endif
