#ifndef sulcus_morph_disk_map_h
#define sulcus_morph_disk_map_h

#include <deal.II/base/point.h>

#include <sulcus/morph/fixed_pattern_solver.h>
#include <sulcus/surface/triangle_mesh.h>

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace sulcus
{
  using Complex   = std::complex<double>;
  using Triangles = std::vector<std::array<unsigned int, 3>>;
  /** A planar map: one complex position per vertex. */
  using PlanarMap = std::vector<Complex>;

  /**
   * The Beltrami coefficient mu = f_zbar / f_z of the piecewise linear map
   * from the planar triangles @p domain to the surface triangles
   * @p target, face by face, computed from the pulled-back metric
   * E, F, G as (E - G + 2iF) / (E + G + 2 sqrt(EG - F^2)), which equals
   * f_zbar / f_z for planar targets and needs no coordinates on the
   * surface. |mu| is the same for the map and its inverse, so this also
   * measures how far the map from the surface to the plane is from
   * conformal.
   */
  std::vector<Complex>
  beltrami_coefficients(const Triangles                     &faces,
                        const PlanarMap                     &domain,
                        const std::vector<dealii::Point<3>> &target);

  /**
   * mu = f_zbar / f_z of a map between two planar meshes, face by face.
   * Unlike the metric form above it keeps orientation: a flipped triangle
   * has |mu| > 1.
   */
  std::vector<Complex>
  beltrami_coefficients(const Triangles &faces,
                        const PlanarMap &domain,
                        const PlanarMap &target);

  /**
   * The face matrices of the linear Beltrami solver (Lui et al. 2013): the
   * P1 stiffness of div(A grad u) on the planar @p domain with
   * A = [(rho-1)^2 + tau^2, -2 tau; -2 tau, (1+rho)^2 + tau^2] / (1 - |mu|^2)
   * for mu = rho + i tau. Both coordinates of a map with Beltrami
   * coefficient mu solve this equation; mu = 0 gives the cotangent
   * Laplacian of the domain. |mu| is capped at @p mu_cap < 1.
   */
  std::vector<FaceMatrix>
  beltrami_face_matrices(const Triangles            &faces,
                         const PlanarMap            &domain,
                         const std::vector<Complex> &mu,
                         double                      mu_cap = 0.999);

  /** Cotangent Laplacian face matrices of a surface in 3D. */
  std::vector<FaceMatrix>
  cotangent_face_matrices(const Triangles                     &faces,
                          const std::vector<dealii::Point<3>> &points);

  /** Graph Laplacian face matrices (weight 1 per edge: Tutte's map). */
  std::vector<FaceMatrix>
  uniform_face_matrices(const Triangles &faces);

  /** Twice the signed area of a planar triangle. */
  double
  signed_area2(const Complex &a, const Complex &b, const Complex &c);

  /** z -> (z - a) / (1 - conj(a) z), an automorphism of the unit disk. */
  inline Complex
  disk_automorphism(const Complex &z, const Complex &a)
  {
    return (z - a) / (1. - std::conj(a) * z);
  }

  /** z -> exp(i rotation) (z - centre) / (1 - conj(centre) z). */
  struct DiskAutomorphism
  {
    Complex centre   = 0;
    double  rotation = 0;

    Complex
    operator()(const Complex &z) const
    {
      return std::polar(1., rotation) * disk_automorphism(z, centre);
    }
  };

  /** The disk maps sulcus can compute. */
  enum class DiskMapMethod
  {
    /** Fast disk conformal parameterisation (Choi and Lui 2015). */
    fast,
    /** Harmonic map with the boundary on the circle by arc length. */
    harmonic,
    /** Tutte's barycentric map: no flips, but not conformal. */
    tutte
  };

  DiskMapMethod
  parse_disk_map_method(const std::string &name);

  struct DiskMapOptions
  {
    DiskMapMethod method = DiskMapMethod::fast;
    /** Möbius area correction (Choi et al. 2020) after the map. */
    bool area_correction = true;
    /** South-pole iterations of the fast method, and their tolerance. */
    unsigned int max_iterations = 5;
    double       tolerance      = 1e-5;
  };

  struct DiskMap
  {
    PlanarMap z;
    /** Mean |mu| after the initial map and after each iteration. */
    std::vector<double> mean_abs_mu_history;
    /** The Möbius centre of the area correction (0 if none). */
    Complex      mobius_centre          = 0;
    double       area_distortion_before = 0, area_distortion_after = 0;
    double       seconds_total = 0, seconds_solver = 0, seconds_mobius = 0;
    unsigned int solver_unknowns = 0;
    /** Most vertices placed again to untangle flipped triangles. */
    unsigned int untangled_vertices = 0;
  };

  /**
   * Maps a topological disk onto the unit disk. Checks the preconditions
   * first and throws InputError naming @p mesh's file if one fails: one
   * boundary loop and genus 0, no triangle of (nearly) zero area, no
   * boundary vertex with a single face (its triangle would have all three
   * corners on the circle).
   */
  DiskMap
  compute_disk_map(const TriangleMesh &mesh, const DiskMapOptions &options);

  /**
   * Untangles flipped triangles of the planar map @p z: folds in the
   * surface (where a hole was filled with a fan or a handle was cut) or
   * pinned landmarks can make a discrete map flip a few triangles. The
   * vertices of those triangles and their neighbours up to a few rings (one
   * more on each of eight attempts) are placed again by Tutte's barycentric
   * map, with the rest of the disk, the boundary and @p also_fixed kept;
   * this embeds the patch when its rim is star-shaped. If @p thorough, six
   * more attempts follow on round patches of the disk about each cluster of
   * flips (2, 3, 5, 9, 17 and 33 times its radius), whose rims are close to
   * circles however distorted the map is. Returns the number of vertices
   * placed again; @p solver_seconds grows by the time spent in the solver.
   */
  unsigned int
  untangle(const TriangleMesh              &mesh,
           PlanarMap                       &z,
           const std::vector<unsigned int> &also_fixed,
           double                          &solver_seconds,
           bool                             thorough = false);

  /** How far a map to the disk is from conformal and area preserving. */
  struct DiskDistortion
  {
    /** |angle in the disk - angle on the surface| per triangle corner. */
    std::vector<double> angle_error_deg;
    /** log of (disk area share / surface area share) per face. */
    std::vector<double> log_area_ratio;
    std::vector<double> abs_mu;
    double              mean_abs_angle_deg = 0, max_abs_angle_deg = 0;
    double              mean_abs_mu = 0, max_abs_mu = 0;
    double              area_distortion = 0;
    unsigned int        flips           = 0;
  };

  DiskDistortion
  measure_distortion(const TriangleMesh &mesh, const PlanarMap &z);

  /**
   * log(disk area share / surface area share) per face of the map @p z of
   * @p mesh (-1e3 for a face of zero area in the disk).
   */
  std::vector<double>
  log_area_ratios(const TriangleMesh &mesh, const PlanarMap &z);

  /** Mean |log area ratio| of the map @p z of @p mesh. */
  double
  area_distortion(const TriangleMesh &mesh, const PlanarMap &z);

  /** The faces whose signed area in @p z is not positive. */
  std::vector<unsigned int>
  flipped_faces(const Triangles &faces, const PlanarMap &z);

  /**
   * The faces of @p mesh that the map @p z squeezed below round-off around
   * its flipped faces: every face whose disk area is at most @p relative
   * times the mean in magnitude, connected (through shared vertices) to a
   * flipped face that small. A flipped face of full size is a fold of the
   * map and is not included. A conformal (or Tutte) map shrinks a part of the
   * surface that hangs on the rest through a narrow neck by a factor that grows
   * exponentially with the neck's length; once that factor passes the
   * precision of a double, the part's triangles collapse onto a point in
   * any order, and no untangling can place them. Such a part is not a
   * mapping error to hide but a region the disk cannot show: the commands
   * cut it off (and say so).
   */
  std::vector<unsigned int>
  squeezed_faces(const TriangleMesh &mesh,
                 const PlanarMap    &z,
                 double              relative = 1e-12);

  /**
   * The centre a of the disk automorphism that minimises the mean |log area
   * ratio| of @p z, found by Nelder-Mead from seven starts (the centre and a
   * ring of radius 0.5) on a subsample of at most 5000 faces, then polished
   * on all faces. a is parameterised as w / sqrt(1 + |w|^2), so every
   * iterate is inside the disk.
   */
  Complex
  optimal_area_mobius(const TriangleMesh &mesh, const PlanarMap &z);
} // namespace sulcus

#endif
