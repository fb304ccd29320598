// sulcus-morph similarity: s_p of two surfaces through their disk maps,
// registered by landmarks or aligned by axis and position.

#include <sulcus/base/input_error.h>
#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/disk_commands.h>
#include <sulcus/morph/disk_map.h>
#include <sulcus/morph/landmark_map.h>
#include <sulcus/morph/similarity.h>

#include "disk_command_tools.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace sulcus
{
  namespace
  {
    using namespace command_tools;
    using namespace disk_command_tools;

    /**
     * Without landmarks, each disk is turned so that the coordinate
     * @p axis of the surface increases towards +1 in the disk: the rotation
     * then follows the brains' common orientation, not their fields.
     */
    void
    orient_by_axis(const TriangleMesh &mesh, PlanarMap &z, unsigned int axis)
    {
      double mean = 0;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        mean += mesh.vertex(v)[axis] / mesh.n_vertices();
      Complex direction = 0;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        direction += (mesh.vertex(v)[axis] - mean) * z[v];
      if (std::abs(direction) > 0)
        for (auto &w : z)
          w *= std::conj(direction) / std::abs(direction);
    }

    /**
     * Position alignment without landmarks: surfaces in a common frame
     * (a remeshed or smoothed copy, two hemispheres with one mirrored,
     * a simulation against its initial brain) have corresponding points
     * close in space. B's bounding box is mapped onto A's (per axis), up to
     * 2000 vertices of A are paired with their nearest vertex of B, and A's
     * disk is moved by the disk automorphism that best sends each onto its
     * partner's disk position. Returns the mean disk distance left.
     */
    double
    align_by_position(const TriangleMesh          &a,
                      PlanarMap                   &za,
                      const TriangleMesh          &b,
                      const PlanarMap             &zb,
                      std::vector<LandmarkTarget> &pairs,
                      const unsigned int           n_pairs)
    {
      const auto box_a = a.bounding_box(), box_b = b.bounding_box();
      const auto to_a = [&](const dealii::Point<3> &p)
      {
        dealii::Point<3> q;
        for (unsigned int d = 0; d < 3; ++d)
        {
          const double wb = box_b.second[d] - box_b.first[d],
                       wa = box_a.second[d] - box_a.first[d];
          q[d]            = box_a.first[d]
                 + (wb > 0 ? (p[d] - box_b.first[d]) / wb * wa : 0.5 * wa);
        }
        return q;
      };
      // Buckets of B's vertices, about two per cell.
      const double extent = std::max({box_a.second[0] - box_a.first[0],
                                      box_a.second[1] - box_a.first[1],
                                      box_a.second[2] - box_a.first[2],
                                      1e-300});
      const double cell = extent / std::max(1., std::cbrt(b.n_vertices() / 2.));
      std::map<std::array<int, 3>, std::vector<unsigned int>> buckets;
      const auto key = [&](const dealii::Point<3> &p)
      {
        return std::array<int, 3>{
          {int(std::floor((p[0] - box_a.first[0]) / cell)),
           int(std::floor((p[1] - box_a.first[1]) / cell)),
           int(std::floor((p[2] - box_a.first[2]) / cell))}};
      };
      std::vector<dealii::Point<3>> moved(b.n_vertices());
      for (unsigned int v = 0; v < b.n_vertices(); ++v)
        buckets[key(moved[v] = to_a(b.vertex(v)))].push_back(v);
      const auto nearest = [&](const dealii::Point<3> &p)
      {
        const auto   k      = key(p);
        unsigned int best   = 0;
        double       best_d = 1e300;
        for (int r = 0;; ++r)
        {
          for (int i = -r; i <= r; ++i)
            for (int j = -r; j <= r; ++j)
              for (int l = -r; l <= r; ++l)
              {
                if (std::max({std::abs(i), std::abs(j), std::abs(l)}) != r)
                  continue;
                const auto it = buckets.find({{k[0] + i, k[1] + j, k[2] + l}});
                if (it == buckets.end())
                  continue;
                for (const unsigned int v : it->second)
                  if (moved[v].distance_square(p) < best_d)
                    best_d = moved[v].distance_square(p), best = v;
              }
          if (best_d < 1e300 && std::sqrt(best_d) <= r * cell)
            return best;
          if (r > 1000)
            return best;
        }
      };
      pairs.clear();
      const unsigned int stride = std::max(1u, a.n_vertices() / n_pairs);
      for (unsigned int v = 0; v < a.n_vertices(); v += stride)
        if (!a.on_boundary(v))
          pairs.push_back({v, zb[nearest(a.vertex(v))]});
      const DiskAutomorphism m = fit_disk_automorphism(za, pairs);
      for (auto &w : za)
        w = m(w);
      double left = 0;
      for (const auto &p : pairs)
        left += std::abs(za[p.vertex] - p.target) / pairs.size();
      return left;
    }

    /**
     * Where each index of @p s stands in its null distribution @p samples
     * (see significance()); @p mean receives the null means.
     */
    JsonObject
    null_summary(const SimilarityIndices              &s,
                 const std::vector<SimilarityIndices> &samples,
                 SimilarityIndices                    &mean)
    {
      JsonObject summary;
      for (const auto &[name, member] :
           {std::pair{"s_p1", &SimilarityIndices::p1},
            std::pair{"s_p2", &SimilarityIndices::p2},
            std::pair{"s_pinf", &SimilarityIndices::pinf},
            std::pair{"r", &SimilarityIndices::r}})
      {
        std::vector<double> values;
        for (const auto &sample : samples)
          values.push_back(sample.*member);
        const Significance t = significance(s.*member, values);
        mean.*member         = t.mean;
        JsonObject entry;
        entry.add("null_sd", t.sd)
          .add("z", t.z)
          .add("excess", t.excess)
          .add("p_value", t.p_value);
        summary.add(name, entry);
      }
      return summary;
    }

    /** What a landmark registration needs besides the two disks. */
    struct LandmarkSetting
    {
      LandmarkCurves      curves_a, curves_b;
      std::string         source;
      double              pin_spacing = 0;
      RegistrationOptions options;
    };

    /**
     * The landmark null: each of B's landmark curves turned about the disk
     * centre by its own random angle, A registered onto the scrambled
     * curves, and the indices of the result against B's field. The
     * registration warps A as hard as it does for the real landmarks, but
     * towards places that do not correspond, so s above this distribution
     * is owed to the landmarks' correspondence and not to the warp.
     * @p folded counts the registrations left with flipped triangles.
     */
    std::vector<SimilarityIndices>
    landmark_null(const LandmarkSetting     &setting,
                  const TriangleMesh        &mesh_a,
                  const PlanarMap           &za,
                  const std::vector<double> &field_a,
                  const TriangleMesh        &mesh_b,
                  const PlanarMap           &zb,
                  const std::vector<double> &field_b,
                  const PlanarLocator       &locator,
                  const Interpolation        interpolation,
                  const unsigned int         samples,
                  const unsigned int         seed,
                  unsigned int              &folded)
    {
      std::mt19937                           random(seed + 104729);
      std::uniform_real_distribution<double> angle(0, 2 * M_PI);
      std::vector<SimilarityIndices>         null;
      folded = 0;
      for (unsigned int k = 0; k < samples; ++k)
      {
        PlanarMap scrambled = zb;
        for (const auto &curve : setting.curves_b)
        {
          const Complex turn = std::polar(1., angle(random));
          for (const unsigned int v : curve)
            scrambled[v] = zb[v] * turn;
        }
        std::vector<LandmarkTarget> between;
        const auto                  targets = landmark_targets(mesh_a,
                                              setting.curves_a,
                                              mesh_b,
                                              setting.curves_b,
                                              scrambled,
                                              setting.source,
                                              setting.pin_spacing,
                                              between);
        PlanarMap                   aligned;
        const Registration          r = register_landmarks(
          mesh_a, za, targets, between, setting.options, aligned);
        folded += r.flips > 0 ? 1 : 0;
        null.push_back(similarity_indices(field_a,
                                          interpolate_field(locator,
                                                            mesh_b.triangles(),
                                                            field_b,
                                                            r.z,
                                                            interpolation)));
      }
      return null;
    }

    std::vector<std::vector<dealii::Point<3>>>
    curves_in_disk(const LandmarkCurves &curves, const PlanarMap &z)
    {
      std::vector<std::vector<dealii::Point<3>>> lines;
      for (const auto &c : curves)
      {
        lines.emplace_back();
        for (const unsigned int v : c)
          lines.back().emplace_back(z[v].real(), z[v].imag(), 0.);
      }
      return lines;
    }
  } // namespace



  int
  similarity_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         disk_flags(),
                         disk_options({"--landmarks-a",
                                       "--landmarks-b",
                                       "--landmark-base",
                                       "--pin-spacing",
                                       "--qc-iterations",
                                       "--qc-smoothing",
                                       "--qc-cap",
                                       "--field",
                                       "--mirror-b",
                                       "--interpolation",
                                       "--null-samples",
                                       "--landmark-null",
                                       "--seed",
                                       "--align-axis",
                                       "--align",
                                       "--out",
                                       "--png"}));
    cl.expect_positional(2,
                         "sulcus-morph similarity A B [--landmarks-a FA "
                         "--landmarks-b FB [--landmark-base 0|1]] [--field "
                         "SI|Hrescaled] "
                         "[--mirror-b x|y|z] [--interpolation "
                         "barycentric|nearest]");
    const std::string field = cl.value("--field", "SI");
    if (field != "SI" && field != "Hrescaled")
      throw InputError("<command line>",
                       0,
                       "--field must be SI or Hrescaled (fields in [-1, 1]), "
                       "not '"
                         + field + "'");
    if (cl.has("--landmarks-a") != cl.has("--landmarks-b"))
      throw InputError("<command line>",
                       0,
                       "landmarks need both --landmarks-a and --landmarks-b");
    const Interpolation interpolation
      = parse_interpolation(cl.value("--interpolation", "barycentric"));
    const unsigned int samples = cl.integer("--null-samples", 16, 1, 10000);
    const unsigned int seed    = cl.integer("--seed", 1, 0, 1u << 30);
    const unsigned int landmark_samples
      = cl.integer("--landmark-null", 8, 0, 10000);

    const std::string &file_a = cl.positional()[0],
                      &file_b = cl.positional()[1];
    MappedSurface a           = map_surface(cl, file_a);
    MappedSurface b      = map_surface(cl, file_b, cl.value("--mirror-b", ""));
    const auto   &mesh_a = *a.analysed.mesh, &mesh_b = *b.analysed.mesh;

    PlanarMap       za = a.map.z, zb = b.map.z;
    JsonObject      registration;
    LandmarkSetting landmarks;
    LandmarkCurves &curves_a        = landmarks.curves_a,
                   &curves_b        = landmarks.curves_b;
    unsigned int registration_flips = 0, registration_iterations = 0;
    if (cl.has("--landmarks-a"))
    {
      // Files from MATLAB number vertices from 1 (the paper's do).
      const unsigned int base    = cl.integer("--landmark-base", 0, 0, 1);
      double             shift_a = 0, shift_b = 0;
      curves_a
        = locate_landmarks(read_landmark_file(cl.value("--landmarks-a", ""),
                                              a.prepared.file_points.size(),
                                              base),
                           a.prepared.file_points,
                           mesh_a,
                           shift_a);
      curves_b
        = locate_landmarks(read_landmark_file(cl.value("--landmarks-b", ""),
                                              b.prepared.file_points.size(),
                                              base),
                           b.prepared.file_points,
                           mesh_b,
                           shift_b);
      // Pins about every --pin-spacing mean edge lengths (default 3).
      const double edge
        = mean_edge_length(mesh_a.vertices(), mesh_a.triangles());
      landmarks.source      = cl.value("--landmarks-a", "");
      landmarks.pin_spacing = edge * cl.number("--pin-spacing", 3, 0, 1e6);
      std::vector<LandmarkTarget> between;
      const auto                  targets = landmark_targets(mesh_a,
                                            curves_a,
                                            mesh_b,
                                            curves_b,
                                            zb,
                                            landmarks.source,
                                            landmarks.pin_spacing,
                                            between);
      RegistrationOptions        &qc      = landmarks.options;
      qc.max_iterations
        = cl.integer("--qc-iterations", qc.max_iterations, 0, 100000);
      qc.smoothing_passes
        = cl.integer("--qc-smoothing", qc.smoothing_passes, 0, 1000);
      qc.mu_cap = cl.number("--qc-cap", qc.mu_cap, 0, 0.999);
      PlanarMap          aligned;
      const Registration r
        = register_landmarks(mesh_a, za, targets, between, qc, aligned);
      za                      = r.z;
      registration_flips      = r.flips;
      registration_iterations = r.iterations;
      registration.add("landmark_vertices", unsigned(targets.size()))
        .add("unpinned_landmark_vertices", unsigned(between.size()))
        .add("landmark_error", r.landmark_error)
        .add("landmark_shift", std::max(shift_a, shift_b))
        .add("landmark_error_initial", r.landmark_error_initial)
        .add("landmark_error_aligned", r.landmark_error_aligned)
        .add("iterations", r.iterations)
        .add("flips", r.flips)
        .add("untangled_vertices", r.untangled_vertices)
        .add("mean_abs_mu", r.mean_abs_mu)
        .add("max_abs_mu", r.max_abs_mu);
      a.analysed.seconds["registration"] = r.seconds;
    }
    else
    {
      // Both disks turned by the long axis first (that alone is the
      // "axis" alignment), then A moved onto B by position ("position",
      // the default).
      const auto   box  = mesh_a.bounding_box();
      unsigned int axis = 0;
      for (unsigned int d = 1; d < 3; ++d)
        if (box.second[d] - box.first[d] > box.second[axis] - box.first[axis])
          axis = d;
      if (cl.has("--align-axis"))
        axis = parse_axis(cl.value("--align-axis", ""), "--align-axis");
      orient_by_axis(mesh_a, za, axis);
      orient_by_axis(mesh_b, zb, axis);
      const std::string align = cl.value("--align", "position");
      if (align != "position" && align != "axis")
        throw InputError("<command line>",
                         0,
                         "--align must be position or axis, not '" + align
                           + "'");
      registration.add("align", align)
        .add("align_axis", std::string(1, char('x' + axis)));
      std::vector<LandmarkTarget> pairs;
      if (align == "position")
        registration.add(
          "position_misfit",
          align_by_position(mesh_a, za, mesh_b, zb, pairs, 2000));
    }

    const PlanarLocator locator(mesh_b.triangles(), zb);
    const auto         &ia = field_values(a.analysed, field);
    const auto         &ib = field_values(b.analysed, field);
    const auto          pulled
      = interpolate_field(locator, mesh_b.triangles(), ib, za, interpolation);
    const SimilarityIndices s = similarity_indices(ia, pulled);
    // The spin test of each index: its null distribution and where s is.
    SimilarityIndices null;
    const JsonObject  spin_test = null_summary(
      s,
      null_samples(
        locator, mesh_b.triangles(), ib, ia, za, interpolation, samples, seed),
      null);
    JsonObject landmark_test;
    const bool has_landmark_null
      = cl.has("--landmarks-a") && landmark_samples > 0;
    if (has_landmark_null)
    {
      const auto        start  = Clock::now();
      unsigned int      folded = 0;
      SimilarityIndices mean;
      // The scrambled curves get the real registration's iterations: the
      // same warp, towards the wrong places (they would not converge).
      landmarks.options.max_iterations = std::max(1u, registration_iterations);
      landmark_test                    = null_summary(s,
                                   landmark_null(landmarks,
                                                 mesh_a,
                                                 a.map.z,
                                                 ia,
                                                 mesh_b,
                                                 zb,
                                                 ib,
                                                 locator,
                                                 interpolation,
                                                 landmark_samples,
                                                 seed,
                                                 folded),
                                   mean);
      landmark_test.add("samples", landmark_samples)
        .add("null_p1", mean.p1)
        .add("null_r", mean.r)
        .add("folded_registrations", folded);
      a.analysed.seconds["landmark_null"] = seconds_since(start);
    }

    std::vector<double> difference(ia.size());
    for (std::size_t v = 0; v < ia.size(); ++v)
      difference[v] = ia[v] - pulled[v];
    auto lines = curves_in_disk(curves_a, za);
    for (const auto &c : curves_in_disk(curves_b, zb))
      lines.push_back(c);
    write_disk_outputs(cl,
                       a.analysed,
                       za,
                       a.distortion,
                       lines,
                       {{"B_" + field, &pulled}, {"difference", &difference}});

    JsonObject j;
    j.add("field", field)
      .add("interpolation", cl.value("--interpolation", "barycentric"))
      .add("n_vertices_a", mesh_a.n_vertices())
      .add("n_vertices_b", mesh_b.n_vertices())
      .add("repairs_a", a.prepared.notes)
      .add("repairs_b", b.prepared.notes)
      .add("s_p1", s.p1)
      .add("s_p2", s.p2)
      .add("s_pinf", s.pinf)
      .add("r", s.r)
      .add("null_r", null.r)
      .add("null_p1", null.p1)
      .add("null_p2", null.p2)
      .add("null_pinf", null.pinf)
      .add("null_samples", samples)
      .add("spin_test", spin_test);
    if (has_landmark_null)
      j.add("landmark_null", landmark_test);
    j.add("distribution_distance", distribution_distance(ia, ib))
      .add("registration", registration)
      .add("disk_a", distortion_summary(a.map, a.distortion))
      .add("disk_b", distortion_summary(b.map, b.distortion));
    std::map<std::string, double> seconds;
    for (const auto &[k, v] : a.analysed.seconds)
      seconds[k + "_a"] = v;
    for (const auto &[k, v] : b.analysed.seconds)
      seconds[k + "_b"] = v;
    add_timings(cl, seconds, j);
    report(cl, j);
    return fold_exit_code(file_a + " and " + file_b,
                          a.distortion.flips + b.distortion.flips
                            + registration_flips);
  }
} // namespace sulcus
