#include <sulcus/geometry/ellipsoid_manifold.h>

#include <vector>

namespace sulcus
{
  template <int dim>
  EllipsoidManifold<dim>::EllipsoidManifold(const Tensor<1, dim> &semi_axes)
      : axes(semi_axes)
      , sphere(Point<dim>())
  {
  }



  template <int dim>
  std::unique_ptr<Manifold<dim>>
  EllipsoidManifold<dim>::clone() const
  {
    return std::make_unique<EllipsoidManifold<dim>>(axes);
  }



  template <int dim>
  Point<dim>
  EllipsoidManifold<dim>::to_sphere(const Point<dim> &p) const
  {
    Point<dim> q;
    for (unsigned int d = 0; d < dim; ++d)
      q[d] = p[d] / axes[d];
    return q;
  }



  template <int dim>
  Point<dim>
  EllipsoidManifold<dim>::from_sphere(const Point<dim> &p) const
  {
    Point<dim> q;
    for (unsigned int d = 0; d < dim; ++d)
      q[d] = p[d] * axes[d];
    return q;
  }



  template <int dim>
  Point<dim>
  EllipsoidManifold<dim>::get_intermediate_point(const Point<dim> &p1,
                                                 const Point<dim> &p2,
                                                 const double      w) const
  {
    return from_sphere(
      sphere.get_intermediate_point(to_sphere(p1), to_sphere(p2), w));
  }



  template <int dim>
  Point<dim>
  EllipsoidManifold<dim>::get_new_point(
    const ArrayView<const Point<dim>> &points,
    const ArrayView<const double>     &weights) const
  {
    std::vector<Point<dim>> scaled(points.size());
    for (unsigned int i = 0; i < points.size(); ++i)
      scaled[i] = to_sphere(points[i]);
    return from_sphere(sphere.get_new_point(make_array_view(scaled), weights));
  }



  template class EllipsoidManifold<2>;
  template class EllipsoidManifold<3>;
} // namespace sulcus
