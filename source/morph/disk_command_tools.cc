// What the sulcus-morph subcommands diskmap and similarity share: making a
// surface a disk (cutting a closed one open, repairing the topology,
// removing ears), mapping it, and writing the map.

#include <sulcus/base/input_error.h>
#include <sulcus/morph/disk_topology.h>
#include <sulcus/morph/surface_render.h>
#include <sulcus/morph/vertex_field_output.h>

#include "disk_command_tools.h"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <tuple>

namespace sulcus
{
  namespace disk_command_tools
  {
    using namespace command_tools;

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



    namespace
    {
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
            if (box.second[d] - box.first[d]
                < box.second[axis] - box.first[axis])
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

      /** Drops triangles whose boundary vertex has no other face, repeatedly.
       */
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
        SurfaceMesh disk = remove_ears(make_disk(cut, repair), file, ears);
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

      /**
       * The disk @p mesh without its faces @p cut, made a disk again (the
       * hole the cut leaves is filled like any other hole), and the note
       * that says what went: the faces, their share of the area and where
       * they were. Null if the rest is no longer a disk.
       */
      std::unique_ptr<TriangleMesh>
      cut_off(const TriangleMesh              &mesh,
              const std::vector<unsigned int> &cut,
              const std::string               &file,
              std::string                     &note)
      {
        std::vector<char>    drop(mesh.n_faces(), 0);
        double               area = 0, total = 0;
        dealii::Tensor<1, 3> centre;
        const auto          &x = mesh.vertices();
        for (const unsigned int f : cut)
          drop[f] = 1;
        SurfaceMesh rest{x, {}};
        for (unsigned int f = 0; f < mesh.n_faces(); ++f)
        {
          const auto  &t = mesh.face(f);
          const double a = 0.5 * mesh.face_area_normal(f).norm();
          total += a;
          if (!drop[f])
            rest.triangles.push_back(t);
          else
          {
            area += a;
            centre += a / 3 * (x[t[0]] + x[t[1]] + x[t[2]]);
          }
        }
        TriangleMesh::Options largest;
        largest.keep_largest_only   = true;
        largest.repair_non_manifold = true;
        // As in prepare_disk(): if the part touched the boundary, the new
        // rim may have ears.
        DiskRepairReport   repair;
        unsigned int       ears = 0;
        const TriangleMesh holed(rest, file, largest);
        auto               disk = std::make_unique<TriangleMesh>(
          remove_ears(make_disk(holed, repair), file, ears), file, largest);
        if (disk->n_boundary_loops() != 1 || disk->genus() != 0)
          return nullptr;
        if (area > 0)
          centre /= area;
        std::ostringstream out;
        out << cut.size() << " faces (" << 100 * area / total
            << " % of the area) around (" << centre[0] << ", " << centre[1]
            << ", " << centre[2]
            << ") cut off and their hole filled: the disk map squeezed them "
               "below round-off (a part hanging on the rest through a "
               "narrow neck), so their triangles folded onto each other";
        note = out.str();
        return disk;
      }



      DiskMapOptions
      disk_map_options(const CommandLine &cl)
      {
        DiskMapOptions o;
        o.method          = parse_disk_map_method(cl.value("--map", "fast"));
        o.area_correction = !cl.has("--no-area-correction");
        o.max_iterations = cl.integer("--iterations", o.max_iterations, 0, 100);
        return o;
      }
    } // namespace



    MappedSurface
    map_surface(const CommandLine &cl,
                const std::string &file,
                const std::string &mirror)
    {
      MappedSurface m;
      m.prepared = prepare_disk(cl, file, mirror);
      for (const auto &n : m.prepared.notes)
        std::cerr << "sulcus-morph: warning: " << file << ": " << n
                  << std::endl;
      // A map that folds triangles even after untangling has squeezed a
      // part of the surface onto a point: cut that part off and map the
      // rest again (a few times at most; fold_exit_code() reports what is
      // left).
      for (unsigned int round = 0;; ++round)
      {
        m.analysed   = analyse(cl, std::move(m.prepared.mesh));
        m.map        = compute_disk_map(*m.analysed.mesh, disk_map_options(cl));
        m.distortion = measure_distortion(*m.analysed.mesh, m.map.z);
        if (m.distortion.flips == 0 || round == 3)
          break;
        const auto squeezed = squeezed_faces(*m.analysed.mesh, m.map.z);
        if (squeezed.empty())
          break;
        std::string note;
        auto        rest = cut_off(*m.analysed.mesh, squeezed, file, note);
        if (!rest)
          break;
        std::cerr << "sulcus-morph: warning: " << file << ": " << note
                  << std::endl;
        m.prepared.notes.push_back(note);
        m.prepared.mesh = std::move(rest);
      }
      m.analysed.seconds.insert(m.prepared.seconds.begin(),
                                m.prepared.seconds.end());
      m.analysed.seconds["disk_map"]    = m.map.seconds_total;
      m.analysed.seconds["disk_solver"] = m.map.seconds_solver;
      m.analysed.seconds["mobius"]      = m.map.seconds_mobius;
      return m;
    }



    int
    fold_exit_code(const std::string &file, const unsigned int flips)
    {
      if (flips == 0)
        return 0;
      std::cerr << "sulcus-morph: error: " << file << ": the disk map folds "
                << flips
                << " triangles over even after untangling; try --map "
                   "harmonic or tutte, or --repair"
                << std::endl;
      return 3;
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



    namespace
    {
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
    } // namespace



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
  } // namespace disk_command_tools
} // namespace sulcus
