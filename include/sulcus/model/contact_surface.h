#ifndef sulcus_model_contact_surface_h
#define sulcus_model_contact_surface_h

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class Discretisation;

  /**
   * The outer surface of the body as the contact term sees it, replicated
   * on every MPI rank: its vertices (the mesh vertices of the faces with an
   * outer boundary id, Q1 nodes), their DoFs, reference positions, local
   * spacing and tributary measure, and its faces as simplices (segments in
   * 2D; each quadrilateral split into two triangles in 3D), oriented so that
   * their right-hand normal points out of the body. update() moves it to
   * the current configuration from the displacement.
   *
   * Every rank holds the whole surface (replicated, not a ghost layer):
   * a rank's slave vertices (those whose first DoF it owns) may touch any
   * face, and the surface is small against the volume (for N cells, about
   * N^(2/3)); at 10^6 faces it holds about 0.8 GB per rank
   * (doc/benchmarks.md, "Self-contact cost in 3D"), where a ghost layer
   * of the faces near a rank's own would be the next step.
   *
   * The constraints of the surface DoFs (hanging nodes of an adaptive mesh,
   * the supports) are replicated as well, so that a rank can condense a
   * contact contribution on DoFs it does not know (condense()).
   */
  template <int dim>
  class ContactSurface
  {
  public:
    /** A face: its vertices, oriented outwards. */
    using Face = std::array<unsigned int, dim>;

    /**
     * Collect the outer faces of the owned cells of @p discretisation
     * (boundary ids @p ids) from all ranks. Collective.
     */
    void
    reinit(const Discretisation<dim>          &discretisation,
           const std::set<types::boundary_id> &ids);

    /**
     * Move the vertices to the configuration of the displacement @p u (its
     * owned entries are read). Collective.
     */
    void
    update(const TrilinosWrappers::MPI::Vector &u);

    unsigned int
    n_vertices() const;

    unsigned int
    n_faces() const;

    const Face &
    face(unsigned int f) const;

    /** Faces that contain vertex @p v. */
    const std::vector<unsigned int> &
    faces_at(unsigned int v) const;

    /**
     * Faces that vertex @p v lies on in the reference configuration: those
     * that contain it and, for a hanging vertex of an adaptive mesh, the
     * coarser face on whose edge it sits (it stays there: its position is
     * the mean of that edge's ends). Sorted.
     */
    const std::vector<unsigned int> &
    faces_touching(unsigned int v) const;

    /** Whether faces @p f and @p g share a point (reference). */
    bool
    touch(unsigned int f, unsigned int g) const;

    /** Current and reference position of vertex @p v. */
    const Point<dim> &
    position(unsigned int v) const;
    const Point<dim> &
    reference(unsigned int v) const;

    /** DoF of component @p c of vertex @p v. */
    types::global_dof_index
    dof(unsigned int v, unsigned int c) const;

    /** Whether this rank is responsible for vertex @p v as a slave. */
    bool
    is_owned(unsigned int v) const;

    /**
     * Length of the shortest surface edge at @p v (reference): the skin
     * and the penalty scale with it, so that on a graded surface the skin
     * of a large cell does not reach the vertices of its small neighbours.
     */
    double
    spacing(unsigned int v) const;

    /**
     * The share of the surface measure of vertex @p v (reference): half of
     * each adjacent segment, a third of each adjacent triangle.
     */
    double
    tributary_measure(unsigned int v) const;

    /**
     * Give vertex @p v another spacing and tributary measure (those of an
     * earlier reference, see ContactTerm::keep_law_of()), until reinit().
     */
    void
    set_lengths(unsigned int v, double spacing, double measure);

    /**
     * Condense a local contribution on @p dofs through the replicated
     * constraints of the surface DoFs: a hanging DoF passes its share to
     * its parents, a DoF held by a homogeneous constraint drops out. On
     * return the three describe the same contribution on unconstrained DoFs.
     */
    void
    condense(std::vector<types::global_dof_index> &dofs,
             FullMatrix<double>                   &matrix,
             Vector<double>                       &vector) const;

    /** The unconstrained DoFs that @p dofs stand for (for the sparsity). */
    std::vector<types::global_dof_index>
    condensed_dofs(const std::vector<types::global_dof_index> &dofs) const;

  private:
    std::vector<Point<dim>>                               x;
    std::vector<Point<dim>>                               X;
    std::vector<std::array<types::global_dof_index, dim>> dofs_of;
    std::vector<char>                                     owned;
    std::vector<double>                                   spacing_of;
    std::vector<double>                                   measure_of;
    std::vector<Face>                                     faces;
    std::vector<std::vector<unsigned int>>                faces_of;
    std::vector<std::vector<unsigned int>>                touching_of;
    /** Constraint lines of surface DoFs: parents and weights. */
    std::map<types::global_dof_index,
             std::vector<std::pair<types::global_dof_index, double>>>
      constraint_lines;
    /** Vertices whose DoFs this rank owns (for update()). */
    std::vector<unsigned int> owned_vertices;
    MPI_Comm                  comm = MPI_COMM_SELF;
  };
} // namespace sulcus

#endif
