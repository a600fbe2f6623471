#include <deal.II/base/exceptions.h>

#include <spatula/linear_solver.h>

#include <umfpack.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace spatula
{
  DirectSolver::DirectSolver()
    : control(UMFPACK_CONTROL)
  {
    umfpack_dl_defaults(control.data());
  }

  DirectSolver::~DirectSolver()
  {
    free_numeric();
    free_symbolic();
  }

  void DirectSolver::free_symbolic()
  {
    if (symbolic)
      umfpack_dl_free_symbolic(&symbolic);
    symbolic = nullptr;
  }

  void DirectSolver::free_numeric()
  {
    if (numeric)
      umfpack_dl_free_numeric(&numeric);
    numeric = nullptr;
  }

  void DirectSolver::analyse(const dealii::SparseMatrix<double> &K)
  {
    const auto &sp = K.get_sparsity_pattern();
    const long  n  = sp.n_rows();
    Ap.assign(n + 1, 0);
    Ai.clear();
    Ai.reserve(sp.n_nonzero_elements());
    destination.resize(sp.n_nonzero_elements());
    std::vector<std::pair<long, std::size_t>> row;
    std::size_t                               position = 0;
    for (long r = 0; r < n; ++r)
      {
        row.clear();
        for (auto it = sp.begin(r); it != sp.end(r); ++it, ++position)
          row.emplace_back(it->column(), position);
        std::sort(row.begin(), row.end());
        for (const auto &[column, p] : row)
          {
            destination[p] = Ai.size();
            Ai.push_back(column);
          }
        Ap[r + 1] = Ai.size();
      }
    Ax.resize(Ai.size());

    free_numeric();
    free_symbolic();
    const int status =
      umfpack_dl_symbolic(n, n, Ap.data(), Ai.data(), nullptr, &symbolic, nullptr, nullptr);
    if (status != UMFPACK_OK)
      throw std::runtime_error("UMFPACK symbolic analysis failed with status " +
                               std::to_string(status));
    pattern         = &sp;
    pattern_entries = sp.n_nonzero_elements();
  }

  void DirectSolver::reset()
  {
    free_numeric();
    free_symbolic();
    pattern = nullptr;
  }

  void DirectSolver::factorize(const dealii::SparseMatrix<double> &K)
  {
    if (&K.get_sparsity_pattern() != pattern ||
        K.get_sparsity_pattern().n_nonzero_elements() != pattern_entries)
      analyse(K);

    std::size_t p = 0;
    for (auto it = K.begin(); it != K.end(); ++it, ++p)
      Ax[destination[p]] = it->value();

    free_numeric();
    const int status =
      umfpack_dl_numeric(Ap.data(), Ai.data(), Ax.data(), symbolic, &numeric, nullptr, nullptr);
    // A singular matrix still gets a factorisation; Newton then fails on the
    // residual, which is the verdict that counts.
    if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix)
      throw std::runtime_error("UMFPACK numeric factorisation failed with status " +
                               std::to_string(status));
  }

  void DirectSolver::solve(dealii::Vector<double> &rhs, const bool refine) const
  {
    x.resize(rhs.size());
    control[UMFPACK_IRSTEP] = refine ? 2 : 0;
    // The arrays hold K^T in CSC form, so K x = b is UMFPACK's A^T x = b.
    const int status = umfpack_dl_solve(UMFPACK_At,
                                        Ap.data(),
                                        Ai.data(),
                                        Ax.data(),
                                        x.data(),
                                        rhs.begin(),
                                        numeric,
                                        control.data(),
                                        nullptr);
    if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix)
      throw std::runtime_error("UMFPACK solve failed with status " + std::to_string(status));
    std::copy(x.begin(), x.end(), rhs.begin());
  }
} // namespace spatula
