#ifndef sulcus_morph_disk_topology_h
#define sulcus_morph_disk_topology_h

#include <sulcus/surface/surface_mesh.h>
#include <sulcus/surface/triangle_mesh.h>

#include <string>
#include <vector>

namespace sulcus
{
  /** What make_disk() changed, for the user and the --json summaries. */
  struct DiskRepairReport
  {
    unsigned int handles_cut              = 0;
    unsigned int holes_filled             = 0;
    unsigned int faces_removed_at_handles = 0;
    int          genus_before             = 0;
    unsigned int boundary_loops_before    = 0;

    std::vector<std::string>
    notes() const;
  };

  /**
   * The boundary loops of @p mesh, each as vertices in the order of the
   * boundary edges' orientation, longest first.
   */
  std::vector<std::vector<unsigned int>>
  ordered_boundary_loops(const TriangleMesh &mesh);

  /**
   * Makes the largest component of @p surface a topological disk (one
   * boundary loop, genus 0), the precondition of disk maps: every boundary
   * loop but the longest is filled with a fan about its centroid, and each
   * handle is removed by deleting the faces around its shortest
   * non-separating cycle (found by the tree-cotree construction of Erickson
   * and Whittlesey 2005 from several roots) and filling the two holes this
   * leaves. Throws InputError if the result is still not a disk after
   * @p max_handles handle cuts, or if the surface has no boundary at all
   * (a closed surface must be cut first, e.g. by the hemisphere tool).
   */
  SurfaceMesh
  make_disk(const TriangleMesh &mesh,
            DiskRepairReport   &report,
            unsigned int        max_handles = 50);

  /**
   * The part of @p surface on one side of the plane x_axis = @p position
   * (@p keep_lower: the side of smaller coordinates), with the triangles
   * that cross the plane split exactly along it.
   */
  SurfaceMesh
  cut_by_plane(const SurfaceMesh &surface,
               unsigned int       axis,
               double             position,
               bool               keep_lower);

  /**
   * The mid-sagittal plane along @p axis: the position in the middle 40% of
   * the extent where the section through the surface is shortest (the
   * interhemispheric fissure), found on a grid of 81 positions.
   */
  double
  fit_mid_plane(const TriangleMesh &mesh, unsigned int axis);
} // namespace sulcus

#endif
