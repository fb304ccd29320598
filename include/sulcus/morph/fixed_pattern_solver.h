#ifndef sulcus_morph_fixed_pattern_solver_h
#define sulcus_morph_fixed_pattern_solver_h

#include <array>
#include <memory>
#include <vector>

namespace sulcus
{
  /**
   * The symmetric 3x3 matrix a P1 triangle contributes to a stiffness
   * matrix, stored as (00, 11, 22, 01, 12, 20).
   */
  using FaceMatrix = std::array<double, 6>;

  /**
   * Solves the Dirichlet problems of the disk and quasi-conformal maps:
   * K u = 0 at the free vertices of a triangle mesh, u given at the fixed
   * ones, where K is assembled from one symmetric positive semi-definite
   * matrix per triangle (a cotangent or generalised Laplacian). The free
   * block is factorised by CHOLMOD's supernodal Cholesky; the symbolic
   * analysis (fill-reducing ordering, elimination tree) depends only on the
   * mesh and the fixed set, so it is done once in the constructor and every
   * factorise() with new values reuses it. Each solve handles two
   * right-hand sides at once, the two coordinates of a planar map.
   */
  class FixedPatternSolver
  {
  public:
    FixedPatternSolver(const std::vector<std::array<unsigned int, 3>> &faces,
                       unsigned int                     n_vertices,
                       const std::vector<unsigned int> &fixed);
    ~FixedPatternSolver();
    FixedPatternSolver(const FixedPatternSolver &) = delete;
    FixedPatternSolver &
    operator=(const FixedPatternSolver &)
      = delete;

    /**
     * Assembles K from one matrix per face (in the order of the faces
     * given to the constructor) and factorises its free block. Throws
     * std::runtime_error if the block is not positive definite.
     */
    void
    factorise(const std::vector<FaceMatrix> &face_matrices);

    /**
     * The solution at every vertex for the values @p fixed_values at the
     * fixed vertices (in the order given to the constructor), for the
     * matrix of the last factorise().
     */
    std::vector<std::array<double, 2>>
    solve(const std::vector<std::array<double, 2>> &fixed_values) const;

    unsigned int
    n_free() const
    {
      return free_count;
    }

    /** Wall time spent in analysis, factorisation and solves so far. */
    double         seconds_analyse = 0, seconds_factorise = 0;
    mutable double seconds_solve = 0;

  private:
    struct Cholmod;
    std::unique_ptr<Cholmod> cholmod;

    unsigned int n_vertices;
    unsigned int free_count;
    /** Free number of each vertex, or -1 - (fixed number) if fixed. */
    std::vector<int> number;
    /**
     * For each face and each of its six matrix entries: the index of the
     * value in the free block (>= 0), of the coupling entry (-2 - k), or -1
     * for an entry between two fixed vertices.
     */
    std::vector<std::array<long, 6>> slot;
    /** Free-fixed coupling entries: (free row, fixed column). */
    std::vector<std::pair<unsigned int, unsigned int>> coupling;
    std::vector<double>                                coupling_value;
  };
} // namespace sulcus

#endif
