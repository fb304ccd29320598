#ifndef sulcus_model_terms_contact_geometry_h
#define sulcus_model_terms_contact_geometry_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cmath>
#include <limits>

namespace sulcus
{
  using namespace dealii;

  /** The geometry of the contact pairs (only this file uses it). */
  namespace internal::contact
  {
    /** Unknowns of a pair: the slave vertex, then the face's vertices. */
    template <int dim>
    constexpr unsigned int n_pair_dofs = dim *(dim + 1);

    /**
     * The part of a face nearest to a point: its interior, one of its edges
     * (3D; vertices i, j of the face) or one of its vertices (i).
     */
    struct Feature
    {
      enum Kind
      {
        interior,
        edge,
        vertex
      } kind;
      unsigned int i = 0, j = 0;
    };

    /** |v|, templated for Sacado. */
    template <int dim, typename T>
    T
    norm(const T *v)
    {
      using std::sqrt;
      T sum = v[0] * v[0];
      for (unsigned int c = 1; c < dim; ++c)
        sum += v[c] * v[c];
      return sqrt(sum);
    }

    /**
     * The distance φ of the slave point s = x[0..dim) from the feature
     * @p feature of the face x[dim..): for the interior the signed distance
     * from the face's plane (positive on the side its outward normal points
     * to, negative once s has crossed it), for an edge or a vertex the
     * (unsigned) distance to it. φ is continuous with its first derivative
     * across the borders of the features, so the contact energy built on
     * it is smooth where the nearest feature changes. Templated so that
     * Sacado differentiates it twice.
     */
    template <int dim, typename T>
    T
    feature_distance(const T *x, const Feature &feature)
    {
      const T   *s = x;
      const auto corner
        = [x](const unsigned int k) { return x + (k + 1) * dim; };
      T r[dim];
      if (feature.kind == Feature::vertex)
      {
        for (unsigned int c = 0; c < dim; ++c)
          r[c] = s[c] - corner(feature.i)[c];
        return norm<dim>(r);
      }
      if (feature.kind == Feature::edge)
      {
        const T *a = corner(feature.i), *b = corner(feature.j);
        T        t[dim], w[dim];
        T        tt = 0., wt = 0.;
        for (unsigned int c = 0; c < dim; ++c)
        {
          t[c] = b[c] - a[c];
          w[c] = s[c] - a[c];
          tt += t[c] * t[c];
          wt += w[c] * t[c];
        }
        const T l = wt / tt;
        for (unsigned int c = 0; c < dim; ++c)
          r[c] = w[c] - l * t[c];
        return norm<dim>(r);
      }
      const T *a = corner(0), *b = corner(1);
      if constexpr (dim == 2)
      {
        const T n[2] = {b[1] - a[1], a[0] - b[0]};
        return (n[0] * (s[0] - a[0]) + n[1] * (s[1] - a[1])) / norm<2>(n);
      }
      else
      {
        const T *c    = corner(2);
        const T  u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const T  v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const T  n[3] = {u[1] * v[2] - u[2] * v[1],
                         u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
        return (n[0] * (s[0] - a[0]) + n[1] * (s[1] - a[1])
                + n[2] * (s[2] - a[2]))
               / norm<3>(n);
      }
    }

    /** Parameter of the projection of @p s onto the line through a, b. */
    template <int dim>
    double
    projection(const Point<dim> &s, const Point<dim> &a, const Point<dim> &b)
    {
      const Tensor<1, dim> t = b - a;
      return ((s - a) * t) / t.norm_square();
    }

    /** The feature of the face @p face nearest to @p s. */
    template <int dim>
    Feature
    nearest_feature(const Point<dim>                          &s,
                    const std::array<const Point<dim> *, dim> &face)
    {
      if constexpr (dim == 2)
      {
        const double l = projection(s, *face[0], *face[1]);
        if (l <= 0.)
          return {Feature::vertex, 0, 0};
        if (l >= 1.)
          return {Feature::vertex, 1, 0};
        return {Feature::interior, 0, 0};
      }
      else
      {
        const Tensor<1, 3> u = *face[1] - *face[0], v = *face[2] - *face[0],
                           w = s - *face[0];
        const double uu = u * u, uv = u * v, vv = v * v, wu = w * u, wv = w * v;
        const double det = uu * vv - uv * uv;
        const double b1  = (vv * wu - uv * wv) / det;
        const double b2  = (uu * wv - uv * wu) / det;
        if (b1 >= 0. && b2 >= 0. && b1 + b2 <= 1.)
          return {Feature::interior, 0, 0};
        // Outside: the nearest point lies on the border, on the edge (or
        // the end of it) nearest to s.
        Feature best{Feature::vertex, 0, 0};
        double  best_distance = std::numeric_limits<double>::max();
        for (unsigned int e = 0; e < 3; ++e)
        {
          const unsigned int i = e, j = (e + 1) % 3;
          const double       l = projection(s, *face[i], *face[j]);
          Feature            f{Feature::edge, i, j};
          Point<3>           p = *face[i] + l * (*face[j] - *face[i]);
          if (l <= 0.)
            f = {Feature::vertex, i, 0}, p = *face[i];
          else if (l >= 1.)
            f = {Feature::vertex, j, 0}, p = *face[j];
          if (s.distance(p) < best_distance)
          {
            best_distance = s.distance(p);
            best          = f;
          }
        }
        return best;
      }
    }

    /** The unknowns of a pair as doubles: the slave, then the face. */
    template <int dim>
    std::array<double, n_pair_dofs<dim>>
    pair_coordinates(const Point<dim>                          &s,
                     const std::array<const Point<dim> *, dim> &face)
    {
      std::array<double, n_pair_dofs<dim>> x;
      for (unsigned int c = 0; c < dim; ++c)
      {
        x[c] = s[c];
        for (unsigned int k = 0; k < dim; ++k)
          x[(k + 1) * dim + c] = (*face[k])[c];
      }
      return x;
    }
  } // namespace internal::contact
} // namespace sulcus

#endif
