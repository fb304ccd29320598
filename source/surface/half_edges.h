// Internal to TriangleMesh (triangle_mesh.cc and triangle_mesh_repair.cc):
// the half-edges of a face list, sorted so that those of one edge are
// contiguous.

#ifndef sulcus_surface_half_edges_h
#define sulcus_surface_half_edges_h

#include <array>
#include <cstddef>
#include <vector>

namespace sulcus
{
  namespace internal
  {
    /** An edge of a face, a -> b in the face's orientation. */
    struct HalfEdge
    {
      unsigned int lo, hi, face;
      bool         forward; // a == lo
    };



    /**
     * The half-edges of @p faces sorted so that those of one edge are
     * contiguous; one call serves cleaning, orientation and adjacency.
     */
    std::vector<HalfEdge>
    sorted_half_edges(const std::vector<std::array<unsigned int, 3>> &faces);



    /** Calls @p f(begin, end) for each group of half-edges of one edge. */
    template <typename Function>
    void
    for_each_edge(const std::vector<HalfEdge> &h, const Function &f)
    {
      for (std::size_t i = 0; i < h.size();)
      {
        std::size_t j = i + 1;
        while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi)
          ++j;
        f(i, j);
        i = j;
      }
    }
  } // namespace internal
} // namespace sulcus

#endif
