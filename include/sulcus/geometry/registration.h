#ifndef sulcus_geometry_registration_h
#define sulcus_geometry_registration_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <sulcus/geometry/scene.h>

#include <optional>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class SurfaceDistance;

  /** A similarity transform x ↦ s R x + b. */
  template <int dim>
  struct Placement
  {
    Tensor<2, dim> rotation = unit_symmetric_tensor<dim>();
    double         scale    = 1.;
    Tensor<1, dim> shift;

    Point<dim>
    operator()(const Point<dim> &x) const
    {
      return Point<dim>(scale * (rotation * x) + shift);
    }

    /** The angle of the rotation in degrees. */
    double
    angle() const;

    /** As numbers (a checkpoint record) and back. */
    std::vector<double>
    to_numbers() const;
    static Placement
    from_numbers(const std::vector<double> &numbers);
  };

  /** How well a Placement fits: root mean square closest-point distances. */
  struct FitReport
  {
    double rms_before = 0.;
    double rms_after  = 0.;
    /** Closest-point iterations: 10 from each start, then the best's. */
    unsigned int iterations = 0;
    /** Whether the last iteration no longer lowered the mismatch. */
    bool         converged = false;
    unsigned int n_points  = 0;
  };

  /**
   * The placement that moves @p points onto the surface @p target:
   * iterated closest points, each iteration the least-squares similarity
   * (Umeyama 1991: rotation from the SVD of the cross-covariance, with
   * the reflection excluded) between the points and their closest points
   * on the target, starting from the shift that matches the centroids.
   * With @p scale false the scale stays 1. With a symmetry @p plane the
   * rotation stays the identity and the plane is mapped onto itself (a
   * half brain slides in its plane and is scaled about it).
   */
  template <int dim>
  Placement<dim>
  fit_placement(const std::vector<Point<dim>>      &points,
                const SurfaceDistance<dim>         &target,
                bool                                scale,
                const std::optional<SymmetryPlane> &plane,
                FitReport                          &report,
                unsigned int                        max_iterations = 1000);
} // namespace sulcus

#endif
