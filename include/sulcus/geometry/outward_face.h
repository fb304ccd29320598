#ifndef sulcus_geometry_outward_face_h
#define sulcus_geometry_outward_face_h

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <utility>

namespace sulcus
{
  using namespace dealii;

  /**
   * The vertices of face @p f of @p cell in an order whose right-hand
   * normal points out of the cell, in the reference configuration: the
   * segment (2D) or lexicographic quadrilateral 0 1 / 2 3 (3D) with the
   * first two (and last two) swapped when needed. The deformed surface
   * and the contact surface draw their faces this way, so that both agree
   * on which side of a face is outside.
   */
  template <typename CellIterator>
  std::array<
    unsigned int,
    GeometryInfo<CellIterator::AccessorType::dimension>::vertices_per_face>
  outward_face_vertices(const CellIterator &cell, const unsigned int f)
  {
    constexpr int dim  = CellIterator::AccessorType::dimension;
    const auto    face = cell->face(f);
    std::array<unsigned int, GeometryInfo<dim>::vertices_per_face> order;
    for (unsigned int v = 0; v < order.size(); ++v)
      order[v] = v;
    const Tensor<1, dim> out = face->center() - cell->center();
    bool                 flip;
    if constexpr (dim == 2)
    {
      const Tensor<1, 2> t = face->vertex(1) - face->vertex(0);
      flip                 = (t[1] * out[0] - t[0] * out[1]) < 0.;
    }
    else
      flip = cross_product_3d(face->vertex(1) - face->vertex(0),
                              face->vertex(3) - face->vertex(0))
               * out
             < 0.;
    if (flip)
    {
      std::swap(order[0], order[1]);
      if constexpr (dim == 3)
        std::swap(order[2], order[3]);
    }
    return order;
  }
} // namespace sulcus

#endif
