#ifndef sulcus_morph_curvature_accuracy_h
#define sulcus_morph_curvature_accuracy_h

#include <sulcus/morph/analytic_surface.h>
#include <sulcus/morph/curvature.h>

#include <vector>

namespace sulcus
{
  /**
   * Errors of a curvature estimator on one mesh of an analytic surface,
   * against the exact values at the vertices: root mean square and maximum
   * of |H - H_exact|, |K - K_exact| and |SI - SI_exact|. On the open
   * cylinder only vertices with |z| < 1/2 count, away from the rims where
   * neighbourhoods are one-sided. h is the mean edge length.
   */
  struct CurvatureErrors
  {
    unsigned int level = 0, n_vertices = 0;
    double       h  = 0;
    double mean_rms = 0, mean_max = 0, gauss_rms = 0, gauss_max = 0, si_rms = 0,
           si_max = 0;
  };

  CurvatureErrors
  curvature_errors(const AnalyticSurface  &surface,
                   const TriangleMesh     &mesh,
                   const CurvatureOptions &options);
} // namespace sulcus

#endif
