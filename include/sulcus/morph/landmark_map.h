#ifndef sulcus_morph_landmark_map_h
#define sulcus_morph_landmark_map_h

#include <sulcus/morph/disk_map.h>

#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  /**
   * Landmark curves, each a list of vertex numbers in order along the
   * curve (for instance the fundus of a major sulcus).
   */
  using LandmarkCurves = std::vector<std::vector<unsigned int>>;

  /**
   * Reads a landmark file: one curve per line, the vertex numbers of the
   * surface file (in the file's vertex order, the first numbered
   * @p base: 0, or 1 for files from MATLAB such as the paper's) separated
   * by blanks or commas; '#' starts a comment and blank lines are skipped.
   * The curves returned are 0-based. Throws InputError with FILE:LINE for
   * a number that is not a vertex of a surface of @p n_vertices vertices,
   * for text that is not a number, and for a file without curves.
   */
  LandmarkCurves
  read_landmark_file(const std::string &file,
                     unsigned int       n_vertices,
                     unsigned int       base = 0);

  /**
   * The vertices of @p mesh at the positions @p points[i] of the file's
   * landmark vertices: the repairs before a disk map renumber vertices and
   * may delete some, so landmarks follow their positions. @p max_shift
   * receives the largest distance to the vertex chosen (0 when every
   * landmark vertex survived). Boundary vertices are skipped: a landmark
   * on the circle cannot be moved by the registration.
   */
  LandmarkCurves
  locate_landmarks(const LandmarkCurves                &file_curves,
                   const std::vector<dealii::Point<3>> &points,
                   const TriangleMesh                  &mesh,
                   double                              &max_shift);

  /** A landmark vertex of the moving surface and where it must go. */
  struct LandmarkTarget
  {
    unsigned int vertex;
    Complex      target;
  };

  /**
   * Pairs curve k of @p a with curve k of @p b (the files must have the
   * same number of curves): each vertex of a's curve goes to the point of
   * b's curve, in b's disk @p zb, at the same fraction of the curve's
   * length on the surface. Vertices are pinned about every
   * @p pin_spacing of surface length along the curve (and at its ends);
   * the pins are returned. The landmark vertices between the pins, with
   * their targets, go to @p between: the registration does not hold them,
   * so their distance to the targets measures how well it matched the
   * curves (the pins themselves end at their targets by construction).
   */
  std::vector<LandmarkTarget>
  landmark_targets(const TriangleMesh          &a,
                   const LandmarkCurves        &curves_a,
                   const TriangleMesh          &b,
                   const LandmarkCurves        &curves_b,
                   const PlanarMap             &zb,
                   const std::string           &source,
                   double                       pin_spacing,
                   std::vector<LandmarkTarget> &between);

  /**
   * The disk automorphism that moves the points @p z[vertex] closest to
   * their targets in the least-squares sense: Nelder-Mead over the rotation
   * and the centre (parameterised to stay inside the disk) from eight
   * starting angles.
   */
  DiskAutomorphism
  fit_disk_automorphism(const PlanarMap                   &z,
                        const std::vector<LandmarkTarget> &targets);

  struct RegistrationOptions
  {
    unsigned int max_iterations = 300;
    /** Stop when the mean change of mu is below this and nothing is flipped. */
    double tolerance = 1e-3;
    /** Passes of vertex-face averaging applied to mu each iteration. */
    unsigned int smoothing_passes = 1;
    /** |mu| is capped here, which keeps the map a diffeomorphism. */
    double mu_cap = 0.7;
  };

  struct Registration
  {
    /** The moving surface's vertices in the fixed surface's disk. */
    PlanarMap z;
    /** The rough alignment by a disk automorphism. */
    DiskAutomorphism alignment;
    /**
     * Mean disk distances of the pins to their targets before and after
     * the rough alignment, and of the landmark vertices between the pins
     * at the end (NaN if there are none).
     */
    double landmark_error_initial = 0, landmark_error_aligned = 0,
           landmark_error   = 0;
    unsigned int iterations = 0, flips = 0, untangled_vertices = 0;
    double       mean_abs_mu = 0, max_abs_mu = 0;
    double       seconds = 0;
  };

  /**
   * Landmark-matching quasi-conformal registration of the disk map @p z of
   * @p mesh onto the landmark targets: first the disk automorphism that
   * fits the landmarks best in the least-squares sense (Nelder-Mead over
   * rotation and centre from eight starting angles), then the iterations
   * of the linear Beltrami solver (as in FLASH, Choi, Lam and Lui 2015):
   * a thin-plate spline warp as the first mu, then solve for the map with
   * Beltrami coefficient mu that sends the
   * landmarks to their targets and keeps the boundary on the circle,
   * compute the coefficient of the result, smooth it and cap |mu|, and
   * repeat until mu settles and no triangle is flipped. Landmark errors are
   * mean distances in the disk: of the pins before alignment and after it,
   * and of the unpinned landmark vertices @p between at the end.
   * @p aligned_domain receives the moving disk after the rough alignment.
   */
  Registration
  register_landmarks(const TriangleMesh                &mesh,
                     const PlanarMap                   &z,
                     const std::vector<LandmarkTarget> &targets,
                     const std::vector<LandmarkTarget> &between,
                     const RegistrationOptions         &options,
                     PlanarMap                         &aligned_domain);
} // namespace sulcus

#endif
