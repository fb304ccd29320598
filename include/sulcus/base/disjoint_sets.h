#ifndef sulcus_base_disjoint_sets_h
#define sulcus_base_disjoint_sets_h

#include <numeric>
#include <vector>

namespace sulcus
{
  /**
   * Union-find with path halving over the numbers 0..n-1: connected
   * components of meshes, fans around a vertex, the dual spanning tree of
   * the handle search.
   */
  class DisjointSets
  {
  public:
    explicit DisjointSets(const unsigned int n)
        : parent(n)
    {
      std::iota(parent.begin(), parent.end(), 0u);
    }

    unsigned int
    find(unsigned int i)
    {
      while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    }

    /** Joins the sets of @p i and @p j; false if they were one already. */
    bool
    join(const unsigned int i, const unsigned int j)
    {
      const unsigned int a = find(i), b = find(j);
      parent[a] = b;
      return a != b;
    }

  private:
    std::vector<unsigned int> parent;
  };
} // namespace sulcus

#endif
