#ifndef sulcus_surface_repair_options_h
#define sulcus_surface_repair_options_h

#include <string>

namespace sulcus
{
  /**
   * What may be repaired in a triangle surface that comes from a file, and
   * how a refusal tells the user to allow it. One set of options serves
   * the surface analysis (TriangleMesh, sulcus-morph's --repair and
   * --min-component) and the mesh import of the simulator (subsection
   * Scene/Mesh), so that both treat a defect the same way.
   */
  struct SurfaceRepairOptions
  {
    /** Drop the smallest faces at non-manifold edges instead of refusing. */
    bool repair_non_manifold = false;
    /** Keep exactly one component, the largest (ties: the first). */
    bool keep_largest_only = false;
    /**
     * Drop connected components with fewer faces than this fraction of the
     * largest component (floating fragments of MRI reconstructions).
     */
    double min_component_fraction = 0.05;
    /** Appended to the refusal of a non-manifold edge. */
    std::string repair_hint = "use --repair to drop the extra faces";
    /** Appended to the refusal of several large components. */
    std::string keep_hint = "keep only the largest";
  };
} // namespace sulcus

#endif
