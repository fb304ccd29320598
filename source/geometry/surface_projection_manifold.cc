#include <sulcus/geometry/surface_projection_manifold.h>

namespace sulcus
{
  SurfaceProjectionManifold::SurfaceProjectionManifold(
    std::shared_ptr<const SurfaceDistance<3>> surface)
      : surface(std::move(surface))
  {
  }



  std::unique_ptr<Manifold<3>>
  SurfaceProjectionManifold::clone() const
  {
    return std::make_unique<SurfaceProjectionManifold>(surface);
  }



  Point<3>
  SurfaceProjectionManifold::get_new_point(
    const ArrayView<const Point<3>> &surrounding_points,
    const ArrayView<const double>   &weights) const
  {
    Point<3> average;
    double   spread = 0.;
    for (unsigned int i = 0; i < surrounding_points.size(); ++i)
      average += weights[i] * surrounding_points[i];
    for (unsigned int i = 0; i < surrounding_points.size(); ++i)
      spread = std::max(spread, average.distance(surrounding_points[i]));
    // A smooth surface lies within O(spread^2) of the chord; a closest
    // point much farther away is across a narrow gap (a fissure the coarse
    // mesh bridged), where moving there would invert the cell. Cap the move
    // at a quarter of the parents' spread: as refinement resolves the gap,
    // the cap stops acting and the points land on the surface.
    const Tensor<1, 3> move = surface->closest_point(average) - average;
    const double       cap  = max_move_fraction * spread;
    if (move.norm() > cap)
      return average + (cap / move.norm()) * move;
    return average + move;
  }



  Point<3>
  SurfaceProjectionManifold::project_to_manifold(
    const ArrayView<const Point<3>> &,
    const Point<3> &candidate) const
  {
    return surface->closest_point(candidate);
  }


  constexpr double SurfaceProjectionManifold::max_move_fraction;
} // namespace sulcus
