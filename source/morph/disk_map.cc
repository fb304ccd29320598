// The disk map of a surface (compute_disk_map()): the harmonic or Tutte map,
// the north-pole step and south-pole iterations of the fast method, the
// untangling of flipped triangles and the Möbius area correction. The
// Beltrami coefficients and face matrices are in disk_beltrami.cc, the
// distortion measures in disk_distortion.cc.

#include <sulcus/base/input_error.h>
#include <sulcus/base/wall_clock.h>
#include <sulcus/morph/disk_map.h>
#include <sulcus/morph/disk_topology.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sulcus
{
  namespace
  {
    double
    mean_abs(const std::vector<Complex> &mu)
    {
      double sum = 0;
      for (const auto &m : mu)
        sum += std::abs(m);
      return mu.empty() ? 0 : sum / mu.size();
    }

    /** The vertices of the single boundary loop, after the checks. */
    std::vector<unsigned int>
    checked_boundary(const TriangleMesh &mesh)
    {
      const auto fail = [&](const std::string &what)
      {
        throw InputError(mesh.source(),
                         0,
                         "cannot map this surface to a disk: " + what);
      };
      if (mesh.n_boundary_loops() != 1 || mesh.n_components() != 1
          || mesh.genus() != 0)
        fail("it must be one piece with one boundary loop and no handle "
             "(it has "
             + std::to_string(mesh.n_components()) + " component(s), "
             + std::to_string(mesh.n_boundary_loops())
             + " boundary loop(s), genus " + std::to_string(mesh.genus())
             + ")");
      const double mean_area = mesh.area() / mesh.n_faces();
      for (unsigned int f = 0; f < mesh.n_faces(); ++f)
        if (!(0.5 * mesh.face_area_normal(f).norm() > 1e-12 * mean_area))
          fail("face " + std::to_string(f) + " has (nearly) zero area");
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        if (mesh.on_boundary(v)
            && mesh.vertex_faces(v).second - mesh.vertex_faces(v).first == 1)
          fail("boundary vertex " + std::to_string(mesh.input_index(v))
               + " has a single face (remove such ears first)");
      auto loop = ordered_boundary_loops(mesh)[0];
      if (loop.size() == mesh.n_vertices())
        fail("every vertex is on the boundary, so there is nothing to map");
      return loop;
    }

    std::vector<std::array<double, 2>>
    to_pairs(const PlanarMap &z, const std::vector<unsigned int> &vertices)
    {
      std::vector<std::array<double, 2>> values(vertices.size());
      for (std::size_t k = 0; k < vertices.size(); ++k)
        values[k] = {{z[vertices[k]].real(), z[vertices[k]].imag()}};
      return values;
    }

    PlanarMap
    to_complex(const std::vector<std::array<double, 2>> &xy)
    {
      PlanarMap z(xy.size());
      for (std::size_t v = 0; v < xy.size(); ++v)
        z[v] = Complex(xy[v][0], xy[v][1]);
      return z;
    }

    /**
     * The boundary on the unit circle by arc length, counter-clockwise in
     * the order of the loop (the faces then keep their orientation).
     */
    PlanarMap
    boundary_on_circle(const TriangleMesh              &mesh,
                       const std::vector<unsigned int> &loop)
    {
      std::vector<double> s(loop.size() + 1, 0.);
      for (std::size_t k = 0; k < loop.size(); ++k)
        s[k + 1] = s[k]
                   + mesh.vertex(loop[k]).distance(
                     mesh.vertex(loop[(k + 1) % loop.size()]));
      PlanarMap z(mesh.n_vertices(), 0.);
      for (std::size_t k = 0; k < loop.size(); ++k)
        z[loop[k]] = std::polar(1., 2 * M_PI * s[k] / s.back());
      return z;
    }

    void
    note_untangled(DiskMap &result, const unsigned int moved)
    {
      result.untangled_vertices = std::max(result.untangled_vertices, moved);
    }

    /**
     * The north-pole step: in the upper half-plane the boundary is the real
     * axis, so a map whose interior is conformal comes from a linear solve
     * with only Im = 0 on the boundary. Vertices near the puncture z = 1
     * keep their Cayley images; they are put right by the south-pole step.
     */
    PlanarMap
    north_pole_step(const TriangleMesh              &mesh,
                    const std::vector<unsigned int> &loop,
                    const std::vector<FaceMatrix>   &laplacian,
                    PlanarMap                        z,
                    DiskMap                         &result)
    {
      const unsigned int n     = mesh.n_vertices();
      const auto        &faces = mesh.triangles();
      // Put the puncture at the boundary edge where the harmonic map is
      // closest to conformal, so the badly resolved far field is benign.
      const auto          mu = beltrami_coefficients(faces, z, mesh.vertices());
      std::vector<double> mu_vertex(n, 0.), weight(n, 0.);
      for (unsigned int f = 0; f < faces.size(); ++f)
        for (const unsigned int v : faces[f])
          mu_vertex[v] += std::abs(mu[f]), weight[v] += 1;
      std::size_t least  = 0;
      double      lowest = 1e300;
      for (std::size_t k = 0; k < loop.size(); ++k)
      {
        const unsigned int a = loop[k], b = loop[(k + 1) % loop.size()];
        const double       value
          = mu_vertex[a] / weight[a] + mu_vertex[b] / weight[b];
        if (value < lowest)
          lowest = value, least = k;
      }
      const double angle
        = std::arg(z[loop[least]] + z[loop[(least + 1) % loop.size()]]);
      for (auto &w : z)
        w *= std::polar(1., -angle);
      PlanarMap g(n);
      for (unsigned int v = 0; v < n; ++v)
        g[v] = Complex(0, 1) * (1. + z[v]) / (1. - z[v]);

      std::vector<unsigned int> by_closeness(n);
      std::iota(by_closeness.begin(), by_closeness.end(), 0);
      std::sort(by_closeness.begin(),
                by_closeness.end(),
                [&](auto a, auto b) { return z[a].real() > z[b].real(); });
      // A fifth of the vertices, at least 100, but on small meshes never
      // all interior vertices: the y solve needs one free vertex.
      const unsigned int interior = n - loop.size();
      const unsigned int count
        = std::min<unsigned int>(std::max<unsigned int>(std::lround(n / 5.),
                                                        std::min(100u, n)),
                                 interior - 1);
      std::vector<unsigned int> fixed_x;
      for (unsigned int k = 0; k < count && k < n; ++k)
        if (!mesh.on_boundary(by_closeness[k]))
          fixed_x.push_back(by_closeness[k]);
      unsigned int leftmost = loop[0], rightmost = loop[0];
      for (const unsigned int v : loop)
      {
        if (g[v].real() < g[leftmost].real())
          leftmost = v;
        if (g[v].real() > g[rightmost].real())
          rightmost = v;
      }
      fixed_x.push_back(leftmost);
      if (rightmost != leftmost)
        fixed_x.push_back(rightmost);
      std::vector<unsigned int> fixed_y = fixed_x;
      for (const unsigned int v : loop)
        if (v != leftmost && v != rightmost)
          fixed_y.push_back(v);

      // The Beltrami solver's matrix for mu = mu(g -> surface) is the
      // cotangent Laplacian of the surface (see compute_disk_map()).
      const auto &matrices = laplacian;
      PlanarMap   on_axis  = g;
      for (const unsigned int v : loop)
        on_axis[v] = Complex(g[v].real(), 0);
      FixedPatternSolver solve_x(faces, n, fixed_x), solve_y(faces, n, fixed_y);
      solve_x.factorise(matrices);
      solve_y.factorise(matrices);
      const auto x = solve_x.solve(to_pairs(g, fixed_x));
      const auto y = solve_y.solve(to_pairs(on_axis, fixed_y));
      result.seconds_solver
        += solve_x.seconds_analyse + solve_x.seconds_factorise
           + solve_x.seconds_solve + solve_y.seconds_analyse
           + solve_y.seconds_factorise + solve_y.seconds_solve;
      PlanarMap disk(n);
      for (unsigned int v = 0; v < n; ++v)
      {
        const Complex w(x[v][0], y[v][1]);
        disk[v] = (w - Complex(0, 1)) / (w + Complex(0, 1));
      }
      return disk;
    }

    /**
     * The south-pole iterations: reflect the disk map across the circle
     * (z -> 1 / conj(z)) into a double cover of the sphere, fix the
     * vertices near infinity (the reflections of those near the centre),
     * and solve for the map whose Beltrami coefficient undoes the
     * distortion everywhere else, the reflected copy carrying the
     * reflected coefficient conj(mu) (z / conj z)^2; then put the boundary
     * back onto the circle with one more Beltrami solve.
     */
    PlanarMap
    south_pole_iterations(const TriangleMesh              &mesh,
                          const std::vector<unsigned int> &loop,
                          const std::vector<FaceMatrix>   &laplacian,
                          PlanarMap                        z,
                          const DiskMapOptions            &options,
                          const FixedPatternSolver        &boundary_solver,
                          DiskMap                         &result)
    {
      const unsigned int        n     = mesh.n_vertices();
      const auto               &faces = mesh.triangles();
      std::vector<unsigned int> mirror(n);
      unsigned int              n_filled = n;
      for (unsigned int v = 0; v < n; ++v)
        mirror[v] = mesh.on_boundary(v) ? v : n_filled++;
      Triangles filled = faces;
      for (const auto &t : faces)
        filled.push_back({{mirror[t[0]], mirror[t[2]], mirror[t[1]]}});
      // The mirrored copy carries the reflected Beltrami coefficient,
      // conj(mu) (z / conj z)^2, whose solver matrix is again the
      // cotangent Laplacian of the (mirrored) surface triangle: the double
      // cover is the surface glued to its mirror image along the boundary.
      std::vector<FaceMatrix> filled_laplacian = laplacian;
      for (const auto &k : laplacian)
        filled_laplacian.push_back({{k[0], k[2], k[1], k[5], k[4], k[3]}});

      std::unique_ptr<FixedPatternSolver> filled_solver;
      std::vector<unsigned int>           fixed_far;
      std::size_t                         centre_face = 0;
      PlanarMap                           best        = z;
      double                              energy
        = mean_abs(beltrami_coefficients(faces, z, mesh.vertices()));
      for (unsigned int iteration = 0; iteration < options.max_iterations;
           ++iteration)
      {
        // Move the centre of the face nearest the origin to the origin, so
        // that no vertex is reflected to infinity (a Möbius map keeps the
        // map conformal). Later iterations move the same face there again,
        // so the vertices pinned near infinity stay the reflections of
        // those around the centre, and the matrix, the pinned set and thus
        // the factorisation stay the same: each further iteration costs
        // one solve.
        const auto centroid = [&](std::size_t f)
        { return (z[faces[f][0]] + z[faces[f][1]] + z[faces[f][2]]) / 3.; };
        if (iteration == 0)
          for (std::size_t f = 1; f < faces.size(); ++f)
            if (std::abs(centroid(f)) < std::abs(centroid(centre_face)))
              centre_face = f;
        const Complex shift = centroid(centre_face);
        for (auto &w : z)
          w = disk_automorphism(w, shift);

        PlanarMap domain(n_filled);
        for (unsigned int v = 0; v < n; ++v)
        {
          domain[v]         = z[v];
          domain[mirror[v]] = mesh.on_boundary(v) ? z[v] : 1. / std::conj(z[v]);
        }
        if (iteration == 0)
        {
          std::vector<unsigned int> order(n_filled);
          std::iota(order.begin(), order.end(), 0);
          const unsigned int count = std::min<unsigned int>(
            std::max<unsigned int>(std::lround(n_filled / 100.),
                                   std::min(100u, n)),
            n_filled - 1);
          std::partial_sort(order.begin(),
                            order.begin() + count,
                            order.end(),
                            [&](auto a, auto b) {
                              return std::abs(domain[a]) > std::abs(domain[b]);
                            });
          fixed_far.assign(order.begin(), order.begin() + count);
          filled_solver
            = std::make_unique<FixedPatternSolver>(filled, n_filled, fixed_far);
          filled_solver->factorise(filled_laplacian);
        }
        const auto mapped = filled_solver->solve(to_pairs(domain, fixed_far));

        PlanarMap inner(n);
        Complex   centre = 0;
        for (unsigned int v = 0; v < n; ++v)
          centre += (inner[v] = Complex(mapped[v][0], mapped[v][1]));
        centre /= double(n);
        double radius = 0;
        for (auto &w : inner)
          radius = std::max(radius, std::abs(w -= centre));
        if (radius > 1)
          for (auto &w : inner)
            w /= radius;
        PlanarMap on_circle = inner;
        for (const unsigned int v : loop)
          on_circle[v] /= std::abs(on_circle[v]);
        PlanarMap next
          = to_complex(boundary_solver.solve(to_pairs(on_circle, loop)));
        for (const auto &w : next)
          if (!std::isfinite(w.real()) || !std::isfinite(w.imag()))
            return best;
        note_untangled(result, untangle(mesh, next, {}, result.seconds_solver));
        const double next_energy
          = mean_abs(beltrami_coefficients(faces, next, mesh.vertices()));
        result.mean_abs_mu_history.push_back(next_energy);
        z = next;
        if (next_energy < energy)
          best = next;
        // Stop once an iteration no longer lowers mean |mu| by more than
        // the tolerance (it may also rise a little: the pinned far field
        // limits what the iterations can reach).
        const bool converged = next_energy > energy - options.tolerance;
        energy               = std::min(energy, next_energy);
        if (converged)
          break;
      }
      if (filled_solver)
        result.seconds_solver += filled_solver->seconds_analyse
                                 + filled_solver->seconds_factorise
                                 + filled_solver->seconds_solve;
      return best;
    }



    /** The vertices of the faces @p bad and their @p rings rings. */
    std::vector<char>
    ring_patch(const TriangleMesh              &mesh,
               const std::vector<unsigned int> &bad,
               const unsigned int               rings)
    {
      std::vector<char>         in(mesh.n_vertices(), 0);
      std::vector<unsigned int> front;
      for (const unsigned int f : bad)
        for (const unsigned int v : mesh.face(f))
          if (!in[v])
            in[v] = 1, front.push_back(v);
      for (unsigned int ring = 0; ring < rings && !front.empty(); ++ring)
      {
        std::vector<unsigned int> next;
        for (const unsigned int v : front)
          for (auto [w, end] = mesh.neighbours(v); w != end; ++w)
            if (!in[*w])
              in[*w] = 1, next.push_back(*w);
        front.swap(next);
      }
      return in;
    }



    /**
     * For each cluster of the faces @p bad (faces sharing vertices), the
     * vertices whose image in @p z lies within (1 + @p scale) times the
     * cluster's radius of its centre. The rim of such a patch is close to a
     * circle in the disk, so Tutte's map of the patch embeds it once the
     * circle is well resolved, however distorted the map is in rings.
     */
    std::vector<char>
    round_patch(const TriangleMesh              &mesh,
                const PlanarMap                 &z,
                const std::vector<unsigned int> &bad,
                const unsigned int               scale)
    {
      std::vector<char> in(mesh.n_vertices(), 0), is_bad(mesh.n_faces(), 0);
      for (const unsigned int f : bad)
        is_bad[f] = 1;
      for (const unsigned int seed : bad)
      {
        if (is_bad[seed] != 1)
          continue;
        // The cluster of the seed, breadth first through shared vertices.
        std::vector<unsigned int> cluster{seed};
        is_bad[seed] = 2;
        for (std::size_t i = 0; i < cluster.size(); ++i)
          for (const unsigned int v : mesh.face(cluster[i]))
            for (auto [g, end] = mesh.vertex_faces(v); g != end; ++g)
              if (is_bad[*g] == 1)
                is_bad[*g] = 2, cluster.push_back(*g);
        Complex      centre = 0;
        unsigned int count  = 0;
        for (const unsigned int f : cluster)
          for (const unsigned int v : mesh.face(f))
            centre += z[v], ++count;
        centre /= double(count);
        double radius = 0;
        for (const unsigned int f : cluster)
          for (const unsigned int v : mesh.face(f))
            radius = std::max(radius, std::abs(z[v] - centre));
        radius *= 1 + scale;
        for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
          if (std::abs(z[v] - centre) < radius)
            in[v] = 1;
        for (const unsigned int f : cluster)
          for (const unsigned int v : mesh.face(f))
            in[v] = 1;
      }
      return in;
    }
  } // namespace



  /**
   * Untangles flipped triangles of a planar map. Folds in the surface
   * (typically where a hole was filled with a fan or a handle was cut)
   * can make the discrete conformal map flip a few triangles; the
   * vertices of those triangles and their neighbours up to a few rings
   * are placed again by Tutte's barycentric map with the rest of the
   * disk fixed, which embeds the patch when its rim is star-shaped, with
   * more rings on each attempt. Returns the number of vertices moved.
   */
  unsigned int
  untangle(const TriangleMesh              &mesh,
           PlanarMap                       &z,
           const std::vector<unsigned int> &also_fixed,
           double                          &solver_seconds,
           const bool                       thorough)
  {
    const auto  &faces = mesh.triangles();
    unsigned int moved = 0;
    // One more ring on each of the first eight attempts (most folds are
    // untangled by then), then, if thorough, round patches in the disk of
    // growing size: on a fine mesh a fold's rim may be hundreds of rings
    // from a star-shaped one, and a ring's image is as distorted as the
    // map is.
    for (unsigned int attempt = 1; attempt <= (thorough ? 14u : 8u); ++attempt)
    {
      const auto bad = flipped_faces(faces, z);
      if (bad.empty())
        break;
      std::vector<char> free
        = attempt <= 8 ? ring_patch(mesh, bad, attempt)
                       : round_patch(mesh, z, bad, 1u << (attempt - 9));
      for (const unsigned int v : also_fixed)
        free[v] = 0;
      // Solve on the patch only: the faces touching a free vertex, with
      // their other vertices fixed (a full-size solver per attempt would
      // cost O(mesh) each time on a million faces).
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        if (mesh.on_boundary(v))
          free[v] = 0;
      std::vector<int>          local(mesh.n_vertices(), -1);
      std::vector<unsigned int> global, fixed;
      Triangles                 patch;
      for (const auto &t : faces)
        if (free[t[0]] || free[t[1]] || free[t[2]])
        {
          std::array<unsigned int, 3> p;
          for (unsigned int c = 0; c < 3; ++c)
          {
            if (local[t[c]] < 0)
            {
              local[t[c]] = global.size();
              global.push_back(t[c]);
              if (!free[t[c]])
                fixed.push_back(local[t[c]]);
            }
            p[c] = local[t[c]];
          }
          patch.push_back(p);
        }
      if (fixed.size() == global.size())
        break;
      PlanarMap patch_z(global.size());
      for (std::size_t i = 0; i < global.size(); ++i)
        patch_z[i] = z[global[i]];
      FixedPatternSolver solver(patch, global.size(), fixed);
      solver.factorise(uniform_face_matrices(patch));
      const PlanarMap placed
        = to_complex(solver.solve(to_pairs(patch_z, fixed)));
      for (std::size_t i = 0; i < global.size(); ++i)
        z[global[i]] = placed[i];
      moved = global.size() - fixed.size();
      solver_seconds += solver.seconds_analyse + solver.seconds_factorise
                        + solver.seconds_solve;
    }
    return moved;
  }



  DiskMapMethod
  parse_disk_map_method(const std::string &name)
  {
    if (name == "fast")
      return DiskMapMethod::fast;
    if (name == "harmonic")
      return DiskMapMethod::harmonic;
    if (name == "tutte")
      return DiskMapMethod::tutte;
    throw InputError("<command line>",
                     0,
                     "unknown disk map method '" + name
                       + "' (known: fast, harmonic, tutte)");
  }



  DiskMap
  compute_disk_map(const TriangleMesh &mesh, const DiskMapOptions &options)
  {
    const auto start = Clock::now();
    const auto loop  = checked_boundary(mesh);
    DiskMap    result;
    result.solver_unknowns = mesh.n_vertices() - loop.size();

    // The initial map: Laplace's equation with the boundary on the circle.
    // Every solve of the fast method has the same matrix: the linear
    // Beltrami solver's matrix for the coefficient mu(z -> surface) of the
    // current map z is, triangle by triangle, exactly the cotangent
    // Laplacian of the surface (both are the P1 Dirichlet energy of the
    // surface triangle; they agree to round-off, 6e-14 relative). Only the
    // Dirichlet data change between the steps, so the boundary solver is
    // factorised once.
    const std::vector<FaceMatrix> laplacian
      = options.method == DiskMapMethod::tutte
          ? uniform_face_matrices(mesh.triangles())
          : cotangent_face_matrices(mesh.triangles(), mesh.vertices());
    FixedPatternSolver boundary_solver(mesh.triangles(),
                                       mesh.n_vertices(),
                                       loop);
    boundary_solver.factorise(laplacian);
    const PlanarMap circle = boundary_on_circle(mesh, loop);
    result.z = to_complex(boundary_solver.solve(to_pairs(circle, loop)));
    note_untangled(result, untangle(mesh, result.z, {}, result.seconds_solver));
    result.mean_abs_mu_history.push_back(mean_abs(
      beltrami_coefficients(mesh.triangles(), result.z, mesh.vertices())));

    // The north-pole step keeps some interior vertices and needs at least
    // one more; a disk with fewer than two has nothing to improve.
    if (options.method == DiskMapMethod::fast && result.solver_unknowns >= 2)
    {
      PlanarMap north
        = north_pole_step(mesh, loop, laplacian, result.z, result);
      note_untangled(result, untangle(mesh, north, {}, result.seconds_solver));
      result.mean_abs_mu_history.push_back(mean_abs(
        beltrami_coefficients(mesh.triangles(), north, mesh.vertices())));
      const PlanarMap south = south_pole_iterations(
        mesh, loop, laplacian, north, options, boundary_solver, result);
      // Every stage is a disk map with the boundary on the circle; keep the
      // most conformal. That is the last one on curved surfaces, but on a
      // nearly flat disk the harmonic map is already exact to 4e-6 and the
      // pinned far field of the north-pole step costs more than it gains.
      const double harmonic = result.mean_abs_mu_history.front();
      if (mean_abs(
            beltrami_coefficients(mesh.triangles(), south, mesh.vertices()))
          < harmonic)
        result.z = south;
    }
    result.seconds_solver += boundary_solver.seconds_analyse
                             + boundary_solver.seconds_factorise
                             + boundary_solver.seconds_solve;
    // The stages untangle what a few rings can; what is left of a fold gets
    // the round patches (the Moebius correction below keeps orientation).
    if (!flipped_faces(mesh.triangles(), result.z).empty())
      note_untangled(result,
                     untangle(mesh, result.z, {}, result.seconds_solver, true));

    result.area_distortion_before = result.area_distortion_after
      = area_distortion(mesh, result.z);
    if (options.area_correction)
    {
      const auto mobius_start = Clock::now();
      result.mobius_centre    = optimal_area_mobius(mesh, result.z);
      for (auto &w : result.z)
        w = disk_automorphism(w, result.mobius_centre);
      result.area_distortion_after = area_distortion(mesh, result.z);
      result.seconds_mobius        = seconds_since(mobius_start);
    }
    result.seconds_total = seconds_since(start);
    return result;
  }
} // namespace sulcus
