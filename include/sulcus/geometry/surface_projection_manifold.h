#ifndef sulcus_geometry_surface_projection_manifold_h
#define sulcus_geometry_surface_projection_manifold_h

#include <deal.II/grid/manifold.h>

#include <sulcus/geometry/surface_distance.h>

#include <memory>

namespace sulcus
{
  /**
   * The boundary of an imported brain: new points on boundary faces and
   * edges (refinement, higher-order mappings) are the weighted average of
   * their parents, moved to the closest point of the input surface's
   * triangles. So refinement converges to the input surface instead of
   * keeping the facets of the coarse mesh. Where the closest point is far
   * compared with the parents' spacing (across a fissure that the coarse
   * mesh bridged), the move is capped so that no cell inverts. The surface is shared between
   * copies (deal.II clones manifolds freely).
   */
  class SurfaceProjectionManifold : public Manifold<3>
  {
  public:
    explicit SurfaceProjectionManifold(
      std::shared_ptr<const SurfaceDistance<3>> surface);

    std::unique_ptr<Manifold<3>>
    clone() const override;

    Point<3>
    get_new_point(const ArrayView<const Point<3>> &surrounding_points,
                  const ArrayView<const double>   &weights) const override;

    Point<3>
    project_to_manifold(const ArrayView<const Point<3>> &surrounding_points,
                        const Point<3> &candidate) const override;

    /** Largest move onto the surface, relative to the parents' spread. */
    static constexpr double max_move_fraction = 0.1;

  private:
    std::shared_ptr<const SurfaceDistance<3>> surface;
  };
} // namespace sulcus

#endif
