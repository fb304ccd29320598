#ifndef sulcus_model_terms_contact_geometry_h
#define sulcus_model_terms_contact_geometry_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace sulcus
{
  using namespace dealii;

  /** The geometry of the contact pairs (the contact term and its unit test). */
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

    /**
     * The penalty potential per unit k A of an overlap r = δ − φ, with its
     * stiffness raised from zero over the width @p w centred on φ = δ:
     *
     *   ψ = 0                     for r ≤ −w/2,
     *   ψ = (r + w/2)³ / (6 w)    for −w/2 < r < w/2,
     *   ψ = r² / 2 + w² / 24      for r ≥ w/2,
     *
     * so ψ, ψ' and ψ'' are continuous and the force ψ' = r is the plain
     * quadratic law's once the overlap exceeds w/2. With w = 0 the tangent
     * jumps from 0 to k A where a vertex enters the skin, and Newton's
     * iterates can flip a vertex in and out of it on alternate iterations
     * (the coarse ellipsoid stalled so at t = 0.45). Templated so that
     * Sacado differentiates it twice.
     */
    template <typename T>
    T
    penalty_potential(const T &r, const double w)
    {
      if (w > 0. && r < 0.5 * w)
      {
        const T q = r + 0.5 * w;
        return q * q * q / (6. * w);
      }
      return 0.5 * r * r + w * w / 24.;
    }

    /**
     * The barrier per unit k A at the distance φ, active within @p b of
     * the partner (b a part of the skin; 0: off):
     *
     *   β = −b² (φ/b − 1)² ln(φ/b)   for 0 < φ < b,   0 for φ ≥ b,
     *
     * zero with its first two derivatives at φ = b, so the law stays C²
     * there, and infinite at φ = 0. The penalty alone bounds the force a
     * pressed contact can take (k A δ at φ = 0): in a fold of one cell,
     * walls driven harder than that pass through each other at any step
     * length, whereas the barrier's force grows without bound, so a short
     * enough step always holds them (doc/theory.md, "Contact").
     */
    template <typename T>
    T
    barrier_potential(const T &phi, const double b)
    {
      using std::log;
      if (!(b > 0.) || !(phi < b))
        return T(0.);
      const T x = phi / b;
      return -b * b * (x - 1.) * (x - 1.) * log(x);
    }

    /**
     * d²β/dφ² at @p phi over the penalty's k A (the factor by which the
     * barrier raises the pair's stiffness, minus one), for the bound of
     * the stable step.
     */
    inline double
    barrier_stiffness(const double phi, const double b)
    {
      if (!(b > 0.) || !(phi < b))
        return 0.;
      if (!(phi > 0.))
        return std::numeric_limits<double>::infinity();
      const double x = phi / b;
      return -2. * std::log(x) - 4. * (x - 1.) / x
             + (x - 1.) * (x - 1.) / (x * x);
    }

    /**
     * The contact law per unit k A of a pair at the distance φ with the
     * skin δ: the penalty of the overlap δ − φ (with its onset width
     * @p w) and the barrier within @p b.
     */
    template <typename T>
    T
    contact_potential(const T     &phi,
                      const double delta,
                      const double w,
                      const double b)
    {
      return penalty_potential<T>(delta - phi, w)
             + barrier_potential<T>(phi, b);
    }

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
     * @p feature of the face x[dim..): for the interior the distance from
     * the face's plane, for an edge or a vertex the distance to it. All
     * are unsigned, so that a slave on the back of a face (reached around
     * its edge) is pushed away on its own side and the energy has no jump
     * where a signed distance would leave the skin on the far side. φ is
     * continuous with its first derivative
     * across the borders of the features, so the contact energy built on
     * it is smooth where the nearest feature changes. Templated so that
     * Sacado differentiates it twice.
     */
    template <int dim, typename T>
    T
    feature_distance(const T *x, const Feature &feature)
    {
      using std::abs;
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
        return abs((n[0] * (s[0] - a[0]) + n[1] * (s[1] - a[1])) / norm<2>(n));
      }
      else
      {
        const T *c    = corner(2);
        const T  u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const T  v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const T  n[3] = {u[1] * v[2] - u[2] * v[1],
                         u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
        return abs(
          (n[0] * (s[0] - a[0]) + n[1] * (s[1] - a[1]) + n[2] * (s[2] - a[2]))
          / norm<3>(n));
      }
    }

    /**
     * The closest points of two segments p1–q1 and p2–q2 (3D): each
     * parameter is clamped to 0 or 1 or free (2), and their distance.
     */
    struct SegmentPair
    {
      unsigned int s = 2, t = 2;
      double       distance = 0.;
    };

    inline SegmentPair
    closest_points(const Point<3> &p1,
                   const Point<3> &q1,
                   const Point<3> &p2,
                   const Point<3> &q2)
    {
      const Tensor<1, 3> u = q1 - p1, v = q2 - p2, r = p1 - p2;
      const double       a = u * u, e = v * v, b = u * v, c = u * r, f = v * r;
      const double       denom = a * e - b * b;
      // Parallel segments: any s; take the end s = 0 and clamp t.
      double s = denom > 1e-14 * a * e
                   ? std::clamp((b * f - c * e) / denom, 0., 1.)
                   : 0.;
      double t = (b * s + f) / e;
      if (t < 0.)
      {
        t = 0.;
        s = std::clamp(-c / a, 0., 1.);
      }
      else if (t > 1.)
      {
        t = 1.;
        s = std::clamp((b - c) / a, 0., 1.);
      }
      const auto kind = [](const double l) -> unsigned int
      { return l <= 0. ? 0 : (l >= 1. ? 1 : 2); };
      return {kind(s), kind(t), (r + s * u - t * v).norm()};
    }

    /**
     * The distance of the segments x[0..3)–x[3..6) and x[6..9)–x[9..12)
     * with the closest-point case @p pair, times the mollifier
     * m(|u × v|²) that takes the term to zero as the segments turn
     * parallel (there the closest points are not unique and the vertex
     * terms hold the walls): m(y) = (y/ε)(2 − y/ε) for y < ε = 10⁻³ |u|²
     * |v|², else 1. Both returned, templated for Sacado: the distance is
     * C¹ in the positions where the closest points are unique.
     */
    template <typename T>
    std::pair<T, T>
    segment_distance(const T *x, const SegmentPair &pair)
    {
      T u[3], v[3], r[3];
      for (unsigned int c = 0; c < 3; ++c)
      {
        u[c] = x[3 + c] - x[c];
        v[c] = x[9 + c] - x[6 + c];
        r[c] = x[c] - x[6 + c];
      }
      const auto dot = [](const T *p, const T *q)
      { return T(p[0] * q[0] + p[1] * q[1] + p[2] * q[2]); };
      const T a = dot(u, u), e = dot(v, v), b = dot(u, v), c = dot(u, r),
              f = dot(v, r);
      T s = double(pair.s), t = double(pair.t);
      if (pair.s == 2 && pair.t == 2)
      {
        const T denom = a * e - b * b;
        s             = (b * f - c * e) / denom;
        t             = (a * f - b * c) / denom;
      }
      else if (pair.s == 2)
        s = (b * t - c) / a;
      else if (pair.t == 2)
        t = (b * s + f) / e;
      T w[3], n[3];
      for (unsigned int k = 0; k < 3; ++k)
        w[k] = r[k] + s * u[k] - t * v[k];
      n[0]        = u[1] * v[2] - u[2] * v[1];
      n[1]        = u[2] * v[0] - u[0] * v[2];
      n[2]        = u[0] * v[1] - u[1] * v[0];
      const T eps = 1e-3 * a * e;
      const T y   = dot(n, n);
      T       m   = 1.;
      if (y < eps)
        m = (y / eps) * (2. - y / eps);
      return {norm<3>(w), m};
    }

    /** The range of coordinate @p c over the vertices of @p face. */
    template <int dim>
    std::pair<double, double>
    coordinate_range(const std::array<const Point<dim> *, dim> &face,
                     const unsigned int                         c)
    {
      double lo = (*face[0])[c], hi = lo;
      for (unsigned int k = 1; k < dim; ++k)
      {
        lo = std::min(lo, (*face[k])[c]);
        hi = std::max(hi, (*face[k])[c]);
      }
      return {lo, hi};
    }

    /**
     * Squared distance from @p s to the bounding box of @p face: no larger
     * than that to the face itself, so a cheap screen for terms out of
     * reach.
     */
    template <int dim>
    double
    box_distance_square(const Point<dim>                          &s,
                        const std::array<const Point<dim> *, dim> &face)
    {
      double d2 = 0.;
      for (unsigned int c = 0; c < dim; ++c)
      {
        const auto [lo, hi] = coordinate_range<dim>(face, c);
        const double out    = std::max({lo - s[c], s[c] - hi, 0.});
        d2 += out * out;
      }
      return d2;
    }

    /**
     * Whether the bounding boxes of two faces are disjoint: exact, from
     * comparisons alone, so it spares the exact crossing test (which a
     * coplanar pair, two faces of a flat patch, always sends to exact
     * arithmetic).
     */
    template <int dim>
    bool
    boxes_apart(const std::array<const Point<dim> *, dim> &f,
                const std::array<const Point<dim> *, dim> &g)
    {
      for (unsigned int c = 0; c < dim; ++c)
      {
        const auto [f_lo, f_hi] = coordinate_range<dim>(f, c);
        const auto [g_lo, g_hi] = coordinate_range<dim>(g, c);
        if (f_hi < g_lo || g_hi < f_lo)
          return true;
      }
      return false;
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
