#ifndef spatula_linear_solver_h
#define spatula_linear_solver_h

#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

namespace spatula
{
  /**
   * The sparse direct solver behind Newton: factorise once per Jacobian,
   * back-substitute for every right-hand side (Newton corrections, the
   * predictor, inverse iteration).
   */
  class DirectSolver
  {
  public:
    void factorize(const dealii::SparseMatrix<double> &K)
    {
      umfpack.factorize(K);
    }

    /// rhs <- K^{-1} rhs (or K^{-T} rhs).
    void solve(dealii::Vector<double> &rhs, const bool transpose = false) const
    {
      umfpack.solve(rhs, transpose);
    }

  private:
    dealii::SparseDirectUMFPACK umfpack;
  };
} // namespace spatula

#endif
