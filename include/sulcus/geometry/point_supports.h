#ifndef sulcus_geometry_point_supports_h
#define sulcus_geometry_point_supports_h

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <utility>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Point supports that remove the rigid-body motion of a free body without
   * constraining its deformation: the statically determinate 3-2-1 (2D:
   * 2-1) supports, each at the mesh vertex nearest to a target point. Under
   * a self-equilibrated load (growth) their reactions vanish, which the
   * `support_reaction` statistic checks.
   *
   * The vertex chosen for a target is kept while it exists, so that
   * adaptive refinement (which may create a vertex nearer to the target)
   * does not move a support onto a vertex that has already moved.
   */
  template <int dim>
  class PointSupports
  {
  public:
    /** @p length_scale sets the tolerance of vertex matching. */
    explicit PointSupports(double length_scale = 1.);

    void
    set_length_scale(double length_scale);

    /**
     * Constrain the displacement components @p components to zero at the
     * vertex nearest to @p target (the same vertex on every rank).
     */
    void
    fix(const DoFHandler<dim>           &dof_handler,
        const Point<dim>                &target,
        const std::vector<unsigned int> &components,
        AffineConstraints<double>       &constraints);

  private:
    /** The vertex for @p target: chosen once, replaced only when gone. */
    Point<dim>
    pinned_vertex(const DoFHandler<dim> &dof_handler, const Point<dim> &target);

    double length;
    /** Targets and the vertices chosen for them. */
    std::vector<std::pair<Point<dim>, Point<dim>>> pins;
  };
} // namespace sulcus

#endif
