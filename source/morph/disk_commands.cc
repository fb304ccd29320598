#include <sulcus/base/input_error.h>
#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/disk_commands.h>
#include <sulcus/morph/disk_map.h>
#include <sulcus/morph/disk_topology.h>
#include <sulcus/morph/landmark_map.h>
#include <sulcus/morph/similarity.h>
#include <sulcus/morph/surface_render.h>
#include <sulcus/morph/vertex_field_output.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

namespace sulcus
{
  namespace
  {
    using namespace command_tools;

    /**
     * Options of the subcommands that map surfaces to the disk (functions,
     * not globals: surface_flags lives in another file, whose static
     * initialisation may come later).
     */
    std::set<std::string>
    disk_flags()
    {
      return with(surface_flags, {"--no-area-correction"});
    }

    std::set<std::string>
    disk_options(const std::set<std::string> &more)
    {
      return with(with(surface_options, {"--cut", "--map", "--iterations"}),
                  more);
    }

    unsigned int
    parse_axis(const std::string &name, const std::string &option)
    {
      if (name != "x" && name != "y" && name != "z")
        throw InputError("<command line>",
                         0,
                         option + " needs the axis x, y or z, not '" + name
                           + "'");
      return name[0] - 'x';
    }

    /** A surface made a disk for mapping, and what was changed. */
    struct PreparedDisk
    {
      std::unique_ptr<TriangleMesh> mesh;
      /** The vertices of the file (after mirroring), for landmarks. */
      std::vector<dealii::Point<3>> file_points;
      std::vector<std::string>      notes;
      std::map<std::string, double> seconds;
    };

    /**
     * Where a closed surface is cut open: along @p axis, the slab of
     * @p fraction of the extent at the maximum (@p at_max) or minimum side
     * is removed. "auto" takes the axis of smallest extent and the side with
     * more surface area close to its extreme (the flat medial wall of a
     * hemisphere, not its convex lateral side).
     */
    std::tuple<unsigned int, bool, double>
    choose_cut(const std::string &spec, const TriangleMesh &mesh)
    {
      const auto box = mesh.bounding_box();
      if (spec == "auto")
      {
        unsigned int axis = 0;
        for (unsigned int d = 1; d < 3; ++d)
          if (box.second[d] - box.first[d] < box.second[axis] - box.first[axis])
            axis = d;
        const double extent   = box.second[axis] - box.first[axis];
        double       near_min = 0, near_max = 0;
        for (unsigned int f = 0; f < mesh.n_faces(); ++f)
        {
          const auto  &t = mesh.face(f);
          const double c = (mesh.vertex(t[0])[axis] + mesh.vertex(t[1])[axis]
                            + mesh.vertex(t[2])[axis])
                           / 3;
          const double a = mesh.face_area_normal(f).norm();
          if (c < box.first[axis] + 0.05 * extent)
            near_min += a;
          if (c > box.second[axis] - 0.05 * extent)
            near_max += a;
        }
        return {axis, near_max >= near_min, 0.1};
      }
      // AXIS:min|max:FRACTION
      const auto first = spec.find(':'), second = spec.rfind(':');
      const auto bad = [&]()
      {
        return InputError("<command line>",
                          0,
                          "--cut needs auto, none or AXIS:min|max:FRACTION "
                          "(e.g. y:max:0.1), not '"
                            + spec + "'");
      };
      if (first == std::string::npos || first == second)
        throw bad();
      const std::string axis = spec.substr(0, first),
                        side = spec.substr(first + 1, second - first - 1);
      char        *end       = nullptr;
      const double fraction  = std::strtod(spec.c_str() + second + 1, &end);
      if ((side != "min" && side != "max") || *end != '\0'
          || !(fraction > 0 && fraction < 1))
        throw bad();
      return {parse_axis(axis, "--cut"), side == "max", fraction};
    }

    /** Drops triangles whose boundary vertex has no other face, repeatedly. */
    SurfaceMesh
    remove_ears(SurfaceMesh        surface,
                const std::string &source,
                unsigned int      &removed)
    {
      TriangleMesh::Options keep;
      keep.orient_outwards = false;
      for (;;)
      {
        const TriangleMesh mesh(surface, source, keep);
        std::vector<char>  drop(mesh.n_faces(), 0);
        bool               any = false;
        for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        {
          const auto [first, last] = mesh.vertex_faces(v);
          if (mesh.on_boundary(v) && last - first == 1)
            drop[*first] = any = true;
        }
        surface = {mesh.vertices(), {}};
        for (unsigned int f = 0; f < mesh.n_faces(); ++f)
          if (!drop[f])
            surface.triangles.push_back(mesh.face(f));
          else
            ++removed;
        if (!any)
          return surface;
      }
    }

    PreparedDisk
    prepare_disk(const CommandLine &cl,
                 const std::string &file,
                 const std::string &mirror = "")
    {
      PreparedDisk p;
      auto         start   = Clock::now();
      SurfaceMesh  surface = read_surface(file);
      if (!mirror.empty())
      {
        const unsigned int axis = parse_axis(mirror, "--mirror-b");
        for (auto &x : surface.vertices)
          x[axis] = -x[axis];
        p.notes.push_back("mirrored along " + mirror);
      }
      p.file_points                   = surface.vertices;
      TriangleMesh::Options options   = mesh_options(cl);
      options.keep_largest_only       = true;
      const auto          loaded_mesh = checked_mesh(surface, file, options);
      const TriangleMesh &loaded      = *loaded_mesh;
      p.seconds["read"]               = seconds_since(start);

      start            = Clock::now();
      SurfaceMesh open = {loaded.vertices(), loaded.triangles()};
      if (loaded.closed())
      {
        const std::string spec = cl.value("--cut", "auto");
        if (spec == "none")
          throw InputError(file,
                           0,
                           "the surface is closed, so it has no disk map; "
                           "cut it open (--cut auto or AXIS:min|max:F, or "
                           "sulcus-morph hemisphere)");
        const auto [axis, at_max, fraction] = choose_cut(spec, loaded);
        const auto   box                    = loaded.bounding_box();
        const double extent = box.second[axis] - box.first[axis];
        const double plane  = at_max ? box.second[axis] - fraction * extent
                                     : box.first[axis] + fraction * extent;
        open                = cut_by_plane(open, axis, plane, at_max);
        std::ostringstream note;
        note << "closed surface opened by removing " << char('x' + axis)
             << (at_max ? " > " : " < ") << plane << " (" << fraction
             << " of the extent)";
        p.notes.push_back(note.str());
      }
      TriangleMesh::Options largest;
      largest.keep_largest_only   = true;
      largest.repair_non_manifold = true;
      const TriangleMesh cut(open, file, largest);
      DiskRepairReport   repair;
      unsigned int       ears = 0;
      SurfaceMesh        disk = remove_ears(make_disk(cut, repair), file, ears);
      for (const auto &n : repair.notes())
        p.notes.push_back(n);
      if (ears > 0)
        p.notes.push_back(std::to_string(ears)
                          + " boundary triangles with a single-face corner "
                            "removed");
      p.mesh = std::make_unique<TriangleMesh>(disk, file, largest);
      if (p.mesh->n_boundary_loops() != 1 || p.mesh->genus() != 0)
      {
        // Removing ears can split off or pinch; one more repair settles it.
        DiskRepairReport again;
        p.mesh = std::make_unique<TriangleMesh>(make_disk(*p.mesh, again),
                                                file,
                                                largest);
      }
      p.seconds["disk_repair"] = seconds_since(start);
      return p;
    }

    DiskMapOptions
    disk_map_options(const CommandLine &cl)
    {
      DiskMapOptions o;
      o.method          = parse_disk_map_method(cl.value("--map", "fast"));
      o.area_correction = !cl.has("--no-area-correction");
      o.max_iterations  = cl.integer("--iterations", o.max_iterations, 0, 100);
      return o;
    }

    JsonObject
    distortion_summary(const DiskMap &map, const DiskDistortion &d)
    {
      JsonObject j;
      j.add("mean_abs_angle_distortion_deg", d.mean_abs_angle_deg)
        .add("max_abs_angle_distortion_deg", d.max_abs_angle_deg)
        .add("mean_abs_mu", d.mean_abs_mu)
        .add("max_abs_mu", d.max_abs_mu)
        .add("flips", d.flips)
        .add("area_distortion_before", map.area_distortion_before)
        .add("area_distortion_after", map.area_distortion_after)
        .add("mobius_centre",
             std::vector<double>{map.mobius_centre.real(),
                                 map.mobius_centre.imag()})
        .add("mean_abs_mu_history", map.mean_abs_mu_history)
        .add("solver_unknowns", map.solver_unknowns)
        .add("untangled_vertices", map.untangled_vertices);
      return j;
    }

    /** The disk as a flat mesh (z = 0) with the surface's numbering. */
    TriangleMesh
    flat_disk(const TriangleMesh &mesh, const PlanarMap &z)
    {
      SurfaceMesh flat{{}, mesh.triangles()};
      for (const auto &w : z)
        flat.vertices.emplace_back(w.real(), w.imag(), 0.);
      TriangleMesh::Options keep;
      keep.orient_outwards = false;
      return TriangleMesh(flat, mesh.source(), keep);
    }

    /** A face field averaged to the vertices. */
    std::vector<double>
    to_vertices(const TriangleMesh        &mesh,
                const std::vector<double> &face_values)
    {
      std::vector<double> v(mesh.n_vertices(), 0.);
      for (unsigned int i = 0; i < mesh.n_vertices(); ++i)
      {
        const auto [first, last] = mesh.vertex_faces(i);
        for (auto f = first; f != last; ++f)
          v[i] += face_values[*f] / double(last - first);
      }
      return v;
    }

    void
    write_histograms(const std::string    &prefix,
                     const DiskDistortion &d,
                     const std::string    &title)
    {
      const Histogram angle = make_histogram(d.angle_error_deg, {}, 0, 30, 60);
      const Histogram area  = make_histogram(d.log_area_ratio, {}, -3, 3, 120);
      write_histogram_csv(angle, prefix + "-angle.csv");
      write_histogram_csv(area, prefix + "-area.csv");
      const bool plotted = plot_histograms_png({{"angle distortion", angle}},
                                               "|angle error| (degrees)",
                                               title,
                                               prefix + "-angle.png")
                           && plot_histograms_png({{"area distortion", area}},
                                                  "log(area ratio)",
                                                  title,
                                                  prefix + "-area.png");
      if (!plotted)
        std::cerr << "sulcus-morph: warning: gnuplot is not installed or "
                     "failed, no histogram PNG written"
                  << std::endl;
    }

    /**
     * The disk map as a mesh file (positions in the disk, the surface's
     * position as a vector field) and as a PNG coloured by SI, with curves.
     */
    void
    write_disk_outputs(
      const CommandLine                                &cl,
      const AnalysedSurface                            &s,
      const PlanarMap                                  &z,
      const DiskDistortion                             &d,
      const std::vector<std::vector<dealii::Point<3>>> &curves,
      const std::vector<std::pair<std::string, const std::vector<double> *>>
        &extra)
    {
      const TriangleMesh flat = flat_disk(*s.mesh, z);
      if (cl.has("--out"))
      {
        const auto abs_mu = to_vertices(*s.mesh, d.abs_mu);
        const auto area   = to_vertices(*s.mesh, d.log_area_ratio);
        std::vector<dealii::Tensor<1, 3>> position(s.mesh->n_vertices());
        for (unsigned int v = 0; v < s.mesh->n_vertices(); ++v)
          position[v] = s.mesh->vertex(v);
        VertexFields f;
        f.scalars = {{"SI", &s.shape_index},
                     {"H_rescaled", &s.rescaled},
                     {"abs_mu", &abs_mu},
                     {"log_area_ratio", &area}};
        f.scalars.insert(f.scalars.end(), extra.begin(), extra.end());
        f.vectors = {{"surface_position", &position}};
        write_vertex_fields(flat, f, cl.value("--out", ""));
      }
      if (cl.has("--png"))
      {
        RenderOptions r;
        r.view      = "-z";
        r.width     = 800;
        r.height    = 800;
        r.polylines = curves;
        render_surface_png(flat, s.shape_index, r, cl.value("--png", ""));
      }
    }

    /**
     * For a planar input whose boundary lies on the unit circle, the
     * conformal map to the disk is a disk automorphism: the largest distance
     * between the map and the best-fitting automorphism of the input
     * positions measures the map's error (negative when not applicable).
     */
    double
    planar_disk_residual(const TriangleMesh &mesh, const PlanarMap &z)
    {
      const auto box = mesh.bounding_box();
      if (box.second[2] - box.first[2] > 1e-12)
        return -1;
      std::vector<LandmarkTarget> targets;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const Complex input(mesh.vertex(v)[0], mesh.vertex(v)[1]);
        if (mesh.on_boundary(v) && std::abs(std::abs(input) - 1) > 1e-9)
          return -1;
        targets.push_back({v, input});
      }
      const DiskAutomorphism m     = fit_disk_automorphism(z, targets);
      double                 worst = 0;
      for (const auto &t : targets)
        worst = std::max(worst, std::abs(m(z[t.vertex]) - t.target));
      return worst;
    }

    /** A disk map with its analysis, as diskmap and similarity need it. */
    struct MappedSurface
    {
      PreparedDisk    prepared;
      AnalysedSurface analysed;
      DiskMap         map;
      DiskDistortion  distortion;
    };

    MappedSurface
    map_surface(const CommandLine &cl,
                const std::string &file,
                const std::string &mirror = "")
    {
      MappedSurface m;
      m.prepared = prepare_disk(cl, file, mirror);
      m.analysed = analyse(cl, std::move(m.prepared.mesh));
      m.analysed.seconds.insert(m.prepared.seconds.begin(),
                                m.prepared.seconds.end());
      for (const auto &n : m.prepared.notes)
        std::cerr << "sulcus-morph: warning: " << file << ": " << n
                  << std::endl;
      m.map        = compute_disk_map(*m.analysed.mesh, disk_map_options(cl));
      m.distortion = measure_distortion(*m.analysed.mesh, m.map.z);
      m.analysed.seconds["disk_map"]    = m.map.seconds_total;
      m.analysed.seconds["disk_solver"] = m.map.seconds_solver;
      m.analysed.seconds["mobius"]      = m.map.seconds_mobius;
      return m;
    }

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
  diskmap_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         disk_flags(),
                         disk_options({"--out", "--png", "--histograms"}));
    cl.expect_positional(
      1,
      "sulcus-morph diskmap IN [--out OUT.(vtu|ply|csv|off)] "
      "[--png PIC.png] [--histograms PREFIX] [--map "
      "fast|harmonic|tutte] [--no-area-correction] [--cut "
      "auto|none|AXIS:min|max:F]");
    const std::string file = cl.positional()[0];
    MappedSurface     m    = map_surface(cl, file);
    write_disk_outputs(cl, m.analysed, m.map.z, m.distortion, {}, {});
    if (cl.has("--histograms"))
      write_histograms(cl.value("--histograms", ""),
                       m.distortion,
                       file.substr(file.find_last_of('/') + 1));

    JsonObject j = mesh_summary(*m.analysed.mesh);
    j.add("repairs", m.prepared.notes)
      .add("map", cl.value("--map", "fast"))
      .add("area_correction", !cl.has("--no-area-correction"));
    j.merge(distortion_summary(m.map, m.distortion));
    const double residual = planar_disk_residual(*m.analysed.mesh, m.map.z);
    if (residual >= 0)
      j.add("planar_disk_mobius_residual", residual);
    add_timings(cl, m.analysed.seconds, j);
    report(cl, j);
    return 0;
  }



  int
  similarity_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         disk_flags(),
                         disk_options({"--landmarks-a",
                                       "--landmarks-b",
                                       "--pin-spacing",
                                       "--qc-iterations",
                                       "--qc-smoothing",
                                       "--qc-cap",
                                       "--field",
                                       "--mirror-b",
                                       "--interpolation",
                                       "--null-samples",
                                       "--seed",
                                       "--align-axis",
                                       "--align",
                                       "--out",
                                       "--png"}));
    cl.expect_positional(2,
                         "sulcus-morph similarity A B [--landmarks-a FA "
                         "--landmarks-b FB] [--field SI|Hrescaled] "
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

    const std::string &file_a = cl.positional()[0],
                      &file_b = cl.positional()[1];
    MappedSurface a           = map_surface(cl, file_a);
    MappedSurface b      = map_surface(cl, file_b, cl.value("--mirror-b", ""));
    const auto   &mesh_a = *a.analysed.mesh, &mesh_b = *b.analysed.mesh;

    PlanarMap      za = a.map.z, zb = b.map.z;
    JsonObject     registration;
    LandmarkCurves curves_a, curves_b;
    double         landmark_error = 0;
    if (cl.has("--landmarks-a"))
    {
      double shift_a = 0, shift_b = 0;
      curves_a
        = locate_landmarks(read_landmark_file(cl.value("--landmarks-a", ""),
                                              a.prepared.file_points.size()),
                           a.prepared.file_points,
                           mesh_a,
                           shift_a);
      curves_b
        = locate_landmarks(read_landmark_file(cl.value("--landmarks-b", ""),
                                              b.prepared.file_points.size()),
                           b.prepared.file_points,
                           mesh_b,
                           shift_b);
      // Pins about every --pin-spacing mean edge lengths (default 3).
      const double edge
        = mean_edge_length(mesh_a.vertices(), mesh_a.triangles());
      const auto targets
        = landmark_targets(mesh_a,
                           curves_a,
                           mesh_b,
                           curves_b,
                           zb,
                           cl.value("--landmarks-a", ""),
                           edge * cl.number("--pin-spacing", 3, 0, 1e6));
      RegistrationOptions qc;
      qc.max_iterations
        = cl.integer("--qc-iterations", qc.max_iterations, 0, 100000);
      qc.smoothing_passes
        = cl.integer("--qc-smoothing", qc.smoothing_passes, 0, 1000);
      qc.mu_cap = cl.number("--qc-cap", qc.mu_cap, 0, 0.999);
      PlanarMap          aligned;
      const Registration r
        = register_landmarks(mesh_a, za, targets, qc, aligned);
      za             = r.z;
      landmark_error = r.landmark_error;
      registration.add("landmark_vertices", unsigned(targets.size()))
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
    const SimilarityIndices s    = similarity_indices(ia, pulled);
    const SimilarityIndices null = null_baseline(
      locator, mesh_b.triangles(), ib, ia, za, interpolation, samples, seed);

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
      .add("null_p1", null.p1)
      .add("null_p2", null.p2)
      .add("null_pinf", null.pinf)
      .add("null_samples", samples)
      .add("landmark_error", landmark_error)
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
    return 0;
  }



  int
  perturb_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         {"--json", "--repair", "--keep-orientation"},
                         {"--out",
                          "--smooth",
                          "--noise",
                          "--seed",
                          "--subdivide",
                          "--min-component"});
    cl.expect_positional(1,
                         "sulcus-morph perturb IN --out OUT [--subdivide N] "
                         "[--smooth N] [--noise A]");
    if (!cl.has("--out"))
      throw InputError("<command line>", 0, "perturb needs --out FILE");
    std::map<std::string, double> seconds;
    auto mesh = load_mesh(cl, cl.positional()[0], seconds);
    // 1-to-4 midpoint subdivision first (large test surfaces of a real
    // shape), the new vertices on the straight edges.
    for (unsigned int level = 0, n = cl.integer("--subdivide", 0, 0, 6);
         level < n;
         ++level)
    {
      SurfaceMesh finer{mesh->vertices(), {}};
      std::map<std::pair<unsigned int, unsigned int>, unsigned int> midpoint;
      const auto middle = [&](unsigned int a, unsigned int b)
      {
        const auto key = std::minmax(a, b);
        const auto it  = midpoint.find(key);
        if (it != midpoint.end())
          return it->second;
        finer.vertices.push_back(0.5 * (mesh->vertex(a) + mesh->vertex(b)));
        return midpoint[key] = finer.vertices.size() - 1;
      };
      for (const auto &t : mesh->triangles())
      {
        const unsigned int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]),
                           ca = middle(t[2], t[0]);
        finer.triangles.push_back({{t[0], ab, ca}});
        finer.triangles.push_back({{ab, t[1], bc}});
        finer.triangles.push_back({{ca, bc, t[2]}});
        finer.triangles.push_back({{ab, bc, ca}});
      }
      TriangleMesh::Options keep;
      keep.orient_outwards = false;
      mesh = std::make_unique<TriangleMesh>(finer, mesh->source(), keep);
    }
    // Laplacian smoothing with half steps (the umbrella operator), then
    // noise along the vertex normal, a fraction of the mean edge length.
    std::vector<dealii::Point<3>> x = mesh->vertices();
    for (unsigned int pass = 0, n = cl.integer("--smooth", 0, 0, 1000);
         pass < n;
         ++pass)
    {
      std::vector<dealii::Point<3>> next = x;
      for (unsigned int v = 0; v < mesh->n_vertices(); ++v)
      {
        const auto [first, last] = mesh->neighbours(v);
        dealii::Tensor<1, 3> mean;
        for (auto w = first; w != last; ++w)
          mean += x[*w] - x[v];
        next[v] += 0.5 * mean / double(last - first);
      }
      x = next;
    }
    const double noise = cl.number("--noise", 0, 0, 1);
    if (noise > 0)
    {
      std::vector<dealii::Tensor<1, 3>> normals;
      for (unsigned int v = 0; v < mesh->n_vertices(); ++v)
        normals.push_back(mesh->vertex_normal(v));
      add_normal_noise(x,
                       normals,
                       noise * mean_edge_length(x, mesh->triangles()),
                       cl.integer("--seed", 1, 0, 1u << 30));
    }
    TriangleMesh::Options keep;
    keep.orient_outwards = false;
    const TriangleMesh result({x, mesh->triangles()},
                              cl.value("--out", ""),
                              keep);
    write_vertex_fields(result, VertexFields(), cl.value("--out", ""));
    JsonObject j = mesh_summary(result);
    j.add("area", result.area()).add("area_before", mesh->area());
    report(cl, j);
    return 0;
  }
} // namespace sulcus
