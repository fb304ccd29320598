#include <sulcus/morph/curvature_accuracy.h>

#include <algorithm>
#include <cmath>

namespace sulcus
{
  CurvatureErrors
  curvature_errors(const AnalyticSurface  &surface,
                   const TriangleMesh     &mesh,
                   const CurvatureOptions &options)
  {
    const CurvatureField field = estimate_curvature(mesh, options);
    CurvatureErrors      e;
    e.n_vertices = mesh.n_vertices();
    for (unsigned int f = 0; f < mesh.n_faces(); ++f)
      for (unsigned int k = 0; k < 3; ++k)
        e.h += mesh.vertex(mesh.face(f)[k])
                 .distance(mesh.vertex(mesh.face(f)[(k + 1) % 3]));
    e.h /= 3. * mesh.n_faces();

    unsigned int n = 0;
    for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
    {
      const auto &p = mesh.vertex(v);
      if (surface.open() && std::abs(p[2]) >= 0.5)
        continue;
      const auto [H, K] = surface.curvature(p);
      const double dH   = std::abs(field.mean[v] - H);
      const double dK   = std::abs(field.gauss[v] - K);
      const double dSI  = std::abs(field.shape_index(v) - shape_index(H, K));
      e.mean_rms += dH * dH;
      e.gauss_rms += dK * dK;
      e.si_rms += dSI * dSI;
      e.mean_max  = std::max(e.mean_max, dH);
      e.gauss_max = std::max(e.gauss_max, dK);
      e.si_max    = std::max(e.si_max, dSI);
      ++n;
    }
    if (n == 0)
      return e;
    e.mean_rms  = std::sqrt(e.mean_rms / n);
    e.gauss_rms = std::sqrt(e.gauss_rms / n);
    e.si_rms    = std::sqrt(e.si_rms / n);
    return e;
  }
} // namespace sulcus
