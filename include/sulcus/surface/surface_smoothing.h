#ifndef sulcus_surface_surface_smoothing_h
#define sulcus_surface_surface_smoothing_h

#include <deal.II/base/point.h>

#include <array>
#include <vector>

namespace sulcus
{
  /** Which umbrella smoothing smooth_vertices() applies. */
  enum class Smoothing
  {
    /**
     * Half a step to the mean of the neighbours per pass: removes the
     * roughness and shrinks the surface with it.
     */
    laplacian,
    /**
     * Taubin's λ|μ pair per pass (λ = 0.5, μ = −0.53): the shrinking step
     * is undone by a slightly larger inflating one, so wavelengths of a
     * few edges are damped while the shape and the volume stay. This is
     * what removes the voxel terraces of a marching-cubes MRI surface
     * without closing its sulci.
     */
    taubin
  };

  /**
   * Move the vertices @p x of the triangles @p triangles by @p passes
   * passes of the umbrella operator (uniform weights over the vertices
   * that share an edge): x_v ← x_v + f Σ_w (x_w − x_v) / n_v. A vertex
   * without neighbours stays where it is.
   */
  void
  smooth_vertices(std::vector<dealii::Point<3>>                  &x,
                  const std::vector<std::array<unsigned int, 3>> &triangles,
                  unsigned int                                    passes,
                  Smoothing                                       kind);
} // namespace sulcus

#endif
