#ifndef sulcus_morph_surface_statistics_h
#define sulcus_morph_surface_statistics_h

#include <sulcus/surface/triangle_mesh.h>

#include <string>
#include <vector>

namespace sulcus
{
  /**
   * How H is clipped before the rescaling of Eq. 3,
   * H~ = 2 (H - min H) / (max H - min H) - 1. Eq. 3 divides by the range,
   * so a few extreme vertices decide it; the paper's scripts clip H to
   * mean +- 1 sigma first. Written "none", "sigma:K" (mean +- K standard
   * deviations) or "percentile:P" (the P-th and (100-P)-th percentiles).
   */
  struct RescaleClip
  {
    enum class Kind
    {
      none,
      sigma,
      percentile
    };
    Kind   kind  = Kind::sigma;
    double value = 1;

    /** Parses the forms above; throws InputError otherwise. */
    static RescaleClip
    parse(const std::string &text);

    std::string
    to_string() const;
  };

  /** H clipped as @p clip says and rescaled to [-1, 1] (Eq. 3). */
  std::vector<double>
  rescaled_mean_curvature(const std::vector<double> &mean,
                          const RescaleClip         &clip);

  /** Fixed-width bins on [lo, hi]; values outside go to the end bins. */
  struct Histogram
  {
    double              lo, hi;
    std::vector<double> count;       // weighted counts
    std::vector<double> probability; // count / total weight

    double
    bin_lo(const unsigned int i) const
    {
      return lo + (hi - lo) * i / count.size();
    }

    double
    bin_hi(const unsigned int i) const
    {
      return lo + (hi - lo) * (i + 1) / count.size();
    }

    /** Centre of the most populated bin. */
    double
    mode() const;

    /**
     * Centres of local maxima of the histogram smoothed over
     * @p half_width bins on each side, highest first, at most @p n.
     */
    std::vector<double>
    peaks(unsigned int n, unsigned int half_width) const;
  };

  /**
   * Histogram of @p values with weights @p weights (empty: each value counts
   * one) in @p bins bins on [lo, hi].
   */
  Histogram
  make_histogram(const std::vector<double> &values,
                 const std::vector<double> &weights,
                 double                     lo,
                 double                     hi,
                 unsigned int               bins);

  /**
   * The paper's five shape classes by SI: sulcal pits [-1, -1/2), sulcal
   * saddles [-1/2, -b), saddles [-b, b], gyral saddles (b, 1/2], gyral nodes
   * (1/2, 1], with the saddle band b (default 1/8, Koenderink's saddle
   * class; b = 0 gives the four classes of doc/morphometry.md). Fractions of
   * the total weight.
   */
  struct ShapeClassFractions
  {
    double sulcal_pit = 0, sulcal_saddle = 0, saddle = 0, gyral_saddle = 0,
           gyral_node = 0;
  };

  ShapeClassFractions
  shape_class_fractions(const std::vector<double> &shape_index,
                        const std::vector<double> &weights,
                        double                     saddle_band);

  /**
   * The folding index FI = 1/(4π) Σ_v |κ_a| (|κ_a| - |κ_b|) A_v and the
   * intrinsic curvature index ICI = 1/(4π) Σ_v max(κ1 κ2, 0) A_v of Van
   * Essen and Drury (1997), as FreeSurfer's mris_curvature_stats reports
   * them: κ_a is the principal curvature of larger magnitude, A_v the
   * vertex area. Both are dimensionless: a sphere of any radius has FI = 0
   * and ICI = 1; a cylinder of length L and radius R has FI = L / (2R) and
   * ICI = 0; a torus of radii R > r has FI = π R / r - 2 and ICI = 1 (its
   * outer half maps onto the sphere once).
   */
  struct CurvatureIndices
  {
    double folding_index = 0, intrinsic_curvature_index = 0;
  };

  CurvatureIndices
  curvature_indices(const std::vector<double> &k1,
                    const std::vector<double> &k2,
                    const std::vector<double> &vertex_areas);

  /** The @p q-quantile (0..1) of @p values (copy sorted internally). */
  double
  quantile(std::vector<double> values, double q);

  /**
   * Global measures of a surface: area, enclosed volume (closed surfaces),
   * convex hull area, gyrification index (area / hull area) and the sulcal
   * depth of every vertex (distance to the hull boundary).
   */
  struct GlobalMeasures
  {
    double              area = 0, volume = 0, hull_area = 0;
    double              gyrification_index = 0;
    std::vector<double> sulcal_depth;
    /** The convex hull (for local measures such as the LGI). */
    std::vector<std::array<dealii::Point<3>, 3>> hull;
    /** Wall time of the hull and of the depth queries. */
    double hull_seconds = 0, depth_seconds = 0;
  };

  GlobalMeasures
  global_measures(const TriangleMesh &mesh);
} // namespace sulcus

#endif
