#ifndef sulcus_geometry_ellipsoid_manifold_h
#define sulcus_geometry_ellipsoid_manifold_h

#include <deal.II/base/point.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/manifold_lib.h>

namespace sulcus
{
  using namespace dealii;

  /**
   * The surface of the ellipsoid (ellipse in 2D) with the given semi-axes,
   * centred at the origin. New points are made in the scaled space where
   * the ellipsoid is the unit sphere, with deal.II's SphericalManifold, and
   * mapped back, so refined boundary vertices lie on the ellipsoid exactly.
   */
  template <int dim>
  class EllipsoidManifold : public Manifold<dim>
  {
  public:
    explicit EllipsoidManifold(const Tensor<1, dim> &semi_axes);

    std::unique_ptr<Manifold<dim>>
    clone() const override;

    Point<dim>
    get_intermediate_point(const Point<dim> &p1,
                           const Point<dim> &p2,
                           double            w) const override;

    Point<dim>
    get_new_point(const ArrayView<const Point<dim>> &points,
                  const ArrayView<const double>     &weights) const override;

  private:
    Point<dim>
    to_sphere(const Point<dim> &p) const;

    Point<dim>
    from_sphere(const Point<dim> &p) const;

    Tensor<1, dim>         axes;
    SphericalManifold<dim> sphere;
  };
} // namespace sulcus

#endif
