#include <sulcus/base/wall_clock.h>
#include <sulcus/morph/fixed_pattern_solver.h>

#include <cholmod.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sulcus
{
  namespace
  {
    /** The local vertex pairs of the six stored entries of a FaceMatrix. */
    constexpr unsigned int entry_pair[6][2]
      = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};

    /** CHOLMOD reports through its status; no printing from the library. */
    void
    silent_error_handler(int, const char *, int, const char *)
    {
    }
  } // namespace



  struct FixedPatternSolver::Cholmod
  {
    cholmod_common  common;
    cholmod_sparse *matrix = nullptr;
    cholmod_factor *factor = nullptr;

    Cholmod()
    {
      cholmod_start(&common);
      common.supernodal    = CHOLMOD_SUPERNODAL;
      common.error_handler = silent_error_handler;
      // AMD only: by default CHOLMOD also tries METIS when AMD's fill is
      // high, which on the 1.9M-face double cover of a disk map cut the
      // factorisation from 5.3 s to 3.7 s but cost 5.8 s of ordering
      // against AMD's 0.9 s (one core, OpenBLAS).
      common.nmethods           = 1;
      common.method[0].ordering = CHOLMOD_AMD;
    }

    ~Cholmod()
    {
      if (factor)
        cholmod_free_factor(&factor, &common);
      if (matrix)
        cholmod_free_sparse(&matrix, &common);
      cholmod_finish(&common);
    }
  };



  FixedPatternSolver::FixedPatternSolver(
    const std::vector<std::array<unsigned int, 3>> &faces,
    const unsigned int                              n_vertices,
    const std::vector<unsigned int>                &fixed)
      : cholmod(std::make_unique<Cholmod>())
      , n_vertices(n_vertices)
      , number(n_vertices, 0)
  {
    const auto start = Clock::now();
    for (unsigned int k = 0; k < fixed.size(); ++k)
    {
      if (fixed[k] >= n_vertices || number[fixed[k]] < 0)
        throw std::runtime_error("fixed vertex " + std::to_string(fixed[k])
                                 + " is out of range or repeated");
      number[fixed[k]] = -1 - int(k);
    }
    free_count = 0;
    for (auto &n : number)
      if (n == 0)
        n = free_count++;
    if (free_count == 0)
      throw std::runtime_error("every vertex is fixed");

    // The lower triangle of the free block, column by column: bucket the
    // (row, reference) pairs of all face entries by column, then sort and
    // merge each short column. This keeps the set-up linear in the mesh
    // size (a global sort of all entries costs several times more at a
    // million vertices).
    slot.assign(faces.size(), std::array<long, 6>{});
    std::vector<unsigned int> column_count(free_count + 1, 0);
    std::vector<std::pair<unsigned int, unsigned int>> coupling_keys;
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (unsigned int e = 0; e < 6; ++e)
      {
        const int i = number[faces[f][entry_pair[e][0]]],
                  j = number[faces[f][entry_pair[e][1]]];
        if (i >= 0 && j >= 0)
          ++column_count[std::min(i, j) + 1];
      }
    for (unsigned int c = 0; c < free_count; ++c)
      column_count[c + 1] += column_count[c];
    std::vector<std::pair<unsigned int, std::size_t>> bucket(
      column_count.back());
    std::vector<unsigned int> fill(column_count.begin(),
                                   column_count.end() - 1);
    std::vector<std::pair<std::pair<unsigned int, unsigned int>, std::size_t>>
      couplings;
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (unsigned int e = 0; e < 6; ++e)
      {
        const int i = number[faces[f][entry_pair[e][0]]],
                  j = number[faces[f][entry_pair[e][1]]];
        if (i >= 0 && j >= 0)
          bucket[fill[std::min(i, j)]++]
            = {unsigned(std::max(i, j)), 6 * f + e};
        else if (i >= 0 || j >= 0)
          couplings.push_back(
            {{unsigned(std::max(i, j)), unsigned(-1 - std::min(i, j))},
             6 * f + e});
        else
          slot[f][e] = -1;
      }

    std::vector<int> column_start(free_count + 1, 0);
    std::vector<int> rows;
    rows.reserve(bucket.size() / 2);
    for (unsigned int c = 0; c < free_count; ++c)
    {
      const auto first = bucket.begin() + column_count[c],
                 last  = bucket.begin() + column_count[c + 1];
      std::sort(first, last);
      for (auto it = first; it != last; ++it)
      {
        if (it == first || it->first != (it - 1)->first)
          rows.push_back(it->first);
        slot[it->second / 6][it->second % 6] = long(rows.size()) - 1;
      }
      column_start[c + 1] = rows.size();
    }

    std::sort(couplings.begin(), couplings.end());
    for (std::size_t k = 0; k < couplings.size(); ++k)
    {
      if (k == 0 || couplings[k].first != couplings[k - 1].first)
        coupling.push_back(couplings[k].first);
      slot[couplings[k].second / 6][couplings[k].second % 6]
        = -2 - long(coupling.size() - 1);
    }
    coupling_value.assign(coupling.size(), 0);

    auto &c         = cholmod->common;
    cholmod->matrix = cholmod_allocate_sparse(
      free_count, free_count, rows.size(), true, true, -1, CHOLMOD_REAL, &c);
    if (!cholmod->matrix)
      throw std::runtime_error("CHOLMOD could not allocate the matrix");
    std::copy(column_start.begin(),
              column_start.end(),
              static_cast<int *>(cholmod->matrix->p));
    std::copy(rows.begin(), rows.end(), static_cast<int *>(cholmod->matrix->i));
    std::fill_n(static_cast<double *>(cholmod->matrix->x), rows.size(), 0.);
    cholmod->factor = cholmod_analyze(cholmod->matrix, &c);
    if (!cholmod->factor || c.status < CHOLMOD_OK)
      throw std::runtime_error("CHOLMOD could not analyse the matrix");
    seconds_analyse += seconds_since(start);
  }



  FixedPatternSolver::~FixedPatternSolver() = default;



  void
  FixedPatternSolver::factorise(const std::vector<FaceMatrix> &face_matrices)
  {
    const auto start = Clock::now();
    if (face_matrices.size() != slot.size())
      throw std::runtime_error("one face matrix per face is needed");
    double *values = static_cast<double *>(cholmod->matrix->x);
    std::fill_n(values, cholmod->matrix->nzmax, 0.);
    std::fill(coupling_value.begin(), coupling_value.end(), 0.);
    for (std::size_t f = 0; f < slot.size(); ++f)
      for (unsigned int e = 0; e < 6; ++e)
      {
        const long s = slot[f][e];
        if (s >= 0)
          values[s] += face_matrices[f][e];
        else if (s <= -2)
          coupling_value[-2 - s] += face_matrices[f][e];
      }
    auto &c = cholmod->common;
    cholmod_factorize(cholmod->matrix, cholmod->factor, &c);
    if (c.status == CHOLMOD_NOT_POSDEF
        || cholmod->factor->minor < cholmod->factor->n)
      throw std::runtime_error("the Laplacian is not positive definite "
                               "(a free part of the mesh has no fixed "
                               "vertex, or the weights are degenerate)");
    if (c.status < CHOLMOD_OK)
      throw std::runtime_error("CHOLMOD failed to factorise the matrix");
    seconds_factorise += seconds_since(start);
  }



  std::vector<std::array<double, 2>>
  FixedPatternSolver::solve(
    const std::vector<std::array<double, 2>> &fixed_values) const
  {
    const auto     start = Clock::now();
    auto          &c     = cholmod->common;
    cholmod_dense *rhs   = cholmod_zeros(free_count, 2, CHOLMOD_REAL, &c);
    double        *b     = static_cast<double *>(rhs->x);
    for (std::size_t k = 0; k < coupling.size(); ++k)
      for (unsigned int d = 0; d < 2; ++d)
        b[d * free_count + coupling[k].first]
          -= coupling_value[k] * fixed_values[coupling[k].second][d];
    cholmod_dense *x = cholmod_solve(CHOLMOD_A, cholmod->factor, rhs, &c);
    cholmod_free_dense(&rhs, &c);
    if (!x)
      throw std::runtime_error("CHOLMOD failed to solve");
    const double *u = static_cast<const double *>(x->x);

    std::vector<std::array<double, 2>> result(n_vertices);
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int d = 0; d < 2; ++d)
        result[v][d] = number[v] >= 0 ? u[d * free_count + number[v]]
                                      : fixed_values[-1 - number[v]][d];
    cholmod_free_dense(&x, &c);
    seconds_solve += seconds_since(start);
    return result;
  }
} // namespace sulcus
