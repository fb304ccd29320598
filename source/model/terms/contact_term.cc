#include <deal.II/base/mpi.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/model/contact_surface.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/model/term.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/physics/growth_law.h>
#include <sulcus/surface/triangle_intersections.h>

#include <Sacado.hpp>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace sulcus
{
  /** The geometry of the contact pairs (only this file uses it). */
  namespace internal::contact
  {
    namespace bg  = boost::geometry;
    namespace bgi = boost::geometry::index;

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
  using namespace internal::contact;



  /**
   * Self-contact of the outer surface, and contact with the symmetry plane
   * of a half brain, by a penalty on the gap (doc/theory.md, "Contact").
   * Every outer vertex s is a slave. Against a face f of the surface that
   * does not contain s, φ is its distance to
   * the nearest part of f: the signed distance n_f · (x_s − x_f) from the
   * plane of f (n_f the outward normal) where its projection falls inside
   * f, else the distance to the nearest edge or vertex of f (continuous
   * with its derivative across those borders). The energy
   *
   *   E = Σ w ½ k A_s ⟨δ_s − φ⟩²,   k = κ K / a_s,   δ_s = skin · a_s,
   *
   * sums over the faces near s and the edges and vertices they share,
   * with the weights w = ±1 of inclusion–exclusion (see pushes()), so
   * that it is C¹ and counts a wall once: the walls of a sulcus repel
   * each other before they touch, as in the explicit codes of the paper's
   * simulations. a_s is the vertex's surface
   * spacing, A_s its share of the surface measure, K the bulk modulus of
   * the cortex, κ the penalty factor. Its residual and consistent tangent
   * are the first and second derivatives of E in the unknowns of the pair
   * (Sacado), so Newton keeps converging quadratically. A trial state in
   * which a face at a slave meets one of its candidates (an exact test) is
   * refused, as det F <= 0 is, so the line search never accepts a crossing.
   *
   * Candidate faces come from an R-tree of the faces' bounding boxes
   * within the proximity distance (a multiple of a_s); they are refreshed
   * when a vertex has moved more than half the margin between the
   * proximity and the skin since they were found, and they define the
   * couplings of the sparsity pattern.
   */
  template <int dim>
  class ContactTerm : public Term<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm);

    std::string
    name() const override
    {
      return "self-contact";
    }

    void
    parse_parameters(ParameterHandler &prm) override;

    void
    initialize(const ModelAccess<dim> &a) override;

    bool
    enabled() const override
    {
      return on;
    }

    void
    reinit() override;

    void
    prepare_step(const TrilinosWrappers::MPI::Vector &u,
                 const TrilinosWrappers::MPI::Vector *end) override;

    bool
    state_covered(const TrilinosWrappers::MPI::Vector &u) override;

    bool
    assemble_global(const TrilinosWrappers::MPI::Vector &u,
                    bool                                 with_matrix,
                    const AddLocal                      &add,
                    double                              &energy) override;

    std::vector<std::vector<types::global_dof_index>>
    coupled_dofs() const override;

    bool
    couplings_changed() const override;

    std::vector<std::pair<std::string, double>>
    statistics() const override;

    std::map<types::global_dof_index, double>
    surface_field(const std::string &field) const override;

    std::vector<std::string>
    surface_fields() const override
    {
      return {"penetration"};
    }

  private:
    /** The largest move of a vertex since the lists were made, over a_v. */
    double
    largest_move() const;

    /**
     * Candidates of each slave: the faces whose boxes around their
     * positions @p from and @p to come within the proximity of the box
     * around the slave's positions (a swept search when they differ).
     */
    void
    make_lists(const std::vector<Point<dim>> &from,
               const std::vector<Point<dim>> &to);

    /** The current positions of the surface's vertices. */
    std::vector<Point<dim>>
    positions() const;

    /**
     * The pair of slave @p s with the feature @p feature of face @p f,
     * added to the system.
     */
    void
    add_pair(unsigned int    s,
             unsigned int    f,
             const Feature  &feature,
             double          k,
             bool            with_matrix,
             const AddLocal &add,
             double         &energy);

    /** A cell a slave pushes against: a feature of a face, φ, weight. */
    struct Push
    {
      unsigned int face;
      Feature      feature;
      double       gap;
      double       weight;
    };

    /**
     * The terms of slave @p i (index into slaves) in the current
     * configuration: the distance φ of s from every cell of the complex of
     * its candidate faces and the faces at s, weighted as in the nerve of
     * that complex: +1 for each face, −1 for each cell shared by two faces
     * (a vertex in 2D, an edge in 3D), 1 − (faces) + (shared edges) for a
     * vertex in 3D; cells at s are left out (their distance is zero). The
     * energy Σ w ½ k A ⟨δ − φ⟩² is then the skin-weighted Euler
     * characteristic of the part of the surface within δ of s: one push
     * against a wall however it is cut into faces (the terms of the faces
     * and of their shared vertex cancel where a vertex is nearest), the
     * sum of both in a crease corner or between two walls, and nothing
     * from the faces at a neighbour of s where that neighbour is nearest
     * (the surface's own compression is not resisted). Every term is C¹
     * in the positions and none is chosen over another, so the energy is
     * C¹ where the nearest part of the surface changes.
     */
    std::vector<Push>
    pushes(unsigned int i) const;

    /** The outward unit normal of face @p f (current configuration). */
    Tensor<1, dim>
    normal(unsigned int f) const;

    /** The face positions of face @p f. */
    std::array<const Point<dim> *, dim>
    face_points(unsigned int f) const;

    /**
     * Whether a face at slave @p s meets candidate face @p f (one not
     * sharing a vertex with it): an exact test, so a trial state in which
     * the surface has gone through itself is refused.
     */
    bool
    faces_meet(unsigned int s, unsigned int f) const;

    /** The slave @p s against the symmetry plane. */
    void
    add_plane(unsigned int    s,
              double          k,
              bool            with_matrix,
              const AddLocal &add,
              double         &energy);

    /**
     * Condense a contribution through the surface's constraints and add it
     * (an empty @p matrix: residual only).
     */
    void
    add_condensed(std::vector<types::global_dof_index> dofs,
                  FullMatrix<double>                   matrix,
                  Vector<double>                       residual,
                  const AddLocal                      &add) const;

    /** DoFs of the pair (slave, then the face's vertices). */
    std::vector<types::global_dof_index>
    pair_dofs(unsigned int s, unsigned int f) const;

    std::string             enable    = "auto";
    double                  penalty   = 10.;
    double                  skin      = 0.2;
    double                  proximity = 1.;
    bool                    use_plane = true;
    bool                    on        = false;
    const ModelAccess<dim> *access    = nullptr;
    ContactSurface<dim>     surface;
    /** Owned slaves, their candidate faces, positions when listed. */
    std::vector<unsigned int>              slaves;
    std::vector<std::vector<unsigned int>> candidates;
    std::vector<Point<dim>>                listed_at;
    /** Pairs the sparsity pattern holds (a superset of the candidates). */
    std::set<std::pair<unsigned int, unsigned int>> pattern;
    mutable bool                                    changed = true;
    /** The symmetry plane and the side the body is on (+1 or -1). */
    std::optional<SymmetryPlane> plane;
    double                       side = 1.;
    /** Penetration δ − g of each owned slave at the last assembly. */
    std::vector<double> penetration;
    double              last_energy = 0.;
  };



  template <int dim>
  void
  ContactTerm<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("Enable",
                      "auto",
                      Patterns::Selection("auto|true|false"),
                      "Self-contact of the outer surface (and contact with "
                      "the symmetry plane of a half brain). auto: on for "
                      "every scene whose surface can fold onto itself (all "
                      "but the box of the manufactured solutions) with Q1 "
                      "elements, off otherwise.");
    prm.declare_entry("Penalty factor",
                      "10",
                      Patterns::Double(),
                      "κ: the penalty stiffness is κ K / a for the bulk "
                      "modulus K of the cortex and the surface spacing a at "
                      "the vertex, so the penetration into the skin is "
                      "about the contact pressure / (2 κ K) times a.");
    prm.declare_entry("Skin",
                      "0.2",
                      Patterns::Double(),
                      "Thickness of the repulsive skin, a fraction of the "
                      "local surface spacing a: surfaces closer than this "
                      "push each other apart.");
    prm.declare_entry("Proximity",
                      "1",
                      Patterns::Double(),
                      "Faces within this fraction of a of a vertex are its "
                      "contact candidates; the lists are refreshed when a "
                      "vertex has moved half the margin (Proximity - Skin) "
                      "· a.");
    prm.declare_entry("Symmetry plane",
                      "true",
                      Patterns::Bool(),
                      "For a half brain: the outer surface is also kept "
                      "off the symmetry plane by the same penalty.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  ContactTerm<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    enable    = prm.get("Enable");
    penalty   = prm.get_double("Penalty factor");
    skin      = prm.get_double("Skin");
    proximity = prm.get_double("Proximity");
    use_plane = prm.get_bool("Symmetry plane");
    prm.leave_subsection();
    if (!(penalty > 0.))
      throw InputError("Contact/Penalty factor",
                       "the penalty factor must be positive");
    if (!(skin > 0.))
      throw InputError("Contact/Skin", "the skin must be positive");
    if (!(proximity > skin))
      throw InputError("Contact/Proximity",
                       "the proximity distance must exceed the skin");
  }



  template <int dim>
  void
  ContactTerm<dim>::initialize(const ModelAccess<dim> &a)
  {
    access = &a;
    on     = enable == "true"
         || (enable == "auto" && !a.scene.constrains_whole_boundary()
             && a.discretisation.degree == 1);
    if (on && a.discretisation.degree != 1)
      throw InputError("Contact/Enable",
                       "contact works on the mesh vertices of the surface: "
                       "it needs Discretization/Polynomial degree = 1");
  }



  template <int dim>
  void
  ContactTerm<dim>::reinit()
  {
    surface.reinit(access->discretisation, access->scene.outer_surface_ids());
    slaves.clear();
    for (unsigned int v = 0; v < surface.n_vertices(); ++v)
      if (surface.is_owned(v))
        slaves.push_back(v);
    candidates.assign(slaves.size(), {});
    penetration.assign(slaves.size(), 0.);
    listed_at.clear();
    pattern.clear();
    changed = true;

    plane.reset();
    if (use_plane)
      plane = access->scene.symmetry_plane();
    if (plane)
    {
      // The body lies on the side of the mean of its surface.
      double mean = 0.;
      for (unsigned int v = 0; v < surface.n_vertices(); ++v)
        mean += surface.reference(v)[plane->axis] - plane->position;
      side = mean >= 0. ? 1. : -1.;
    }
  }



  template <int dim>
  double
  ContactTerm<dim>::largest_move() const
  {
    if (listed_at.size() != surface.n_vertices())
      return std::numeric_limits<double>::max();
    double largest = 0.;
    for (unsigned int v = 0; v < surface.n_vertices(); ++v)
      largest = std::max(largest,
                         surface.position(v).distance(listed_at[v])
                           / surface.spacing(v));
    return largest;
  }



  template <int dim>
  std::vector<Point<dim>>
  ContactTerm<dim>::positions() const
  {
    std::vector<Point<dim>> x(surface.n_vertices());
    for (unsigned int v = 0; v < x.size(); ++v)
      x[v] = surface.position(v);
    return x;
  }



  template <int dim>
  void
  ContactTerm<dim>::make_lists(const std::vector<Point<dim>> &from,
                               const std::vector<Point<dim>> &to)
  {
    using BoostPoint    = bg::model::point<double, dim, bg::cs::cartesian>;
    using Box           = bg::model::box<BoostPoint>;
    const auto to_boost = [](const Point<dim> &p)
    {
      BoostPoint q;
      bg::set<0>(q, p[0]);
      bg::set<1>(q, p[1]);
      if constexpr (dim == 3)
        bg::set<2>(q, p[2]);
      return q;
    };
    // The box of vertex v's two positions, widened by r.
    const auto box_of = [&](const unsigned int v, const double r)
    {
      Point<dim> lo, hi;
      for (unsigned int c = 0; c < dim; ++c)
      {
        lo[c] = std::min(from[v][c], to[v][c]) - r;
        hi[c] = std::max(from[v][c], to[v][c]) + r;
      }
      return std::make_pair(lo, hi);
    };
    std::vector<std::pair<Box, unsigned int>> boxes;
    for (unsigned int f = 0; f < surface.n_faces(); ++f)
    {
      auto [lo, hi] = box_of(surface.face(f)[0], 0.);
      for (const unsigned int v : surface.face(f))
      {
        const auto [l, h] = box_of(v, 0.);
        for (unsigned int c = 0; c < dim; ++c)
        {
          lo[c] = std::min(lo[c], l[c]);
          hi[c] = std::max(hi[c], h[c]);
        }
      }
      boxes.emplace_back(Box(to_boost(lo), to_boost(hi)), f);
    }
    const bgi::rtree<std::pair<Box, unsigned int>, bgi::rstar<16>> tree(
      boxes.begin(), boxes.end());

    for (unsigned int i = 0; i < slaves.size(); ++i)
    {
      const unsigned int s = slaves[i];
      const auto [lo, hi]  = box_of(s, proximity * surface.spacing(s));
      candidates[i].clear();
      const auto &own = surface.faces_touching(s);
      for (auto it
           = tree.qbegin(bgi::intersects(Box(to_boost(lo), to_boost(hi))));
           it != tree.qend();
           ++it)
        if (std::find(own.begin(), own.end(), it->second) == own.end())
          candidates[i].push_back(it->second);
      std::sort(candidates[i].begin(), candidates[i].end());
      for (const unsigned int f : candidates[i])
        if (pattern.emplace(s, f).second)
          changed = true;
    }
    listed_at = to;
    // Every rank must know whether any rank's pattern grew.
    changed
      = Utilities::MPI::max(changed ? 1 : 0, access->discretisation.comm) == 1;
  }



  template <int dim>
  void
  ContactTerm<dim>::prepare_step(const TrilinosWrappers::MPI::Vector &u,
                                 const TrilinosWrappers::MPI::Vector *end)
  {
    surface.update(u);
    const std::vector<Point<dim>> start = positions();
    if (end != nullptr)
    {
      surface.update(*end);
      make_lists(start, positions());
      surface.update(u);
      return;
    }
    // The positions are replicated: every rank sees the same largest move.
    if (largest_move() > 0.5 * (proximity - skin))
      make_lists(start, start);
  }



  template <int dim>
  Tensor<1, dim>
  ContactTerm<dim>::normal(const unsigned int f) const
  {
    const auto     x = face_points(f);
    Tensor<1, dim> n;
    if constexpr (dim == 2)
    {
      n[0] = (*x[1])[1] - (*x[0])[1];
      n[1] = (*x[0])[0] - (*x[1])[0];
    }
    else
      n = cross_product_3d(*x[1] - *x[0], *x[2] - *x[0]);
    return n / n.norm();
  }



  template <int dim>
  std::vector<typename ContactTerm<dim>::Push>
  ContactTerm<dim>::pushes(const unsigned int i) const
  {
    const unsigned int s         = slaves[i];
    const Point<dim>  &x_s       = surface.position(s);
    const double       delta     = skin * surface.spacing(s);
    const double       tolerance = 1e-9 * delta;
    const auto        &own       = surface.faces_touching(s);
    // The faces of the complex: the candidates and the faces at s.
    const auto present = [&](const unsigned int f)
    {
      return std::binary_search(candidates[i].begin(), candidates[i].end(), f)
             || std::find(own.begin(), own.end(), f) != own.end();
    };
    std::vector<Push> result;
    // An edge or a vertex met exactly has no direction to push along.
    const auto add
      = [&](const unsigned int f, const Feature &feature, const double weight)
    {
      const auto   x   = pair_coordinates<dim>(x_s, face_points(f));
      const double phi = feature_distance<dim>(x.data(), feature);
      if (phi > -delta && phi < delta
          && (feature.kind == Feature::interior || phi > tolerance))
        result.push_back({f, feature, phi, weight});
    };
    const auto index_in = [this](const unsigned int f, const unsigned int v)
    {
      const auto &face = surface.face(f);
      return static_cast<unsigned int>(std::find(face.begin(), face.end(), v)
                                       - face.begin());
    };

    const auto is_candidate = [&](const unsigned int f) {
      return std::binary_search(candidates[i].begin(), candidates[i].end(), f);
    };
    // The faces of the complex through the segment a–b (both ends on it;
    // a face touching a hanging vertex counts).
    const auto faces_at_edge = [&](const unsigned int a, const unsigned int b)
    {
      const auto               &at_b = surface.faces_touching(b);
      std::vector<unsigned int> at;
      for (const unsigned int f : surface.faces_touching(a))
        if (present(f) && std::binary_search(at_b.begin(), at_b.end(), f))
          at.push_back(f);
      return at;
    };
    // A candidate among @p faces that has @p a and @p b as vertices (one
    // exists: the cell is a candidate's), so its term is that face's
    // feature.
    const auto face_with = [&](const std::vector<unsigned int> &faces,
                               const unsigned int               a,
                               const unsigned int               b)
    {
      for (const unsigned int g : faces)
        if (is_candidate(g) && index_in(g, a) < dim && index_in(g, b) < dim)
          return g;
      Assert(false, ExcInternalError());
      return faces[0];
    };

    std::set<unsigned int>                          vertices;
    std::set<std::pair<unsigned int, unsigned int>> edges;
    for (const unsigned int f : candidates[i])
    {
      add(f, nearest_feature<dim>(x_s, face_points(f)), 1.);
      const auto &face = surface.face(f);
      for (unsigned int k = 0; k < dim; ++k)
      {
        vertices.insert(face[k]);
        if constexpr (dim == 3)
          edges.emplace(std::min(face[k], face[(k + 1) % 3]),
                        std::max(face[k], face[(k + 1) % 3]));
      }
    }
    // Cells shared by two faces of the complex, with their weights in the
    // nerve; a cell containing s is at distance zero, its term a constant.
    for (const auto &[a, b] : edges)
      if (a != s && b != s)
      {
        const auto at = faces_at_edge(a, b);
        if (at.size() == 2)
        {
          // The nearest part of the segment: its inside or an end.
          const unsigned int f = face_with(at, a, b);
          const double       l
            = projection(x_s, surface.position(a), surface.position(b));
          const unsigned int nearest = l <= 0. ? a : b;
          add(f,
              l > 0. && l < 1.
                ? Feature{Feature::edge, index_in(f, a), index_in(f, b)}
                : Feature{Feature::vertex, index_in(f, nearest), 0},
              -1.);
        }
      }
    for (const unsigned int v : vertices)
      if (v != s)
      {
        std::vector<unsigned int> at;
        for (const unsigned int g : surface.faces_touching(v))
          if (present(g))
            at.push_back(g);
        // 1 − (faces at v) + (edges at v shared by two of them).
        double weight = 1. - at.size();
        if constexpr (dim == 3)
        {
          std::set<unsigned int> ends;
          for (const unsigned int g : at)
            for (const unsigned int w : surface.face(g))
              if (w != v && faces_at_edge(v, w).size() == 2)
                ends.insert(w);
          weight += ends.size();
        }
        if (weight != 0.)
        {
          const unsigned int f = face_with(at, v, v);
          add(f, {Feature::vertex, index_in(f, v), 0}, weight);
        }
      }
    return result;
  }



  template <int dim>
  std::array<const Point<dim> *, dim>
  ContactTerm<dim>::face_points(const unsigned int f) const
  {
    std::array<const Point<dim> *, dim> points;
    for (unsigned int j = 0; j < dim; ++j)
      points[j] = &surface.position(surface.face(f)[j]);
    return points;
  }



  template <int dim>
  bool
  ContactTerm<dim>::faces_meet(const unsigned int s, const unsigned int f) const
  {
    const auto &other = surface.face(f);
    for (const unsigned int g : surface.faces_at(s))
    {
      // Faces that touch in the reference (a vertex, an edge or a hanging
      // vertex in common) stay in touch; they cross only by inverting a
      // cell, which det F > 0 refuses.
      if (surface.touch(g, f))
        continue;
      const auto &own = surface.face(g);
      if constexpr (dim == 2)
      {
        if (segments_meet(surface.position(own[0]),
                          surface.position(own[1]),
                          surface.position(other[0]),
                          surface.position(other[1])))
          return true;
      }
      else
      {
        std::array<Point<3>, 3> t, u;
        for (unsigned int k = 0; k < 3; ++k)
        {
          t[k] = surface.position(own[k]);
          u[k] = surface.position(other[k]);
        }
        if (triangles_meet(t, u))
          return true;
      }
    }
    return false;
  }



  template <int dim>
  bool
  ContactTerm<dim>::state_covered(const TrilinosWrappers::MPI::Vector &u)
  {
    surface.update(u);
    if (largest_move() <= 0.5 * (proximity - skin))
      return true;
    if (listed_at.size() != surface.n_vertices())
      return false;
    // Found again, swept from where the lists were made: the state stands
    // if the new candidates add no term and meet no face, on every rank.
    std::vector<std::vector<Push>> before(slaves.size());
    for (unsigned int i = 0; i < slaves.size(); ++i)
      before[i] = pushes(i);
    const std::vector<std::vector<unsigned int>> old = candidates;
    make_lists(listed_at, positions());
    bool same = true;
    for (unsigned int i = 0; i < slaves.size() && same; ++i)
    {
      const std::vector<Push> after = pushes(i);
      same                          = after.size() == before[i].size();
      for (unsigned int k = 0; k < after.size() && same; ++k)
        same = after[k].face == before[i][k].face
               && after[k].feature.kind == before[i][k].feature.kind
               && after[k].feature.i == before[i][k].feature.i
               && after[k].feature.j == before[i][k].feature.j
               && after[k].weight == before[i][k].weight;
      for (const unsigned int f : candidates[i])
        if (same && !std::binary_search(old[i].begin(), old[i].end(), f))
          same = !faces_meet(slaves[i], f);
    }
    return Utilities::MPI::min(same ? 1 : 0, access->discretisation.comm) == 1;
  }



  template <int dim>
  std::vector<types::global_dof_index>
  ContactTerm<dim>::pair_dofs(const unsigned int s, const unsigned int f) const
  {
    std::vector<types::global_dof_index> dofs;
    for (unsigned int c = 0; c < dim; ++c)
      dofs.push_back(surface.dof(s, c));
    for (const unsigned int v : surface.face(f))
      for (unsigned int c = 0; c < dim; ++c)
        dofs.push_back(surface.dof(v, c));
    return dofs;
  }



  template <int dim>
  void
  ContactTerm<dim>::add_pair(const unsigned int s,
                             const unsigned int f,
                             const Feature     &feature,
                             const double       k,
                             const bool         with_matrix,
                             const AddLocal    &add,
                             double            &energy)
  {
    constexpr unsigned int N = n_pair_dofs<dim>;
    using AD1                = Sacado::Fad::SFad<double, N>;
    using AD2                = Sacado::Fad::SFad<AD1, N>;
    const double delta       = skin * surface.spacing(s);
    const double kA          = k * surface.tributary_measure(s);
    AD2          x[N];
    for (unsigned int c = 0; c < dim; ++c)
    {
      x[c] = AD2(N, c, AD1(N, c, surface.position(s)[c]));
      for (unsigned int j = 0; j < dim; ++j)
      {
        const unsigned int i = (j + 1) * dim + c;
        x[i] = AD2(N, i, AD1(N, i, surface.position(surface.face(f)[j])[c]));
      }
    }
    const AD2 overlap = delta - feature_distance<dim>(x, feature);
    const AD2 e       = 0.5 * kA * overlap * overlap;
    energy += e.val().val();

    std::vector<types::global_dof_index> dofs = pair_dofs(s, f);
    FullMatrix<double> matrix(with_matrix ? N : 0, with_matrix ? N : 0);
    Vector<double>     residual(N);
    for (unsigned int i = 0; i < N; ++i)
    {
      residual(i) = e.dx(i).val();
      if (with_matrix)
        for (unsigned int j = 0; j < N; ++j)
          matrix(i, j) = e.dx(i).dx(j);
    }
    add_condensed(dofs, matrix, residual, add);
  }



  template <int dim>
  void
  ContactTerm<dim>::add_condensed(std::vector<types::global_dof_index> dofs,
                                  FullMatrix<double>                   matrix,
                                  Vector<double>                       residual,
                                  const AddLocal &add) const
  {
    const bool with_matrix = matrix.m() > 0;
    surface.condense(dofs, matrix, residual);
    if (!with_matrix)
      matrix.reinit(dofs.size(), dofs.size());
    if (!dofs.empty())
      add(dofs, matrix, residual);
  }



  template <int dim>
  void
  ContactTerm<dim>::add_plane(const unsigned int s,
                              const double       k,
                              const bool         with_matrix,
                              const AddLocal    &add,
                              double            &energy)
  {
    const double delta = skin * surface.spacing(s);
    const double gap
      = side * (surface.position(s)[plane->axis] - plane->position);
    if (!(gap < delta))
      return;
    const double kA = k * surface.tributary_measure(s);
    energy += 0.5 * kA * (delta - gap) * (delta - gap);
    FullMatrix<double> matrix(with_matrix ? 1 : 0, with_matrix ? 1 : 0);
    Vector<double>     residual(1);
    residual(0) = -kA * (delta - gap) * side;
    if (with_matrix)
      matrix(0, 0) = kA;
    add_condensed({surface.dof(s, plane->axis)}, matrix, residual, add);
  }



  template <int dim>
  bool
  ContactTerm<dim>::assemble_global(const TrilinosWrappers::MPI::Vector &u,
                                    const bool      with_matrix,
                                    const AddLocal &add,
                                    double         &energy)
  {
    surface.update(u);
    const double h         = access->growth.current_thickness();
    const double K         = access->profile.bulk_modulus(0., h);
    const double tolerance = 1e-9;
    double       sum       = 0.;
    bool         crossed   = false;
    for (unsigned int i = 0; i < slaves.size(); ++i)
    {
      const unsigned int s     = slaves[i];
      const double       delta = skin * surface.spacing(s);
      const double       k     = penalty * K / surface.spacing(s);
      penetration[i]           = 0.;
      for (const unsigned int f : candidates[i])
        crossed = crossed || faces_meet(s, f);
      for (const Push &push : pushes(i))
      {
        add_pair(
          s, push.face, push.feature, push.weight * k, with_matrix, add, sum);
        if (push.weight > 0.)
          penetration[i] = std::max(penetration[i], delta - push.gap);
      }
      if (plane
          && std::abs(surface.reference(s)[plane->axis] - plane->position)
               > tolerance * surface.spacing(s))
      {
        add_plane(s, k, with_matrix, add, sum);
        const double gap
          = side * (surface.position(s)[plane->axis] - plane->position);
        penetration[i] = std::max(penetration[i], delta - gap);
      }
    }
    energy += sum;
    last_energy = sum;
    // A trial state in which a vertex went through a face is not
    // admissible (the Model reduces this over all ranks).
    return !crossed;
  }



  template <int dim>
  std::vector<std::vector<types::global_dof_index>>
  ContactTerm<dim>::coupled_dofs() const
  {
    std::vector<std::vector<types::global_dof_index>> sets;
    sets.reserve(pattern.size());
    for (const auto &[s, f] : pattern)
      sets.push_back(surface.condensed_dofs(pair_dofs(s, f)));
    changed = false;
    return sets;
  }



  template <int dim>
  bool
  ContactTerm<dim>::couplings_changed() const
  {
    return changed;
  }



  template <int dim>
  std::vector<std::pair<std::string, double>>
  ContactTerm<dim>::statistics() const
  {
    const MPI_Comm comm    = access->discretisation.comm;
    double         largest = 0., relative = 0., pairs = 0.;
    for (unsigned int i = 0; i < slaves.size(); ++i)
      if (penetration[i] > 0.)
      {
        pairs += 1.;
        largest = std::max(largest, penetration[i]);
        relative
          = std::max(relative, penetration[i] / surface.spacing(slaves[i]));
      }
    return {{"contact_pairs", Utilities::MPI::sum(pairs, comm)},
            {"contact_energy", Utilities::MPI::sum(last_energy, comm)},
            {"max_penetration", Utilities::MPI::max(largest, comm)},
            {"max_relative_penetration", Utilities::MPI::max(relative, comm)}};
  }



  template <int dim>
  std::map<types::global_dof_index, double>
  ContactTerm<dim>::surface_field(const std::string &field) const
  {
    std::map<types::global_dof_index, double> values;
    if (field != "penetration")
      return values;
    std::vector<double> local;
    for (unsigned int i = 0; i < slaves.size(); ++i)
      local.insert(local.end(),
                   {double(surface.dof(slaves[i], 0)), penetration[i]});
    for (const auto &part :
         Utilities::MPI::all_gather(access->discretisation.comm, local))
      for (std::size_t i = 0; i < part.size(); i += 2)
        values[static_cast<types::global_dof_index>(part[i])] = part[i + 1];
    return values;
  }
} // namespace sulcus

SULCUS_REGISTER_TERM(sulcus::ContactTerm,
                     "self-contact",
                     "penalty contact of the outer surface with itself and "
                     "with the symmetry plane of a half brain.",
                     3)
