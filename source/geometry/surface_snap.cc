#include <deal.II/base/mpi.h>

#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/geometry/surface_snap.h>

#include <map>
#include <set>

namespace sulcus
{
  namespace
  {
    template <typename CellIterator>
    double
    cell_quality(const CellIterator &cell)
    {
      std::array<Point<3>, 8> corners;
      for (const unsigned int v : cell->vertex_indices())
        corners[v] = cell->vertex(v);
      return scaled_jacobian<3>(corners);
    }
  } // namespace



  SurfaceSnap::SurfaceSnap(std::shared_ptr<const SurfaceDistance<3>> surface,
                           const bool                                skip_plane,
                           const unsigned int                        axis,
                           const double                              position)
      : input(std::move(surface))
      , skip_plane(skip_plane)
      , axis(axis)
      , position(position)
  {
  }



  const SurfaceDistance<3> &
  SurfaceSnap::surface() const
  {
    return *input;
  }



  SnapStatistics
  SurfaceSnap::snap(parallel::distributed::Triangulation<3> &tria,
                    const types::boundary_id                 outer) const
  {
    using Cell = typename Triangulation<3>::active_cell_iterator;

    // The cells around each vertex (all of them are there, owned or ghost,
    // for a vertex of an owned cell), and the target of each vertex of an
    // owned cell's outer face. A vertex on the border of two ranks is
    // counted in the statistics by the lowest rank among the cells with an
    // outer face at it (every rank sees the same cells there), so that the
    // counts do not depend on the partition.
    std::map<unsigned int, std::vector<Cell>>   around;
    std::map<unsigned int, Point<3>>            target, original;
    std::map<unsigned int, types::subdomain_id> counted_by;
    for (const auto &cell : tria.active_cell_iterators())
      if (!cell->is_artificial())
      {
        for (const unsigned int v : cell->vertex_indices())
          around[cell->vertex_index(v)].push_back(cell);
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && cell->face(f)->boundary_id() == outer)
            for (const unsigned int v : cell->face(f)->vertex_indices())
            {
              const auto it = counted_by
                                .emplace(cell->face(f)->vertex_index(v),
                                         cell->subdomain_id())
                                .first;
              it->second = std::min(it->second, cell->subdomain_id());
            }
      }
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && cell->face(f)->boundary_id() == outer)
          {
            const auto   face = cell->face(f);
            Tensor<1, 3> normal
              = cross_product_3d(face->vertex(3) - face->vertex(0),
                                 face->vertex(2) - face->vertex(1));
            if (normal * (face->center() - cell->center()) < 0.)
              normal = -normal;
            for (const unsigned int v : face->vertex_indices())
            {
              const Point<3> &p = face->vertex(v);
              if (skip_plane && std::abs(p[axis] - position) < 1e-9)
                continue;
              const unsigned int i = face->vertex_index(v);
              if (target.count(i) == 0)
              {
                original[i] = p;
                target[i]   = input->closest_point(p, normal);
              }
            }
          }

    // The quality of the cells before, the bound they must keep.
    std::map<Cell, double> bound;
    for (const auto &[i, p] : target)
      for (const auto &cell : around[i])
        if (bound.count(cell) == 0)
          bound[cell] = std::min(0.25 * cell_quality(cell), 0.05);

    const auto place = [&](const unsigned int i, const Point<3> &p)
    {
      for (const auto &cell : around[i])
        for (const unsigned int v : cell->vertex_indices())
          if (cell->vertex_index(v) == i)
          {
            cell->vertex(v) = p;
            return;
          }
    };
    const auto keeps_bounds = [&](const unsigned int i)
    {
      for (const auto &cell : around[i])
        if (cell_quality(cell) < bound[cell])
          return false;
      return true;
    };

    // Whole moves first, then half, a quarter and an eighth of the way for
    // the vertices still short of the surface: a vertex whose whole move
    // spoils a cell gets as close as its cells allow, and the next
    // refinement, with smaller cells around it, tries the rest. In each
    // round, moves that spoil a cell on their own are dropped; then all are
    // made, and those of cells that their combination spoils are undone
    // (earlier rounds left every cell within its bound, so undoing this
    // round's moves always ends).
    std::map<unsigned int, Point<3>> position = original;
    std::set<unsigned int>           short_of_surface;
    for (const auto &[i, p] : target)
      short_of_surface.insert(i);
    for (const double fraction : {1., 0.5, 0.25, 0.125})
    {
      std::map<unsigned int, Point<3>> trial;
      for (const unsigned int i : short_of_surface)
      {
        const Point<3> p = position[i] + fraction * (target[i] - position[i]);
        place(i, p);
        if (keeps_bounds(i))
          trial[i] = p;
        place(i, position[i]);
      }
      for (const auto &[i, p] : trial)
        place(i, p);
      for (bool changed = true; changed;)
      {
        changed = false;
        for (const auto &[cell, minimum] : bound)
          if (cell_quality(cell) < minimum)
            for (const unsigned int v : cell->vertex_indices())
            {
              const unsigned int i = cell->vertex_index(v);
              if (trial.erase(i) > 0)
              {
                place(i, position[i]);
                changed = true;
              }
            }
      }
      for (const auto &[i, p] : trial)
      {
        position[i] = p;
        if (fraction == 1.)
          short_of_surface.erase(i);
      }
    }

    SnapStatistics result;
    for (const auto &[i, p] : target)
      if (counted_by[i] != tria.locally_owned_subdomain())
        continue;
      else if (short_of_surface.count(i) == 0)
        ++result.moved;
      else
      {
        if (position[i].distance(original[i]) > 0.)
          ++result.part_way;
        else
          ++result.held;
        result.largest_held_distance
          = std::max(result.largest_held_distance, p.distance(position[i]));
      }
    const MPI_Comm comm = tria.get_communicator();
    result.moved        = Utilities::MPI::sum(result.moved, comm);
    result.held         = Utilities::MPI::sum(result.held, comm);
    result.part_way     = Utilities::MPI::sum(result.part_way, comm);
    result.largest_held_distance
      = Utilities::MPI::max(result.largest_held_distance, comm);
    return result;
  }
} // namespace sulcus
