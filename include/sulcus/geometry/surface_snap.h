#ifndef sulcus_geometry_surface_snap_h
#define sulcus_geometry_surface_snap_h

#include <deal.II/distributed/tria.h>

#include <sulcus/geometry/surface_distance.h>

#include <memory>

namespace sulcus
{
  /** What SurfaceSnap::snap() did, over all MPI ranks (each vertex once). */
  struct SnapStatistics
  {
    unsigned long long moved = 0;
    /** Moved only part of the way: the whole move would spoil a cell. */
    unsigned long long part_way = 0;
    /** Left where they were: any move tried would spoil a cell. */
    unsigned long long held = 0;
    /** Largest distance of a vertex short of the surface from its target. */
    double largest_held_distance = 0.;
  };

  /**
   * Keeps the outer boundary of an imported brain on the input surface as
   * the mesh is refined. The mesh itself is refined flat; afterwards every
   * vertex of an outer boundary face is moved to the closest point of the
   * input surface on the side the face looks to (a thin sheet of tissue has
   * both sides close).
   *
   * Why not a projecting Manifold: where the tetrahedra left flat cells
   * along the surface, and at the bottom of the interhemispheric fissure,
   * a projected new point can land beyond the opposite face of its thin
   * cell; with a manifold there is no way back, and refinement of the
   * 23-week human brain inverted a few hundred cells. Here a move is kept
   * only if no cell around the vertex gets a scaled Jacobian below a
   * quarter of what it had (and below 0.05); moves are decided all at once
   * against the unmoved mesh and undone cell by cell where their
   * combination spoils a cell, so the result does not depend on the
   * vertex numbering, which differs between MPI ranks. A vertex whose
   * whole move is undone then tries half, a quarter and an eighth of the
   * remaining way (the same rules in each round): it ends as close to the
   * surface as its cells allow, and each later refinement tries again, so
   * the distance of the boundary from the input surface keeps falling
   * where a whole move would invert a thin cell.
   */
  class SurfaceSnap
  {
  public:
    /**
     * @p surface is the input surface; vertices on the plane
     * x_axis = position (the cut face of a half brain) stay if
     * @p skip_plane.
     */
    SurfaceSnap(std::shared_ptr<const SurfaceDistance<3>> surface,
                bool                                      skip_plane,
                unsigned int                              axis,
                double                                    position);

    /** Snap the vertices of the faces with id @p outer of owned cells. */
    SnapStatistics
    snap(parallel::distributed::Triangulation<3> &tria,
         types::boundary_id                       outer) const;

    const SurfaceDistance<3> &
    surface() const;

  private:
    std::shared_ptr<const SurfaceDistance<3>> input;
    bool                                      skip_plane;
    unsigned int                              axis;
    double                                    position;
  };
} // namespace sulcus

#endif
