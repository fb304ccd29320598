#ifndef sulcus_morph_analytic_surface_h
#define sulcus_morph_analytic_surface_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <sulcus/surface/surface_mesh.h>

#include <string>

namespace sulcus
{
  /**
   * How a test mesh of an analytic surface is built.
   * - regular: subdivided icosahedron (sphere, ellipsoid) or a uniform
   *   parameter grid (torus, cylinder): valence 6 almost everywhere;
   * - jittered: the regular mesh with every vertex moved tangentially by a
   *   random fraction of its shortest edge and projected back;
   * - marching: marching tetrahedra of the implicit function on a Cartesian
   *   grid, which gives the irregular valences (3 to 10) and slivers of
   *   marching-cubes MRI reconstructions.
   */
  enum class TestMeshKind
  {
    regular,
    jittered,
    marching
  };

  TestMeshKind
  parse_test_mesh_kind(const std::string &name);

  /**
   * A surface with known curvature, given as the zero set of an implicit
   * function F (negative inside): the unit sphere, the ellipsoid with
   * semi-axes 1, 0.8, 0.6, the torus with radii 1 and 0.4, and the open
   * cylinder of radius 1 between z = -1 and 1 (SI = 1/2 on it). Used to
   * measure curvature estimators (sulcus-morph accuracy) and for benchmark
   * meshes of any size (sulcus-morph sample).
   */
  class AnalyticSurface
  {
  public:
    /** "sphere", "ellipsoid", "torus" or "cylinder". */
    explicit AnalyticSurface(const std::string &name);

    const std::string &
    name() const
    {
      return shape;
    }

    /** Whether the surface has a boundary (the cylinder). */
    bool
    open() const
    {
      return shape == "cylinder";
    }

    double
    value(const dealii::Point<3> &p) const;

    dealii::Tensor<1, 3>
    gradient(const dealii::Point<3> &p) const;

    dealii::Tensor<2, 3>
    hessian(const dealii::Point<3> &p) const;

    /** Move @p p onto F = 0 along the gradient (Newton). */
    dealii::Point<3>
    project(const dealii::Point<3> &p) const;

    /**
     * Exact convex-positive mean and Gaussian curvature at a point of the
     * surface, from the gradient g and Hessian A of F:
     * H = (|g|^2 tr A - g.A.g) / (2|g|^3), K = g.adj(A).g / |g|^4.
     */
    std::pair<double, double>
    curvature(const dealii::Point<3> &p) const;

    /**
     * A mesh of refinement @p level (mesh size halves per level) of the
     * given kind; @p jitter is the fraction of the shortest edge by which a
     * jittered mesh moves its vertices, @p seed its random seed.
     */
    SurfaceMesh
    mesh(TestMeshKind kind,
         unsigned int level,
         double       jitter = 0.3,
         unsigned int seed   = 1) const;

  private:
    SurfaceMesh
    regular_mesh(unsigned int level) const;

    SurfaceMesh
    marching_mesh(unsigned int level) const;

    void
    jitter_vertices(SurfaceMesh &mesh, double jitter, unsigned int seed) const;

    std::string shape;
  };
} // namespace sulcus

#endif
