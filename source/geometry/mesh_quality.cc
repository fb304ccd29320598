#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria_base.h>

#include <sulcus/geometry/mesh_quality.h>

#include <limits>
#include <sstream>

namespace sulcus
{
  template <int dim>
  double
  scaled_jacobian(
    const std::array<Point<dim>, GeometryInfo<dim>::vertices_per_cell> &corners)
  {
    double worst = std::numeric_limits<double>::max();
    for (unsigned int v = 0; v < corners.size(); ++v)
    {
      Tensor<2, dim> edges;
      double         lengths = 1.;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const unsigned int   w = v ^ (1u << d);
        const Tensor<1, dim> e
          = (v & (1u << d)) ? corners[v] - corners[w] : corners[w] - corners[v];
        edges[d] = e;
        lengths *= e.norm();
      }
      worst = std::min(worst, determinant(edges) / lengths);
    }
    return worst;
  }



  void
  MeshQuality::print(std::ostream &out, const double thickness) const
  {
    // Six digits, whatever the stream's precision: the volume is compared
    // with that of the input tetrahedra, printed so by the import report.
    std::ostringstream volume_text;
    volume_text.precision(6);
    volume_text << volume;
    out << "mesh quality: " << n_cells << " active cells, " << n_surface_faces
        << " faces on the outer surface, volume " << volume_text.str() << "\n"
        << "mesh quality: scaled Jacobian " << min_scaled_jacobian << " to "
        << max_scaled_jacobian << " (worst cell at " << worst_cell_centre
        << "), largest aspect ratio " << max_aspect_ratio << "\n"
        << "mesh quality: surface cells " << min_surface_face_size << " to "
        << max_surface_face_size << " wide, at most " << max_surface_cell_depth
        << " deep: at least " << thickness / max_surface_cell_depth
        << " cells across the initial thickness " << thickness << std::endl;
  }



  template <int dim>
  MeshQuality
  compute_mesh_quality(const Triangulation<dim>           &tria,
                       const std::set<types::boundary_id> &outer_ids)
  {
    MeshQuality q;
    double      min_j = std::numeric_limits<double>::max(), max_j = -min_j;
    double     max_aspect = 0., min_face = min_j, max_face = 0., max_depth = 0.;
    Point<dim> worst;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        ++q.n_cells;
        q.volume += cell->measure();
        std::array<Point<dim>, GeometryInfo<dim>::vertices_per_cell> corners;
        for (const unsigned int v : cell->vertex_indices())
          corners[v] = cell->vertex(v);
        const double j = scaled_jacobian<dim>(corners);
        if (j < min_j)
        {
          min_j = j;
          worst = cell->center();
        }
        max_j          = std::max(max_j, j);
        double longest = 0., shortest = std::numeric_limits<double>::max();
        for (const unsigned int l : cell->line_indices())
        {
          const double length = cell->line(l)->diameter();
          longest             = std::max(longest, length);
          shortest            = std::min(shortest, length);
        }
        max_aspect = std::max(max_aspect, longest / shortest);
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && outer_ids.count(cell->face(f)->boundary_id()) > 0)
          {
            ++q.n_surface_faces;
            const double size = cell->face(f)->diameter();
            min_face          = std::min(min_face, size);
            max_face          = std::max(max_face, size);
            max_depth
              = std::max(max_depth, cell->measure() / cell->face(f)->measure());
          }
      }

    MPI_Comm comm = MPI_COMM_SELF;
    if (const auto *p
        = dynamic_cast<const parallel::TriangulationBase<dim> *>(&tria))
      comm = p->get_communicator();
    q.n_cells         = Utilities::MPI::sum(q.n_cells, comm);
    q.n_surface_faces = Utilities::MPI::sum(q.n_surface_faces, comm);
    q.volume          = Utilities::MPI::sum(q.volume, comm);
    // The worst cell's centre comes from the rank that has it.
    const auto minimum        = Utilities::MPI::min_max_avg(min_j, comm);
    q.min_scaled_jacobian     = minimum.min;
    const unsigned int owner  = minimum.min_index;
    const Point<dim>   centre = Utilities::MPI::broadcast(comm, worst, owner);
    for (unsigned int d = 0; d < dim; ++d)
      q.worst_cell_centre[d] = centre[d];
    q.max_scaled_jacobian    = Utilities::MPI::max(max_j, comm);
    q.max_aspect_ratio       = Utilities::MPI::max(max_aspect, comm);
    q.min_surface_face_size  = Utilities::MPI::min(min_face, comm);
    q.max_surface_face_size  = Utilities::MPI::max(max_face, comm);
    q.max_surface_cell_depth = Utilities::MPI::max(max_depth, comm);
    return q;
  }



  template double
  scaled_jacobian<2>(const std::array<Point<2>, 4> &);
  template double
  scaled_jacobian<3>(const std::array<Point<3>, 8> &);
  template MeshQuality
  compute_mesh_quality(const Triangulation<2> &,
                       const std::set<types::boundary_id> &);
  template MeshQuality
  compute_mesh_quality(const Triangulation<3> &,
                       const std::set<types::boundary_id> &);
} // namespace sulcus
