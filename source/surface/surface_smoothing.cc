#include <sulcus/surface/surface_smoothing.h>

#include <algorithm>

namespace sulcus
{
  namespace
  {
    /** The vertices that share an edge with each vertex, without repeats. */
    std::vector<std::vector<unsigned int>>
    edge_neighbours(const std::size_t                               n_vertices,
                    const std::vector<std::array<unsigned int, 3>> &triangles)
    {
      std::vector<std::vector<unsigned int>> around(n_vertices);
      for (const auto &t : triangles)
        for (unsigned int i = 0; i < 3; ++i)
        {
          around[t[i]].push_back(t[(i + 1) % 3]);
          around[t[i]].push_back(t[(i + 2) % 3]);
        }
      for (auto &list : around)
      {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
      }
      return around;
    }



    /** One umbrella step of factor @p f on every vertex at once. */
    void
    umbrella_step(std::vector<dealii::Point<3>>                &x,
                  const std::vector<std::vector<unsigned int>> &around,
                  const double                                  f)
    {
      const std::vector<dealii::Point<3>> old = x;
      for (std::size_t v = 0; v < x.size(); ++v)
      {
        if (around[v].empty())
          continue;
        dealii::Tensor<1, 3> mean;
        for (const unsigned int w : around[v])
          mean += old[w] - old[v];
        x[v] += f * mean / double(around[v].size());
      }
    }
  } // namespace



  void
  smooth_vertices(std::vector<dealii::Point<3>>                  &x,
                  const std::vector<std::array<unsigned int, 3>> &triangles,
                  const unsigned int                              passes,
                  const Smoothing                                 kind)
  {
    if (passes == 0)
      return;
    const auto around = edge_neighbours(x.size(), triangles);
    for (unsigned int pass = 0; pass < passes; ++pass)
    {
      umbrella_step(x, around, 0.5);
      if (kind == Smoothing::taubin)
        umbrella_step(x, around, -0.53);
    }
  }
} // namespace sulcus
