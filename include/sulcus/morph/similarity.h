#ifndef sulcus_morph_similarity_h
#define sulcus_morph_similarity_h

#include <sulcus/morph/disk_map.h>

#include <string>
#include <vector>

namespace sulcus
{
  /**
   * Finds the triangle of a planar mesh that contains a point, through a
   * uniform grid of buckets over the mesh's bounding box (about one
   * triangle per bucket). A point outside every triangle (the disk's
   * polygonal boundary lies inside the circle) gets the nearest one, with
   * barycentric coordinates clamped onto it.
   */
  class PlanarLocator
  {
  public:
    PlanarLocator(const Triangles &faces, const PlanarMap &z);

    /** Triangle and barycentric coordinates at @p p. */
    std::pair<unsigned int, std::array<double, 3>>
    locate(const Complex &p) const;

  private:
    const Triangles          &faces;
    const PlanarMap          &z;
    Complex                   lower;
    double                    cell;
    unsigned int              nx, ny;
    std::vector<unsigned int> start, items;

    /** Barycentric coordinates and squared distance to face @p f. */
    double
    distance_to(unsigned int           f,
                const Complex         &p,
                std::array<double, 3> &l) const;
  };

  enum class Interpolation
  {
    barycentric,
    nearest
  };

  Interpolation
  parse_interpolation(const std::string &name);

  /**
   * The field of the second surface (vertex values @p field on its disk
   * @p z) at the points @p at: linear in the containing triangle, or the
   * value of its nearest corner.
   */
  std::vector<double>
  interpolate_field(const PlanarLocator       &locator,
                    const Triangles           &faces,
                    const std::vector<double> &field,
                    const PlanarMap           &at,
                    Interpolation              interpolation);

  /**
   * s_p = 1 - ||a - b||_p / (2 m^(1/p)) for p = 1, 2 and infinity, and the
   * Pearson correlation r of a and b. The s_p of two fields in [-1, 1] are
   * high by chance when both are bimodal; r is 0 for unrelated fields
   * whatever their distributions, so it discriminates where s_p cannot.
   */
  struct SimilarityIndices
  {
    double p1 = 0, p2 = 0, pinf = 0, r = 0;
  };

  /** Eq. (4) of Yin et al. for fields with values in [-1, 1]. */
  SimilarityIndices
  similarity_indices(const std::vector<double> &a,
                     const std::vector<double> &b);

  /**
   * The spin test's null distribution: the same indices with the second
   * map turned by random rotations of the disk, half of them also
   * reflected (z -> conj z), one entry per sample: what two fields with
   * the same distributions and the same spatial autocorrelation, but no
   * correspondence, score (Alexander-Bloch et al. 2018 on the sphere).
   */
  std::vector<SimilarityIndices>
  null_samples(const PlanarLocator       &locator,
               const Triangles           &faces,
               const std::vector<double> &field_b,
               const std::vector<double> &field_a,
               const PlanarMap           &at,
               Interpolation              interpolation,
               unsigned int               samples,
               unsigned int               seed);

  /**
   * How far an index s stands above its null distribution: the null mean
   * and standard deviation, z = (s - mean) / sd, the excess over chance
   * (s - mean) / (1 - mean) (0 at chance, 1 for identical fields) and the
   * one-sided empirical p-value (1 + #{null >= s}) / (1 + N), whose
   * smallest value is 1 / (1 + N).
   */
  struct Significance
  {
    double mean = 0, sd = 0, z = 0, excess = 0, p_value = 1;
  };

  Significance
  significance(double value, const std::vector<double> &null);

  /**
   * The Wasserstein-1 (earth mover's) distance between the distributions of
   * the values @p a and @p b, each value weighing 1/size:
   * the integral of |F_a - F_b| over the values. It needs no
   * correspondence between the surfaces at all (it compares, e.g., their
   * SI histograms), so it is the measure to set beside s_p where the disk
   * maps cannot be trusted to pair like with like: 0 for the same
   * distribution, at most 2 for fields in [-1, 1].
   */
  double
  distribution_distance(std::vector<double> a, std::vector<double> b);

} // namespace sulcus

#endif
