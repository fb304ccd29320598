#ifndef sulcus_model_model_h
#define sulcus_model_model_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/model/manufactured_solution.h>
#include <sulcus/model/material_points.h>
#include <sulcus/model/matrix_free_force.h>
#include <sulcus/model/term.h>
#include <sulcus/model/vertex_mask.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/physics/growth_law.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sulcus
{
  template <int dim>
  class Discretisation;
  template <int dim>
  class Scene;

  /** Which terms Model::assemble() sums. */
  enum class TermSet
  {
    /** Every term: the residual of the model. */
    all,
    /**
     * Not the terms whose stiffness Term::frequency_bound() bounds
     * (contact): the operator of a spectral estimate that adds the bound.
     */
    without_bounded
  };

  /** Sums and extremes of one pass over the cells (Model::assemble()). */
  struct Assembly
  {
    /** det A > 0 everywhere and |R| finite (reduced over all ranks). */
    bool valid = true;
    /** A global term refused the state (the surface went through itself). */
    bool crossed = false;
    /** Stored elastic energy (the terms that say they are elastic). */
    double energy = 0.;
    /** The incremental potential Π of all terms: R is its gradient. */
    double potential = 0.;
    double min_J     = 1.;
    /**
     * Centre of the cell of min_J (on every rank) when the state is not
     * valid: where a state with det F <= 0 failed, for the messages.
     */
    Point<3> min_J_at;
    /** Where the surface went through itself (if crossed). */
    Point<3> crossed_at;
    /** |R| (2-norm over the unconstrained DoFs). */
    double residual_norm = 0.;
  };

  /**
   * Why @p a is not valid, for a message: the surface went through
   * itself, det F <= 0 in the cell at a point, or a non-finite force.
   */
  std::string
  invalid_state_description(const Assembly &a, unsigned int dim);

  /**
   * The physics of one stage on its Discretisation: the cortical profile
   * and the growth law, the per-point state (MaterialPoints), the
   * manufactured solution of the verification cases, and the list of
   * terms of the incremental potential, which assemble() sums into a
   * residual and tangent. Every parameter is read in the constructor, so
   * a bad entry is reported before any mesh is built.
   */
  template <int dim>
  class Model
  {
  public:
    /**
     * Parse the growth law, the manufactured solution and the terms from
     * @p prm and check that the manufactured solution and the
     * @p scene agree.
     */
    Model(ParameterHandler      &prm,
          const CorticalProfile &profile,
          const Scene<dim>      &scene,
          TimerOutput           &timer);
    ~Model();

    /**
     * Use @p scene instead of the one given to the constructor (a stage
     * that takes over the previous stage's mesh and scene); before
     * initialize().
     */
    void
    use_scene(const Scene<dim> &scene);

    /**
     * Attach to @p discretisation (once); then reinit() after every mesh
     * change.
     */
    void
    initialize(const Discretisation<dim> &discretisation);

    /**
     * The mesh changed: material points, scratch vectors and terms; the
     * time must be set again. With @p mesh_changed false (a checkpoint's
     * state restored onto the mesh it was saved from) what depends on the
     * mesh alone is kept: the material points with their pre-strain (their
     * distances to the surface would cost more than the rest of a
     * checkpoint, doc/benchmarks.md) and the matrix-free force data
     * (otherwise rebuilt at every checkpoint, and missing from the memory
     * report after one; rebuilt here if release_matrix_free() freed
     * them). The terms start again from the state, as in a resumed run.
     * A model that uses the matrix-free force builds its data here.
     */
    void
    reinit(bool mesh_changed = true);

    /**
     * Free the matrix-free force data until the next reinit(false) or
     * residual: a checkpoint's save holds about three times the data it
     * writes (deal.II packs each cell's data, then copies them into one
     * buffer), and without the matrix-free data, which take a fraction of
     * the save's time to rebuild, that transient fits where they were
     * (doc/benchmarks.md, "Memory per cell").
     */
    void
    release_matrix_free();

    /**
     * Move everything time dependent to @p t for a step of length @p dt:
     * the growth law and tensors, the manufactured solution, the terms.
     */
    void
    set_time(double t, double dt);

    /** The state u_n at the start of the step (for the viscous term). */
    void
    set_previous_state(const TrilinosWrappers::MPI::Vector &u_old);

    /**
     * Assemble the residual into @p residual (and, if @p tangent is not
     * null, the tangent) at the state @p u (owned; ghosted here), through
     * the constraints. @p unconstrained, if given, also receives the
     * residual without constraints (for the support reactions). @p terms:
     * all of them, or those a spectral estimate differentiates.
     */
    Assembly
    assemble(const TrilinosWrappers::MPI::Vector &u,
             TrilinosWrappers::MPI::Vector       &residual,
             TrilinosWrappers::SparseMatrix      *tangent,
             TrilinosWrappers::MPI::Vector       *unconstrained = nullptr,
             TermSet                              terms         = TermSet::all);

    /**
     * Whether residual-only passes (no tangent, no unconstrained residual)
     * whose terms are point stresses or global terms (Term::cell_part())
     * run matrix-free (MatrixFreeForce, built at the first such pass on
     * each mesh) instead of through FEValues: the same residual up to
     * round-off, about twice as fast on trilinear hexahedra
     * (doc/benchmarks.md), for the explicit integrator, which evaluates
     * thousands of residuals per mesh. Off by default.
     */
    void
    use_matrix_free(bool enable);

    /** Bytes per owned cell of the matrix-free data (0 if not built). */
    std::size_t
    matrix_free_memory_per_cell() const;

    /** The sparsity pattern of the tangent: cells plus terms' couplings. */
    void
    make_sparsity_pattern(TrilinosWrappers::SparsityPattern &pattern) const;

    /**
     * Add @p factor times the vector mass matrix ∫ N_i N_j δ_ij dV (the
     * energy shift's M) to @p matrix, which has the tangent's pattern.
     * Assembled cell by cell each time rather than kept: a second matrix of
     * the tangent's pattern cost 1.7 kB per cell, about half the tangent
     * (doc/benchmarks.md, "Memory per cell"), and the shift that needs it is
     * added a few times per snap.
     */
    void
    add_mass_matrix(TrilinosWrappers::SparseMatrix &matrix,
                    double                          factor) const;

    /**
     * The row sums of that mass matrix (owned DoFs; 0 where the
     * constraints hold), with the density @p density of each cell if
     * given: the lumped mass of the explicit integrator.
     */
    void
    assemble_lumped_mass(
      TrilinosWrappers::MPI::Vector &mass,
      const std::function<
        double(const typename DoFHandler<dim>::active_cell_iterator &)> &density
      = {}) const;

    /** Give @p u the prescribed boundary values at @p t (if any). */
    void
    apply_boundary_values(double t, TrilinosWrappers::MPI::Vector &u);

    /**
     * A step starts from @p u (and is to cover the way to @p end, see
     * Term::prepare_step()): the terms update what depends on the
     * configuration (contact candidates). Afterwards couplings_changed()
     * says whether the sparsity pattern must be rebuilt.
     */
    void
    prepare_step(const TrilinosWrappers::MPI::Vector &u,
                 const TrilinosWrappers::MPI::Vector *end = nullptr);

    /** Whether every term's configuration data still covers @p u. */
    bool
    state_covered(const TrilinosWrappers::MPI::Vector &u);

    /** Whether a term's couplings grew since the pattern was made. */
    bool
    couplings_changed() const;

    /** Whether the term called @p name is part of the model. */
    bool
    has_term(const std::string &name) const;

    /** A step from the previous state to @p u of length @p dt was accepted. */
    void
    step_accepted(const TrilinosWrappers::MPI::Vector &u, double dt);

    /**
     * The largest Term::frequency_bound() over the terms and all ranks
     * (collective).
     */
    double
    frequency_bound(const TrilinosWrappers::MPI::Vector &mass) const;

    /**
     * Term::raise_mass() of every term: the largest bound that remains,
     * over the terms and all ranks (collective).
     */
    double
    raise_mass(TrilinosWrappers::MPI::Vector &mass, double omega_square) const;

    /** Energy dissipated by the terms so far. */
    double
    dissipated_energy() const;

    /** Every term's accumulated state, under "term.<name>.". */
    void
    save_state(CheckpointRecord &record) const;

    void
    load_state(const CheckpointRecord &record);

    const std::vector<std::unique_ptr<Term<dim>>> &
    terms() const;

    const CorticalProfile &
    profile() const;

    const GrowthLaw<dim> &
    growth() const;

    const ManufacturedSolution<dim> &
    manufactured() const;

    /** The manufactured solution, to be moved to another time. */
    ManufacturedSolution<dim> &
    manufactured();

    const MaterialPoints<dim> &
    points() const;

    MaterialPoints<dim> &
    points();

    /** The time of the last set_time(). */
    double
    time() const;

    /**
     * The elastic distortion A = F G⁻¹ A₀ of every material point of the
     * owned cells (indexed as MaterialPoints::index(); the identity
     * elsewhere) in the state @p u (ghosted) with the growth of time
     * @p t: what a stage that keeps the stress carries as its pre-strain.
     */
    std::vector<Tensor<2, dim>>
    elastic_distortions(const TrilinosWrappers::MPI::Vector &u, double t) const;

    /**
     * Each term keeps the law of its namesake in @p previous (a stage that
     * keeps the stress; see Term::keep_law_of()). After reinit().
     */
    void
    keep_law_of(const Model<dim> &previous);

  private:
    /** @p add (cell, its mass matrix, its DoFs) for every owned cell. */
    template <typename Add>
    void
    for_each_cell_mass(const Add &add) const;

    CorticalProfile                         profile_;
    GrowthLaw<dim>                          growth_;
    VertexMask<dim>                         vertex_mask;
    ManufacturedSolution<dim>               manufactured_;
    TimerOutput                            &timer;
    const Scene<dim>                       *scene;
    const Discretisation<dim>              *disc = nullptr;
    MaterialPoints<dim>                     points_;
    std::unique_ptr<ModelAccess<dim>>       access;
    std::vector<std::unique_ptr<Term<dim>>> term_list;
    TermNeeds                               needs;
    TrilinosWrappers::MPI::Vector           ghosted;
    TrilinosWrappers::MPI::Vector           ghosted_old;
    MatrixFreeForce<dim>                    force;
    bool                                    matrix_free = false;
    /**
     * Whether no term contributes through assemble_cell() now: a residual
     * can then run matrix-free.
     */
    bool
    point_stresses_only() const;

    double t_now = 0.;
  };
} // namespace sulcus

#endif
