#ifndef sulcus_surface_triangle_mesh_h
#define sulcus_surface_triangle_mesh_h

#include <deal.II/base/point.h>

#include <sulcus/surface/repair_options.h>
#include <sulcus/surface/surface_mesh.h>

#include <array>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * What TriangleMesh changed in the surface it was given, so that a user
   * can see it (printed as warnings, and in the --json summaries).
   */
  struct MeshRepairReport
  {
    unsigned int degenerate_faces        = 0;
    unsigned int duplicate_faces         = 0;
    unsigned int non_manifold_edges      = 0;
    unsigned int non_manifold_faces      = 0;
    unsigned int dropped_components      = 0;
    unsigned int dropped_component_faces = 0;
    unsigned int unused_vertices         = 0;
    unsigned int flipped_faces           = 0;
    unsigned int split_vertices          = 0;

    /** One line per change, empty if the surface was clean. */
    std::vector<std::string>
    warnings() const;
  };

  /**
   * A checked, consistently oriented triangle surface with the adjacency that
   * surface analysis needs (vertex one-rings, vertex faces, edges).
   *
   * Construction is where real-world defects are handled: degenerate and
   * duplicate triangles are dropped, non-manifold edges (more than two
   * faces) are refused, or with @p repair_non_manifold resolved by dropping
   * the smallest extra faces, components much smaller than the largest one
   * are dropped (MRI reconstructions carry floating fragments), unused
   * vertices are removed, vertices where several fans of faces meet are
   * split into one copy per fan, and every component is oriented consistently
   * and then outwards (positive signed volume about its centroid, which is the
   * outward direction for a closed surface and for a cap such as a
   * hemisphere). Vertex numbers change when vertices are dropped or split;
   * input_index() maps back to the file's numbering (the copies of a split
   * vertex share it).
   */
  class TriangleMesh
  {
  public:
    /** The repairs allowed (SurfaceRepairOptions), and the orientation. */
    struct Options : SurfaceRepairOptions
    {
      /**
       * Turn every component outwards (true), or only make its orientation
       * consistent, keeping that of most of its faces in the file (false):
       * for open patches, whose "outside" the file knows better, and for
       * nested shells such as the inner wall of a tube.
       */
      bool orient_outwards = true;
    };

    /**
     * Build from @p surface; @p source names the file in error messages.
     */
    TriangleMesh(const SurfaceMesh &surface,
                 const std::string &source,
                 const Options     &options);

    /** Build with the default options. */
    TriangleMesh(const SurfaceMesh &surface, const std::string &source);

    unsigned int
    n_vertices() const
    {
      return points.size();
    }

    unsigned int
    n_faces() const
    {
      return faces.size();
    }

    const dealii::Point<3> &
    vertex(const unsigned int v) const
    {
      return points[v];
    }

    const std::array<unsigned int, 3> &
    face(const unsigned int f) const
    {
      return faces[f];
    }

    const std::vector<dealii::Point<3>> &
    vertices() const
    {
      return points;
    }

    const std::vector<std::array<unsigned int, 3>> &
    triangles() const
    {
      return faces;
    }

    /** The vertex's number in the file that was read. */
    unsigned int
    input_index(const unsigned int v) const
    {
      return input_numbers[v];
    }

    /** Number of vertices of the file (before anything was dropped). */
    unsigned int
    n_input_vertices() const
    {
      return n_input;
    }

    /** The vertices sharing an edge with @p v, in no particular order. */
    std::pair<const unsigned int *, const unsigned int *>
    neighbours(const unsigned int v) const
    {
      return {neighbour_list.data() + neighbour_start[v],
              neighbour_list.data() + neighbour_start[v + 1]};
    }

    /** The faces containing @p v. */
    std::pair<const unsigned int *, const unsigned int *>
    vertex_faces(const unsigned int v) const
    {
      return {face_list.data() + face_start[v],
              face_list.data() + face_start[v + 1]};
    }

    /** Whether @p v lies on a boundary edge (an edge with one face). */
    bool
    on_boundary(const unsigned int v) const
    {
      return boundary_vertex[v];
    }

    /** (v1 - v0) x (v2 - v0): twice the area times the unit normal. */
    dealii::Tensor<1, 3>
    face_area_normal(const unsigned int f) const;

    /** Area-weighted unit normal at @p v (outward after orientation). */
    dealii::Tensor<1, 3>
    vertex_normal(const unsigned int v) const;

    /** One third of the area of the faces at each vertex. */
    std::vector<double>
    vertex_areas() const;

    double
    area() const;

    /** Signed enclosed volume (meaningful when closed()). */
    double
    volume() const;

    unsigned int
    n_edges() const
    {
      return edge_count;
    }

    unsigned int
    n_boundary_edges() const
    {
      return boundary_edge_count;
    }

    /**
     * The edges with one face, each (a, b) in the direction its face runs
     * through it.
     */
    const std::vector<std::pair<unsigned int, unsigned int>> &
    boundary_edges() const
    {
      return boundary_half_edges;
    }

    /** Number of closed loops of boundary edges. */
    unsigned int
    n_boundary_loops() const
    {
      return boundary_loops;
    }

    unsigned int
    n_components() const
    {
      return components;
    }

    bool
    closed() const
    {
      return boundary_edge_count == 0;
    }

    /** V - E + F. */
    int
    euler_characteristic() const
    {
      return int(n_vertices()) - int(edge_count) + int(n_faces());
    }

    /**
     * Genus from chi = 2c - 2g - b, with c components and b boundary loops.
     */
    int
    genus() const
    {
      return (2 * int(components) - int(boundary_loops)
              - euler_characteristic())
             / 2;
    }

    /** Smallest and largest corner of the axis-aligned bounding box. */
    std::pair<dealii::Point<3>, dealii::Point<3>>
    bounding_box() const;

    const MeshRepairReport &
    repair_report() const
    {
      return report;
    }

    /** The file or description this mesh came from. */
    const std::string &
    source() const
    {
      return source_name;
    }

    /**
     * Collect the vertices within @p rings edges of @p v (including @p v)
     * into @p result. @p marker must have n_vertices() entries, all false;
     * they are false again on return. Avoids allocation in per-vertex loops.
     */
    void
    collect_rings(const unsigned int         v,
                  const unsigned int         rings,
                  std::vector<unsigned int> &result,
                  std::vector<char>         &marker) const;

    /**
     * Collect the vertices reachable from @p v through vertices closer than
     * @p radius to it (a geodesic-like disk), including @p v.
     */
    void
    collect_radius(const unsigned int         v,
                   const double               radius,
                   std::vector<unsigned int> &result,
                   std::vector<char>         &marker) const;

  private:
    void
    clean(const SurfaceMesh &surface, const Options &options);

    void
    split_pinched_vertices();

    void
    orient(bool outwards);

    void
    build_adjacency();

    std::string                              source_name;
    std::vector<dealii::Point<3>>            points;
    std::vector<std::array<unsigned int, 3>> faces;
    std::vector<unsigned int>                input_numbers;
    unsigned int                             n_input = 0;

    std::vector<unsigned int> neighbour_start, neighbour_list;
    std::vector<unsigned int> face_start, face_list;
    std::vector<char>         boundary_vertex;
    std::vector<std::pair<unsigned int, unsigned int>> boundary_half_edges;

    unsigned int edge_count          = 0;
    unsigned int boundary_edge_count = 0;
    unsigned int boundary_loops      = 0;
    unsigned int components          = 0;

    MeshRepairReport report;
  };
} // namespace sulcus

#endif
