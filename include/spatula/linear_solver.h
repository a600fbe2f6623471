#ifndef spatula_linear_solver_h
#define spatula_linear_solver_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace spatula
{
  /**
   * The sparse direct solver behind Newton: UMFPACK, called directly so that
   * the symbolic analysis (fill-reducing ordering) is done once per sparsity
   * pattern and only the numeric factorisation is repeated per Jacobian.
   * Then one back-substitution per right-hand side (Newton corrections, the
   * predictor, inverse iteration), without UMFPACK's iterative refinement
   * unless asked for: it made a back-substitution 4 to 10 times slower and
   * moved the solution by 1e-13 of its size (doc/performance.md); Newton
   * corrects far larger errors itself. The bordered solves of path
   * following at the fold, where K is nearly singular, do need it.
   */
  class DirectSolver
  {
  public:
    DirectSolver();
    ~DirectSolver();
    DirectSolver(const DirectSolver &)            = delete;
    DirectSolver &operator=(const DirectSolver &) = delete;

    void factorize(const dealii::SparseMatrix<double> &K);

    /// Forget the symbolic analysis: the pattern has been rebuilt in place
    /// (a mesh change) and may have the same size.
    void reset();

    /// rhs <- K^{-1} rhs, with UMFPACK's two steps of iterative refinement
    /// if `refine`.
    void solve(dealii::Vector<double> &rhs, const bool refine = false) const;

  private:
    void analyse(const dealii::SparseMatrix<double> &K);
    void free_symbolic();
    void free_numeric();

    /// The pattern the symbolic analysis belongs to.
    const dealii::SparsityPattern *pattern = nullptr;
    std::size_t                    pattern_entries = 0;

    /// The CSR arrays of K, read by UMFPACK as the CSC arrays of K^T, with
    /// the column indices of each row sorted; `destination` maps deal.II's
    /// storage order (diagonal first) to them.
    std::vector<long>        Ap, Ai;
    std::vector<double>      Ax;
    std::vector<std::size_t> destination;

    void *symbolic = nullptr;
    void *numeric  = nullptr;
    mutable std::vector<double> control;
    mutable std::vector<double> x;
  };
} // namespace spatula

#endif
