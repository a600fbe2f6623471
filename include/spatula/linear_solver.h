#ifndef spatula_linear_solver_h
#define spatula_linear_solver_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <spatula/parameters.h>

#include <memory>
#include <vector>

namespace spatula
{
  /**
   * The sparse direct solver behind Newton, chosen by `Solver/Direct solver`.
   * Each is called through its own C interface rather than a wrapper, so that
   * the symbolic analysis (fill-reducing ordering) is done once per sparsity
   * pattern and only the numeric factorisation is repeated per Jacobian; then
   * one back-substitution per right-hand side (Newton corrections, the
   * predictor, inverse iteration). doc/performance.md compares them.
   */
  class DirectSolver
  {
  public:
    static std::unique_ptr<DirectSolver> create(Parameters::DirectSolverKind kind,
                                                std::size_t                  n_dofs);

    /// The solver `kind` stands for at n_dofs unknowns: `automatic` picks
    /// what was measured fastest there.
    static Parameters::DirectSolverKind chosen(Parameters::DirectSolverKind kind,
                                               std::size_t                  n_dofs);

    /// Below this many unknowns KLU factorises faster than MUMPS, above it
    /// MUMPS (doc/performance.md: KLU won every measurement below 12 000 on
    /// degree 1 and 2, MUMPS from 24 050 on degree 2 and 13 718 on degree 1).
    static constexpr std::size_t automatic_threshold = 12000;

    virtual ~DirectSolver() = default;

    void factorize(const dealii::SparseMatrix<double> &K);

    /// The values (in the solver's own order) of the matrix whose pivot
    /// order the factorisations in hand reuse: KLU's last full
    /// factorisation; empty for a solver that pivots every matrix afresh.
    /// A checkpoint keeps them, so that a resumed run pivots as the run
    /// that went on and gives the same round-off.
    virtual std::shared_ptr<const std::vector<double>> pivoted_values() const
    {
      return nullptr;
    }

    /// Factorise the matrix of K's pattern with these values, taken by
    /// pivoted_values() on the same mesh: the factorisations that follow
    /// reuse its pivots.
    virtual void restore_pivots(const dealii::SparseMatrix<double> &, const std::vector<double> &)
    {}

    /// rhs <- K^{-1} rhs. With `refine`, a solve improved by iterative
    /// refinement where K is nearly singular (path following's bordered
    /// solves at the fold need it); it is off otherwise, since Newton
    /// corrects far larger errors itself (doc/performance.md).
    virtual void solve(dealii::Vector<double> &rhs, const bool refine = false) const = 0;

  protected:
    /// The rows of K in compressed form with sorted column indices: row r
    /// holds columns Ai[Ap[r]..Ap[r+1]) and values Ax there. Read as
    /// compressed columns, the same arrays are K^T.
    std::vector<long>   Ap, Ai;
    std::vector<double> Ax;

    /// The arrays of pattern sp unless it is the one analysed (true if it
    /// is not); then Ax is to be filled and analyse_pattern(sp) called.
    bool adopt(const dealii::SparsityPattern &sp);
    /// analyse(), and sp is the pattern in hand once it succeeded.
    void analyse_pattern(const dealii::SparsityPattern &sp);

    virtual void analyse()         = 0;
    virtual void factorize_numeric() = 0;
    virtual void free_factors()    = 0;

  private:
    /// The pattern the analysis belongs to, and where deal.II's storage
    /// order (diagonal first) puts each entry in Ax.
    const dealii::SparsityPattern *pattern         = nullptr;
    std::size_t                    pattern_entries = 0;
    std::vector<std::size_t>       destination;
  };
} // namespace spatula

#endif
