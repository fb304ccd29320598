#ifndef sulcus_model_vertex_mask_h
#define sulcus_model_vertex_mask_h

#include <deal.II/base/point.h>
#include <deal.II/numerics/rtree.h>

#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class GrowthLaw;
  template <int dim>
  class Scene;

  /**
   * A growth mask given at the vertices of an imported brain's surface
   * file (`Growth/Growth mask data`, doc/theory.md "Non-growing regions"):
   * a label of the regions that do not grow, such as the medial wall, as
   * neuroimaging tools write them (FreeSurfer curv, GIfTI).
   *
   * The files are read and checked against the vertex count of the
   * surface file when the model is made, so that a wrong file stops the
   * run before anything grows. Once the stage's mesh exists, place() puts
   * the vertices where the mesh is (the import's normalisation and the
   * stage's placement). A material point takes the value at the vertex
   * nearest to its closest point on the outer surface: the whole cortical
   * column under a labelled patch shares its label, since a label marks
   * the cortex there and not a depth.
   */
  template <int dim>
  class VertexMask
  {
  public:
    /**
     * Read the mask data that @p growth names (nothing if none) for the
     * vertices of @p scene's input file. InputErrors name the file and
     * what does not fit (a built-in scene, a volume mesh, another vertex
     * count, an unknown field).
     */
    void
    read(const GrowthLaw<dim> &growth, const Scene<dim> &scene);

    /** Put the vertices into the mesh of @p scene (after its placement). */
    void
    place(const Scene<dim> &scene);

    /** Whether there is mask data. */
    bool
    active() const;

    /** The value, clipped to [0, 1], at the vertex nearest to @p x. */
    double
    value(const Point<dim> &x) const;

  private:
    using Leaf = std::pair<Point<dim>, unsigned int>;

    std::vector<Point<dim>> file_vertices;
    std::vector<double>     values;
    RTree<Leaf>             tree;
  };
} // namespace sulcus

#endif
