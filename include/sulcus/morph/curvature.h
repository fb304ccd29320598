#ifndef sulcus_morph_curvature_h
#define sulcus_morph_curvature_h

#include <deal.II/base/tensor.h>

#include <sulcus/surface/triangle_mesh.h>

#include <string>
#include <vector>

namespace sulcus
{
  /**
   * How per-vertex curvature is estimated.
   *
   * - jet2, jet3: least-squares fit of a height function of degree 2 or 3
   *   over a neighbourhood, in the tangent frame of the vertex normal, and
   *   the Weingarten map of the fitted graph at the vertex (Cazals and
   *   Pouget 2005). They converge on irregular meshes (observed orders in
   *   doc/morphometry.md) because they do not rely on the mesh's angles.
   * - cotangent: the discrete operators of Meyer et al. (2003), mean
   *   curvature from the cotangent Laplacian of the position and Gaussian
   *   curvature from the angle deficit, both over the mixed Voronoi area.
   *   Exact in the limit only on meshes with regular valence; kept to
   *   compare. It gives no principal directions.
   */
  enum class CurvatureMethod
  {
    jet2,
    jet3,
    cotangent
  };

  /** Parses "jet2", "jet3", "cotangent"; throws InputError otherwise. */
  CurvatureMethod
  parse_curvature_method(const std::string &name);

  std::string
  curvature_method_name(CurvatureMethod method);

  struct CurvatureOptions
  {
    CurvatureMethod method = CurvatureMethod::jet3;
    /** Neighbourhood of the fit in edge rings (jet methods). */
    unsigned int rings = 3;
    /** If > 0, the neighbourhood is this radius in surface units instead. */
    double radius = 0;
  };

  /**
   * Per-vertex curvature, convex-positive: on a sphere with outward normals
   * H = 1/R > 0, at gyral crowns SI > 0. k1 >= k2.
   */
  struct CurvatureField
  {
    std::vector<double> mean, gauss, k1, k2;
    /** Principal directions (unit, tangent); empty for cotangent. */
    std::vector<dealii::Tensor<1, 3>> direction1, direction2;
    /**
     * Vertices where no curvature could be estimated (no jet fits even
     * after widening the neighbourhood and lowering the degree, or no area
     * for the cotangent formulas); they get H = K = 0.
     */
    unsigned int reduced_fits = 0;

    double
    shape_index(const unsigned int v) const;

    double
    curvedness(const unsigned int v) const;
  };

  /**
   * Shape index SI = (2/pi) atan(H / sqrt(H^2 - K)) (Koenderink and van
   * Doorn 1992; Eq. 2 of the paper), evaluated as atan2 with
   * max(H^2 - K, 0) so that umbilics give +-1 and flat points 0.
   */
  double
  shape_index(double mean, double gauss);

  CurvatureField
  estimate_curvature(const TriangleMesh &mesh, const CurvatureOptions &options);
} // namespace sulcus

#endif
