#ifndef sulcus_model_term_h
#define sulcus_model_term_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/base/plugins.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class Discretisation;
  template <int dim>
  class MaterialPoints;
  template <int dim>
  class GrowthLaw;
  template <int dim>
  class ManufacturedSolution;
  template <int dim>
  class Scene;
  class CorticalProfile;

  /** What a term may read of the model it belongs to (set by the Model). */
  template <int dim>
  struct ModelAccess
  {
    const Discretisation<dim>       &discretisation;
    const MaterialPoints<dim>       &points;
    const CorticalProfile           &profile;
    const GrowthLaw<dim>            &growth;
    const ManufacturedSolution<dim> &manufactured;
    const Scene<dim>                &scene;
  };

  /**
   * The state at one owned cell, computed once by the Assembler and read by
   * every term: the values a term asked for (TermNeeds) at the quadrature
   * points, F = I + ∇u always.
   */
  template <int dim>
  struct CellState
  {
    typename DoFHandler<dim>::active_cell_iterator cell;
    const FEValues<dim>                           *fe_values = nullptr;
    /** MaterialPoints index of the cell's first quadrature point. */
    unsigned int first_point = 0;
    /** Deformation gradient per point. */
    std::vector<Tensor<2, dim>> F;
    /** Displacement per point (if a term needs values). */
    std::vector<Tensor<1, dim>> u;
    /** Displacement of the previous step per point (if needed). */
    std::vector<Tensor<1, dim>> u_old;
    /** Vector component of each shape function. */
    std::vector<unsigned int> component;
  };

  /** The cell's share of the residual and (if asked for) the tangent. */
  struct LocalSystem
  {
    FullMatrix<double> matrix;
    Vector<double>     residual;
    bool               with_matrix = false;
  };

  /** Which point values a term reads (the Assembler computes the union). */
  struct TermNeeds
  {
    bool values     = false;
    bool old_values = false;
  };

  /**
   * Adds a local contribution (DoF indices, matrix, residual) to the
   * global system through the constraints: how a term that is not a sum
   * over cells (contact pairs, couplings of distant DoFs) assembles.
   */
  using AddLocal
    = std::function<void(const std::vector<types::global_dof_index> &,
                         const FullMatrix<double> &,
                         const Vector<double> &)>;

  /**
   * One term of the incremental potential Π(u) = Σ_terms Π_term(u) whose
   * stationary point is the state of a step: its energy, its residual
   * R = ∂Π/∂u and its tangent ∂R/∂u, and the couplings it adds to the
   * sparsity pattern beyond those of the cells. The Assembler sums the
   * registered terms that are enabled() (step-44's per-cell kernel with a
   * separate copy to the global system, ASPECT's assembler lists); each
   * term is a file in model/terms/ (with a private header beside it if it
   * needs more than one) registered with SULCUS_REGISTER_TERM.
   *
   * A term works either per cell (assemble_cell(), the usual case) or on
   * its own set of DoFs (assemble_global(), with add_couplings()); the
   * potential of all of them together is what the energy globalisation of
   * Newton descends, so a term's energy must be consistent with its
   * residual (the unit tests check that against finite differences).
   */
  template <int dim>
  class Term
  {
  public:
    virtual ~Term() = default;

    /** Name in the log and the statistics. */
    virtual std::string
    name() const = 0;

    /** Read the term's own parameters (@p prm at the top level). */
    virtual void
    parse_parameters(ParameterHandler &prm);

    /** Give the term access to the model; called once, after parsing. */
    virtual void
    initialize(const ModelAccess<dim> &access);

    /** Whether the term contributes to this run (after initialize()). */
    virtual bool
    enabled() const;

    /** Whether its energy is stored elastic energy (statistics). */
    virtual bool
    is_elastic_energy() const;

    virtual TermNeeds
    needs() const;

    /** The time and step of the coming assemblies. */
    virtual void
    set_time(double t, double dt);

    /** The mesh changed: rebuild what depends on it. */
    virtual void
    reinit();

    /** How a term contributes at the cells (see cell_part()). */
    enum class CellPart
    {
      /** Through assemble_cell(). */
      cells,
      /** As a stress P(F) at each material point (point_stress()). */
      point_stress,
      /** Not at all (a term of assemble_global() only). */
      none
    };

    /**
     * How the term contributes at the cells now (after set_time()). A
     * residual-only pass whose terms are all point stresses or nothing at
     * the cells can run matrix-free (Model::use_matrix_free()). The
     * default is assemble_cell().
     */
    virtual CellPart
    cell_part() const;

    /**
     * For a term whose cell_part() is a point stress: its first
     * Piola–Kirchhoff stress at the @p n material points @p first to
     * @p first + n − 1 (one cell's) for the deformation gradients @p F,
     * added to @p P, and its energy per reference volume times @p JxW,
     * added to @p energy; false if the state is not admissible there. The
     * law of assemble_cell(), which must agree with it. Nothing by
     * default.
     */
    virtual bool
    point_stress(unsigned int          first,
                 unsigned int          n,
                 const Tensor<2, dim> *F,
                 const double         *JxW,
                 Tensor<2, dim>       *P,
                 double               &energy);

    /**
     * Add the term's energy (to @p energy), residual and, if
     * @p local.with_matrix, tangent at one cell. Returns false if the state
     * is not admissible there (det A <= 0), which rejects the whole state.
     */
    virtual bool
    assemble_cell(const CellState<dim> &state,
                  LocalSystem          &local,
                  double               &energy);

    /**
     * Contributions that are not per cell, from the ghosted state @p u;
     * false if the state is not admissible. Called once per assembly on
     * every rank; a term adds only what its rank owns.
     */
    virtual bool
    assemble_global(const TrilinosWrappers::MPI::Vector &u,
                    bool                                 with_matrix,
                    const AddLocal                      &add,
                    double                              &energy);

    /**
     * Where the last assemble_global() that returned false found the
     * state inadmissible on this rank (for the message of the step that
     * is cut back); the origin if the term does not know.
     */
    virtual Point<dim>
    refused_at() const;

    /**
     * The couplings of assemble_global() for the sparsity pattern: sets of
     * DoFs that couple with each other (as the DoFs of a cell do). The
     * pattern is rebuilt when the mesh changes; a term whose set changes
     * in between (new contact pairs) says so with couplings_changed().
     */
    virtual std::vector<std::vector<types::global_dof_index>>
    coupled_dofs() const;

    /** Whether coupled_dofs() changed since it was last asked for. */
    virtual bool
    couplings_changed() const;

    /**
     * A step is about to start from the state @p u (owned DoFs): update
     * what depends on the configuration between steps (the contact
     * candidates). With @p end (a converged state of the step that moved
     * beyond what the data covered, see state_covered()), the data must
     * cover the way from @p u to @p end: the step is solved again from
     * @p u. Collective.
     */
    virtual void
    prepare_step(const TrilinosWrappers::MPI::Vector &u,
                 const TrilinosWrappers::MPI::Vector *end = nullptr);

    /**
     * Whether what prepare_step() found still covers the state @p u (a
     * converged step that moved too far is solved again after
     * prepare_step(u)). Collective; the same answer on every rank.
     */
    virtual bool
    state_covered(const TrilinosWrappers::MPI::Vector &u);

    /**
     * Statistics of the last assembly as (column, value), reduced over all
     * ranks (collective): the contact pairs, energy and penetration.
     */
    virtual std::vector<std::pair<std::string, double>>
    statistics() const;

    /**
     * Values of a field at the outer surface's vertices, by the vertex's
     * first DoF, on every rank (collective): for the surface output. Empty
     * if the term has no field of that name.
     */
    virtual std::map<types::global_dof_index, double>
    surface_field(const std::string &name) const;

    /** The names of the fields surface_field() knows. */
    virtual std::vector<std::string>
    surface_fields() const;

    /**
     * A step from @p u_old to @p u (both ghosted) of length @p dt was
     * accepted: update what the term accumulates (dissipated energy).
     */
    virtual void
    step_accepted(const TrilinosWrappers::MPI::Vector &u,
                  const TrilinosWrappers::MPI::Vector &u_old,
                  double                               dt);

    /**
     * An upper bound of the ω² = stiffness / mass that the term's couplings
     * may add at one DoF once they engage, for the stable step of an
     * explicit run with the lumped mass @p mass (owned entries): the
     * stiffness of contact pairs that are candidates but not yet pushing
     * is invisible to an estimate from the present state. 0 (the default)
     * for terms whose stiffness is all in the present tangent. Local to
     * this rank (the Model takes the maximum over all ranks).
     */
    virtual double
    frequency_bound(const TrilinosWrappers::MPI::Vector &mass) const;

    /**
     * Whether frequency_bound() bounds all of the term's stiffness, the
     * couplings that act now as well as those that may engage: then an
     * estimate of the spectrum may leave the term out (Model::assemble()
     * with TermSet::without_bounded) and add the bound, which the contact
     * mass scaling keeps in check; the pairs' penalty at a few light
     * surface nodes no longer passes for stiffness of the body. False by
     * default.
     */
    virtual bool
    bounds_its_frequency() const;

    /**
     * Raise owned entries of the lumped mass @p mass so that
     * frequency_bound(mass) is at most @p omega_square, and return that
     * bound for the raised mass (local, as frequency_bound(); one pass over
     * the couplings for both): the contact mass scaling of an explicit run,
     * where a few light surface nodes pressed by a stiff penalty would
     * otherwise set the step for the whole body. The default, for terms
     * without couplings, raises nothing and returns 0.
     */
    virtual double
    raise_mass(TrilinosWrappers::MPI::Vector &mass, double omega_square) const;

    /** Energy the term has dissipated so far (0 for conservative terms). */
    virtual double
    dissipated_energy() const;

    /**
     * Write what the term accumulates over the steps (not what reinit()
     * rebuilds from the mesh and the state) to @p record, each key
     * starting with @p prefix. Nothing by default.
     */
    virtual void
    save_state(CheckpointRecord &record, const std::string &prefix) const;

    /** Read what save_state() wrote. */
    virtual void
    load_state(const CheckpointRecord &record, const std::string &prefix);

    /**
     * The stage takes the previous one's deformed body as its reference
     * (`Start = reset`, `reset with stress`): @p previous is this term of
     * the previous stage, on the same mesh before it was moved. A term
     * whose law is scaled by lengths of the reference (contact: its skin
     * and penalty) keeps those of the previous reference, so that the
     * surfaces in contact stay as they were (and a stage that keeps the
     * stress starts in the previous equilibrium). Called after reinit();
     * nothing by default.
     */
    virtual void
    keep_law_of(const Term<dim> &previous);
  };
} // namespace sulcus

/**
 * Register the term class template @p Class; @p position orders the terms
 * in the sum (lower first), so that round-off does not depend on link
 * order.
 */
#define SULCUS_REGISTER_TERM(Class, name, description, position) \
  SULCUS_REGISTER_PLUGIN(::sulcus::Term, Class, name, description, position)

#endif
