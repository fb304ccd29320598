#ifndef sulcus_geometry_cortex_layers_h
#define sulcus_geometry_cortex_layers_h

#include <deal.II/base/point.h>
#include <deal.II/grid/tria_description.h>

#include <sulcus/geometry/surface_distance.h>

#include <optional>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Layers of hexahedra through the cortex (parameter subsection
   * Scene/Mesh/Cortex layers). The folds live in a layer of thickness
   * h(t) under the surface and their wavelength is a few h; isotropic cells
   * resolve h only if they are that small in all three directions, layers
   * resolve it with cells that are thin across the cortex and as wide as
   * the folds need along it.
   */
  struct CortexLayerParameters
  {
    bool enabled = false;
    /** Number of cells through the layered region. */
    unsigned int n_layers = 4;
    /** Thickness of the layered region (where there is room for it). */
    double depth = 0.075;
    /**
     * Thickness of each layer over that of the layer outside it: 1 gives
     * equal layers, more than 1 layers that are thinnest at the surface,
     * where the cortex is at the end of the run.
     */
    double grading = 1.;

    /**
     * The depths of the N + 1 layer interfaces below the surface, from 0
     * (the surface) to depth (the inner end of the layers).
     */
    std::vector<double>
    interface_depths() const;
  };

  /** The sliding plane of a half brain, whose vertices stay on it. */
  struct LayerPlane
  {
    unsigned int axis     = 0;
    double       position = 0.;
  };

  /** What insert_cortex_layers() did, for the import report. */
  struct CortexLayerReport
  {
    unsigned int n_surface_vertices = 0;
    /** Surface vertices whose layer depth is less than the one asked. */
    unsigned int n_reduced = 0;
    /** Smallest and median layer depth, as fractions of the one asked. */
    double   smallest_fraction = 1.;
    double   median_fraction   = 1.;
    Point<3> smallest_at;
    /** Moves of surface vertices that unfolded surface quadrilaterals. */
    unsigned int n_unfolded = 0;
    /** Rounds of reduction where the shrink would have sheared cells. */
    unsigned int rounds        = 0;
    unsigned int n_layer_cells = 0;
    unsigned int n_inner_cells = 0;
    /** Width over thickness of the outermost layer's cells. */
    double min_aspect = 0., median_aspect = 0., max_aspect = 0.;
    /** Smallest scaled Jacobians of the layer and of the inner cells. */
    double worst_layer_jacobian = 0.;
    double worst_inner_jacobian = 0.;
    /** The summed volume of the layer cells. */
    double layer_volume = 0.;
    /** The body's inradius as estimated from its vertices. */
    double inradius = 0.;

    /** The report as lines for the import report. */
    std::vector<std::string>
    lines(const CortexLayerParameters &prm) const;
  };

  /**
   * Insert cortex layers into a hexahedral mesh whose boundary lies on
   * @p surface: the mesh is shrunk away from its boundary by the layer
   * depth and the gap is filled by extruding every boundary quadrilateral
   * into N hexahedra. The inner mesh keeps its cells, so it conforms with
   * the layers by construction.
   *
   * Surface quadrilaterals with a folded corner (where a gap of the
   * surface is narrower than the cells) are first unfolded by moving their
   * vertices along the surface. The shrink then moves each boundary vertex
   * inwards along its smoothed normal by its local depth d_v, and every
   * inner vertex at distance s from the surface by the depth and normal
   * interpolated at its closest surface point, times the fade
   * 1 - 3 r^2 + 2 r^3 of r = s / R, R the room there: the cells next to
   * the surface move rigidly, the compression (at most 1.5 d / R) is
   * spread over the band under it, and nothing deeper than R moves, so
   * the two walls of a thin gyrus never meet. The room R_v is how deep a
   * probe along the inward normal stays at least 0.8 of its depth from
   * the rest of the surface (up to four layer depths); it changes by at
   * most half the distance along the surface. The local depth is the
   * asked one unless
   *  - there is not twice as much room: d_v = R_v / 2;
   *  - it changes faster along the surface than a quarter of the distance
   *    (d_v <= d_w + |x_v - x_w| / 4 over surface edges, so that the
   *    layers do not step);
   *  - the shrink would halve a cell's scaled Jacobian (or turn a layer
   *    face over): the depths within three edges of that cell are reduced
   *    by 0.7 and the shrink repeated (at most 12 rounds); layer cells twisted
   *    by their normals take the normal that sees their corners best.
   * Boundary faces on @p plane (the cut face of a half brain) are not
   * extruded, and their vertices move only within the plane.
   *
   * Layer cells get material id MaterialId::cortex_layers, the inner ones
   * MaterialId::interior. An InputError names Scene/Mesh/Cortex layers
   * entries when the layers do not fit (depth more than half the inradius)
   * or when the shrink leaves an inverted cell.
   */
  CortexLayerReport
  insert_cortex_layers(std::vector<Point<3>>           &vertices,
                       std::vector<CellData<3>>        &cells,
                       const SurfaceDistance<3>        &surface,
                       const CortexLayerParameters     &prm,
                       const std::optional<LayerPlane> &plane);
} // namespace sulcus

#endif
