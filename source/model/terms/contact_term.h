#ifndef sulcus_model_terms_contact_term_h
#define sulcus_model_terms_contact_term_h

#include <sulcus/geometry/scene.h>
#include <sulcus/model/contact_surface.h>
#include <sulcus/model/term.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "contact_geometry.h"

namespace sulcus
{
  /**
   * Self-contact of the outer surface, and contact with the symmetry plane
   * of a half brain, by a penalty on the gap (doc/theory.md, "Contact").
   * Every outer vertex s is a slave. Against a face f of the surface that
   * does not contain s, φ is its distance to
   * the nearest part of f: the distance |n_f · (x_s − x_f)| from the plane
   * of f (n_f the outward normal) where its projection falls inside f,
   * else the distance to the nearest edge or vertex of f (continuous with
   * its derivative across those borders). It is unsigned, so that a slave
   * reaching the back of a thin wall around its edge enters the skin
   * smoothly instead of deep inside it. The energy
   *
   *   E = Σ w ½ k A_s ⟨δ_s − φ⟩²,   k = κ K / a_s,   δ_s = skin · a_s,
   *
   * (or its C² variant with a cubic onset, penalty_potential())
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
   * In 3D the vertex terms cannot see two edges passing through each
   * other; an edge guard (add_edge_pairs()) pushes such edges apart, or
   * the exact test would stop Newton's descent in a tight fold.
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
    using Feature = internal::contact::Feature;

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

    typename Term<dim>::CellPart
    cell_part() const override
    {
      return Term<dim>::CellPart::none;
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

    /** The slave vertex whose faces went through a candidate face. */
    Point<dim>
    refused_at() const override
    {
      return crossed_at;
    }

    std::vector<std::vector<types::global_dof_index>>
    coupled_dofs() const override;

    bool
    couplings_changed() const override;

    /**
     * The largest k / m over the owned vertices of the springs of
     * for_each_spring(): the penalty stiffness of the pairs that push or
     * may engage before the next estimate of the stable step, at the
     * slaves and at the walls they press (collective).
     */
    double
    frequency_bound(const TrilinosWrappers::MPI::Vector &mass) const override;

    /** Its springs cover the pairs that push as well as the near ones. */
    bool
    bounds_its_frequency() const override;

    /** The slaves' and guarded edges' masses raised to their springs. */
    double
    raise_mass(TrilinosWrappers::MPI::Vector &mass,
               double                         omega_square) const override;

    std::vector<std::pair<std::string, double>>
    statistics() const override;

    std::map<types::global_dof_index, double>
    surface_field(const std::string &field) const override;

    std::vector<std::string>
    surface_fields() const override
    {
      return {"penetration"};
    }

    void
    keep_law_of(const Term<dim> &previous) override;

    void
    save_state(CheckpointRecord  &record,
               const std::string &prefix) const override;

    void
    load_state(const CheckpointRecord &record,
               const std::string      &prefix) override;

  private:
    /** A surface vertex by its reference position (exact coordinates). */
    using VertexKey = std::array<double, dim>;

    /** Give the surface the lengths of carried_law (after every reinit()). */
    void
    apply_carried_law();

    /**
     * @p demand(v, k) for every owned surface vertex v that pairs may
     * press before the next estimate, k the stiffest of their springs at
     * v: a slave with a candidate within reach has 2 k A_s, and so has
     * each vertex of its nearest face (the pair's frequency is at most
     * 2 k A_s over the smaller of the two masses; k A_s against the rigid
     * plane), each stiffened by the barrier at its last gap; the owned end
     * of a guarded edge has 2 k a². Over the pairs at a vertex on any rank
     * (collective). The springs of frequency_bound() and raise_mass().
     */
    template <typename Demand>
    void
    for_each_spring(const TrilinosWrappers::MPI::Vector &mass,
                    const Demand                        &demand) const;

    /**
     * Where the penalty starts, over a: the skin and half the onset width
     * beyond it.
     */
    double
    reach() const
    {
      return skin * (1. + 0.5 * onset);
    }

    /**
     * The largest move of a vertex since the lists were made, over the
     * smallest spacing a of the surface.
     */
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

    /**
     * The edge guard (3D): the owned edges of the surface (those whose
     * first vertex, the smaller index, this rank owns) and the edges near
     * each that share no point with it in the reference, from the faces
     * that @p faces_in_box finds in a box (doc/theory.md, "Contact").
     */
    void
    make_edge_lists(
      const std::vector<Point<dim>> &from,
      const std::vector<Point<dim>> &to,
      const std::function<std::vector<unsigned int>(const Point<dim> &,
                                                    const Point<dim> &)>
        &faces_in_box);

    /**
     * The edge-guard terms: ½ k A m ⟨δ_e − d⟩² for every pair of listed
     * edges closer than δ_e = Edge guard · δ (d their distance, m the
     * mollifier of segment_distance()), added to the system. Returns the
     * number of pairs that act.
     */
    unsigned int
    add_edge_pairs(bool with_matrix, const AddLocal &add, double &energy);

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

    /**
     * Add the energy @p e of a term (a twice-differentiated Sacado number
     * in the unknowns @p dofs), its gradient and, with @p with_matrix, its
     * Hessian.
     */
    template <typename AD2>
    void
    add_differentiated(const AD2                           &e,
                       std::vector<types::global_dof_index> dofs,
                       bool                                 with_matrix,
                       const AddLocal                      &add,
                       double                              &energy) const
    {
      const unsigned int n = dofs.size();
      energy += e.val().val();
      FullMatrix<double> matrix(with_matrix ? n : 0, with_matrix ? n : 0);
      Vector<double>     residual(n);
      for (unsigned int i = 0; i < n; ++i)
      {
        residual(i) = e.dx(i).val();
        if (with_matrix)
          for (unsigned int j = 0; j < n; ++j)
            matrix(i, j) = e.dx(i).dx(j);
      }
      add_condensed(std::move(dofs),
                    std::move(matrix),
                    std::move(residual),
                    add);
    }

    /** DoFs of the pair (slave, then the face's vertices). */
    std::vector<types::global_dof_index>
    pair_dofs(unsigned int s, unsigned int f) const;

    std::string             enable     = "auto";
    double                  penalty    = 10.;
    double                  skin       = 0.2;
    double                  onset      = 0.;
    double                  edge_guard = 0.5;
    double                  barrier    = 0.5;
    double                  proximity  = 1.;
    bool                    use_plane  = true;
    bool                    on         = false;
    const ModelAccess<dim> *access     = nullptr;
    ContactSurface<dim>     surface;
    /** Owned slaves, their candidate faces, positions when listed. */
    std::vector<unsigned int>              slaves;
    std::vector<std::vector<unsigned int>> candidates;
    std::vector<Point<dim>>                listed_at;
    /** Owned edges and, for each, the edges it is guarded against. */
    std::vector<std::array<unsigned int, 2>>              edges;
    std::vector<std::vector<std::array<unsigned int, 2>>> edge_candidates;
    /** Edge pairs acting at the last assembly (owned edges). */
    unsigned int edge_pairs = 0;
    /**
     * The smallest distance of each owned edge to an edge that the guard
     * pushes at the last assembly (∞ if none): the barrier's stiffness.
     */
    std::vector<double> edge_gaps;
    /** Where the last assembly that crossed found it (refused_at()). */
    Point<dim> crossed_at;
    /** Pairs the sparsity pattern holds (a superset of the candidates). */
    std::set<std::pair<unsigned int, unsigned int>> pattern;
    mutable bool                                    changed = true;
    /** The symmetry plane and the side the body is on (+1 or -1). */
    std::optional<SymmetryPlane> plane;
    double                       side = 1.;
    /**
     * Penetration δ − φ of each owned slave at the last assembly (the
     * largest over its pushing terms; −∞ if none pushes).
     */
    std::vector<double> penetration;
    double              last_energy = 0.;
    /**
     * The spacing and tributary measure each surface vertex had in the
     * previous stage's reference, by its reference position in this one
     * (a stage that keeps the stress; empty otherwise).
     */
    std::map<VertexKey, std::pair<double, double>> carried_law;
  };
} // namespace sulcus

#endif
