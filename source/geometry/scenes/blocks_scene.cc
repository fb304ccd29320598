#include <deal.II/base/function.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/geometry/sliding_sides.h>

#include <cmath>

namespace sulcus
{
  /**
   * `Scene/Type = blocks`: the patch test of contact. Two blocks of width
   * W and height H, one on top of the other with a gap g₀ between them, in
   * a channel: the bottom of the lower block and the top of the upper block
   * are clamped, all lateral sides slide (zero normal displacement). The
   * two facing sides are the outer (contact) surface. When the upper block
   * grows (for example isotropically, with a growth mask that keeps the
   * lower block from growing) it presses on the lower one through contact
   * alone, in a state of uniaxial strain whose contact pressure is known
   * from one dimension (doc/verification.md). Different numbers of cells
   * across the two blocks make the contact surfaces non-matching.
   */
  template <int dim>
  class BlocksScene : public Scene<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      prm.enter_subsection("Blocks");
      prm.declare_entry("Width", "1", Patterns::Double(0.), "W.");
      prm.declare_entry("Height", "1", Patterns::Double(0.), "H of each.");
      prm.declare_entry("Gap",
                        "0",
                        Patterns::Double(0.),
                        "g₀ between the blocks at the start.");
      prm.declare_entry("Lower cells across",
                        "4",
                        Patterns::Integer(1),
                        "Cells across the width of the lower block.");
      prm.declare_entry("Upper cells across",
                        "4",
                        Patterns::Integer(1),
                        "Cells across the width of the upper block (a "
                        "different number makes the interface "
                        "non-matching).");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Scene");
      prm.enter_subsection("Blocks");
      width    = prm.get_double("Width");
      height   = prm.get_double("Height");
      gap      = prm.get_double("Gap");
      cells[0] = prm.get_integer("Lower cells across");
      cells[1] = prm.get_integer("Upper cells across");
      prm.leave_subsection();
      prm.leave_subsection();
      if (!(width > 0. && height > 0.))
        throw InputError("Scene/Blocks/Height",
                         "the blocks need a positive width and height");
    }

    void
    create_coarse_mesh(parallel::distributed::Triangulation<dim> &tria) override
    {
      // The two blocks as one coarse mesh whose facing sides keep their own
      // vertices (so that the blocks are two bodies even at zero gap).
      std::vector<Point<dim>>    vertices;
      std::vector<CellData<dim>> all_cells;
      for (unsigned int b = 0; b < 2; ++b)
      {
        Triangulation<dim>        block;
        std::vector<unsigned int> reps(dim, cells[b]);
        Point<dim>                lo, hi;
        for (unsigned int d = 0; d + 1 < dim; ++d)
          hi[d] = width;
        lo[dim - 1] = b == 0 ? -height : gap;
        hi[dim - 1] = b == 0 ? 0. : gap + height;
        GridGenerator::subdivided_hyper_rectangle(block, reps, lo, hi);
        const unsigned int offset = vertices.size();
        vertices.insert(vertices.end(),
                        block.get_vertices().begin(),
                        block.get_vertices().end());
        for (const auto &cell : block.active_cell_iterators())
        {
          CellData<dim> data(cell->n_vertices());
          for (const unsigned int v : cell->vertex_indices())
            data.vertices[v] = offset + cell->vertex_index(v);
          all_cells.push_back(data);
        }
      }
      tria.create_triangulation(vertices, all_cells, SubCellData());

      // Boundary ids by position: the clamped bottom and top, the sliding
      // sides, the two facing sides as the outer (contact) surface.
      const double tolerance = 1e-9 * height;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
          {
            const Point<dim> c    = cell->face(f)->center();
            const double     y    = c[dim - 1];
            auto             face = cell->face(f);
            face->set_boundary_id(BoundaryId::outer);
            if (std::abs(y + height) < tolerance
                || std::abs(y - gap - height) < tolerance)
              face->set_boundary_id(BoundaryId::bottom);
            for (unsigned int d = 0; d + 1 < dim; ++d)
              for (const unsigned int side : {0u, 1u})
                if (std::abs(c[d] - side * width) < tolerance)
                  face->set_boundary_id(BoundaryId::side_first + 2 * d + side);
          }
    }

    void
    add_displacement_constraints(
      const DoFHandler<dim>     &dof_handler,
      AffineConstraints<double> &constraints) override
    {
      VectorTools::interpolate_boundary_values(dof_handler,
                                               BoundaryId::bottom,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               constraints);
      constrain_sliding_sides(dof_handler, constraints);
    }

    double
    length_scale() const override
    {
      return height;
    }

    bool
    has_closed_surface() const override
    {
      return false;
    }

  private:
    double       width    = 1.;
    double       height   = 1.;
    double       gap      = 0.;
    unsigned int cells[2] = {4, 4};
  };
} // namespace sulcus

SULCUS_REGISTER_SCENE(sulcus::BlocksScene,
                      "blocks",
                      "two blocks in a channel, the upper pressing on the "
                      "lower through contact: the patch test of contact "
                      "(subsection Blocks).")
