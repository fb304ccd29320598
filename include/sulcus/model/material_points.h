#ifndef sulcus_model_material_points_h
#define sulcus_model_material_points_h

#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/physics/growth_law.h>
#include <sulcus/physics/growth_tensor.h>

#include <memory>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class SurfaceDistance;
  template <int dim>
  class VertexMask;

  /**
   * What the model knows at each quadrature point of the owned cells,
   * stored for the owned cells only, in the order of their active cell
   * indices (index() maps a cell's active index and a point to the
   * point's index):
   *
   * - the geometry of the growth law (GrowthPoint: distance d and
   *   direction N to the outer surface of the stage's reference
   *   configuration, mask, perturbation): functions of the reference
   *   position, recomputed exactly when the mesh changes;
   * - the growth stretch s at the current time (set_time()): the growth
   *   tensor G = s I + (1 − s) N⊗N is made from it and the point's N when
   *   asked for (growth()), so that N is not stored twice;
   * - the history: a pre-strain A₀ per point, the elastic distortion a
   *   stage starts with when it carries the residual stress of a previous
   *   one (doc/theory.md, "Stages"). The elastic part of the deformation is
   *   then A = F G⁻¹ A₀ and the energy per reference volume
   *   det G / det A₀ · W(A). A stage that starts stress free has no
   *   history (and pays no memory for it). Under refinement the history is
   *   carried over as a field: projected on each cell onto discontinuous
   *   polynomials of the element degree (exact for fields of that degree),
   *   moved with the mesh by SolutionTransfer and evaluated at the new
   *   points (see HistoryTransfer).
   */
  template <int dim>
  class MaterialPoints
  {
  public:
    /**
     * Compute the geometry at the quadrature points of the owned cells
     * of @p dof_handler (the history, if any, must be set again or
     * transferred). The mask is that of @p growth times, if given, that
     * of @p labels at the point's closest point on the outer surface.
     */
    void
    reinit(const DoFHandler<dim>      &dof_handler,
           const Mapping<dim>         &mapping,
           const Quadrature<dim>      &quadrature,
           const SurfaceDistance<dim> &distance,
           const GrowthLaw<dim>       &growth,
           const VertexMask<dim>      *labels = nullptr);

    /** Evaluate the growth tensors for the time of @p growth. */
    void
    set_time(const GrowthLaw<dim> &growth);

    /** Points per cell. */
    unsigned int
    n_points_per_cell() const;

    /** Points of all owned cells. */
    unsigned int
    n_points() const;

    /**
     * Index of point @p q of the owned cell with active index @p cell
     * (not defined for other cells).
     */
    unsigned int
    index(unsigned int cell, unsigned int q) const;

    const GrowthPoint<dim> &
    geometry(unsigned int k) const;

    /** The growth tensor at point @p k for the time of set_time(). */
    GrowthTensor<dim>
    growth(unsigned int k) const;

    /** Whether the points carry a pre-strain. */
    bool
    has_prestrain() const;

    /** The pre-strain A₀ at point @p k (only if has_prestrain()). */
    const Tensor<2, dim> &
    prestrain(unsigned int k) const;

    /** All pre-strains (empty without). */
    const std::vector<Tensor<2, dim>> &
    prestrains() const;

    /**
     * Set the pre-strain of every point (n_points() of them, by index(),
     * identity where a point starts stress free); an empty vector removes
     * it.
     */
    void
    set_prestrain(std::vector<Tensor<2, dim>> values);

    /** Bytes held on this rank (for the memory report). */
    std::size_t
    memory_consumption() const;

  private:
    unsigned int n_q       = 0;
    bool         isotropic = false;
    /**
     * For each active cell of this rank's mesh, its place among the owned
     * cells (numbers::invalid_unsigned_int for ghost and artificial cells,
     * which have no points).
     */
    std::vector<unsigned int>     slot;
    std::vector<GrowthPoint<dim>> points;
    std::vector<double>           stretches;
    std::vector<Tensor<2, dim>>   history;
  };



  /**
   * Carries the history of MaterialPoints through a refinement: before it,
   * the per-point values are projected onto a DG field (FE_DGQ of the
   * element degree, one component per entry of A₀) on each owned cell;
   * the field is handed to the mesh's SolutionTransfer with the
   * displacement; after it, the field is evaluated at the new quadrature
   * points. Does nothing if there is no history. With the quadrature
   * QGauss(p + 1) of the element degree p the projection interpolates the
   * point values, so on an unchanged mesh the values come back exactly
   * (up to round-off): what a checkpoint needs.
   */
  template <int dim>
  class HistoryTransfer
  {
  public:
    HistoryTransfer(const DoFHandler<dim>     &dof_handler,
                    const Quadrature<dim>     &quadrature,
                    unsigned int               degree,
                    const MaterialPoints<dim> &points);

    /**
     * An empty field on the mesh of @p dof_handler, for a history read
     * back from a checkpoint (the field is a vector the checkpoint's mesh
     * file carries; distribute_dofs() once the mesh is read).
     */
    HistoryTransfer(const DoFHandler<dim> &dof_handler,
                    const Quadrature<dim> &quadrature,
                    unsigned int           degree);
    ~HistoryTransfer();

    /** Whether there is anything to carry. */
    bool
    active() const;

    /** The DG field's DoFHandler and vector, for SolutionTransfer. */
    const DoFHandler<dim> &
    field_dof_handler() const;
    TrilinosWrappers::MPI::Vector &
    field();

    /** On the new mesh, before the field is interpolated. */
    void
    distribute_dofs();

    /** After the interpolation: set the history of @p points from it. */
    void
    finish(MaterialPoints<dim> &points) const;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace sulcus

#endif
