// The three direct solvers behind Newton (Solver/Direct solver) solve the
// same systems. On the Jacobian of the coarse test scene 10 nm into the pull
// (pad points sticking, slipping and free, hanging on no constraint) each
// solution satisfies K x = b to round-off and agrees with UMFPACK's, with
// and without iterative refinement; a factorisation of another pattern
// analyses that pattern afresh, and K after it gives K's solution; a singular
// matrix gives a non-finite solution, so that Newton fails and the step is
// cut, instead of an exception. Whole runs to detachment with KLU and MUMPS
// follow UMFPACK's: the same status, alpha* and number of steps. `auto`
// takes KLU below its threshold of unknowns and MUMPS from there.
// The whole runs pull at 30 deg, the reference scene's angle. At the
// program's default of 90 deg this mesh passes 35 instabilities before d
// (with UMFPACK), and the damped flow's landing at ubar = 32.264 nm ends
// with a residual next to KINSOL's test of an initial guess (1e-11):
// round-off decides whether Newton takes 0 or 1 iteration there, and with
// it whether the next load step's first cut converges, so that runs with
// different solvers part there (alpha* 2e-4 deg apart).

#include <deal.II/lac/sparsity_pattern.h>

#include <spatula/linear_solver.h>

#include "coarse_run.h"

#include <cmath>
#include <utility>

namespace
{
  using Kind = spatula::Parameters::DirectSolverKind;

  /// max |K x - b| / max |b|
  double relative_residual(const dealii::SparseMatrix<double> &K,
                           const dealii::Vector<double>       &x,
                           const dealii::Vector<double>       &b)
  {
    dealii::Vector<double> r(b.size());
    K.vmult(r, x);
    r -= b;
    return r.linfty_norm() / b.linfty_norm();
  }
} // namespace

int main()
{
  const std::vector<std::pair<Kind, std::string>> solvers = {{Kind::umfpack, "UMFPACK"},
                                                             {Kind::klu, "KLU"},
                                                             {Kind::mumps, "MUMPS"}};

  spatula::PeelingProblem<2> problem(testing::scene(
    "output-state",
    {"Mesh/Cells along length=60", "Mesh/Cells through height=3", "Loading/Maximum displacement=10"}));
  problem.run();
  const auto                  &u           = problem.solution();
  const auto                  &constraints = problem.system().constraints();
  dealii::SparseMatrix<double> K(problem.discretisation().sparsity_pattern);
  dealii::Vector<double>       b(u.size());
  problem.system().jacobian(u, K);
  problem.system().residual(u, b);
  constraints.condense(b);

  // A singular copy: one free row of zeros.
  dealii::SparseMatrix<double> singular(problem.discretisation().sparsity_pattern);
  singular.copy_from(K);
  unsigned int row = u.size() / 2;
  while (constraints.is_constrained(row))
    ++row;
  for (auto it = singular.begin(row); it != singular.end(row); ++it)
    it->value() = 0.;

  // Another pattern: a tridiagonal matrix, 2 on the diagonal, -1 beside it.
  const unsigned int     n = 7;
  dealii::SparsityPattern tridiagonal(n, n, 3);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = (i > 0 ? i - 1 : 0); j <= std::min(i + 1, n - 1); ++j)
      tridiagonal.add(i, j);
  tridiagonal.compress();
  dealii::SparseMatrix<double> T(tridiagonal);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = (i > 0 ? i - 1 : 0); j <= std::min(i + 1, n - 1); ++j)
      T.set(i, j, i == j ? 2. : -1.);
  dealii::Vector<double> ones(n);
  ones = 1.;

  dealii::Vector<double> reference;
  for (const auto &[kind, name] : solvers)
    {
      const auto             solver = spatula::DirectSolver::create(kind, b.size());
      dealii::Vector<double> x      = b;
      solver->factorize(K);
      solver->solve(x);
      if (reference.size() == 0)
        reference = x;
      dealii::Vector<double> difference = x;
      difference -= reference;
      const double r_plain = relative_residual(K, x, b);
      testing::check(r_plain < 1e-10 &&
                       difference.linfty_norm() < 1e-10 * reference.linfty_norm(),
                     name + ": K x = b to 1e-10 and the solution of UMFPACK to 1e-10",
                     testing::values(r_plain, difference.linfty_norm() / reference.linfty_norm()));

      dealii::Vector<double> refined = b;
      solver->solve(refined, true);
      const double r_refined = relative_residual(K, refined, b);
      testing::check(r_refined < 1e-12 && r_refined <= 2. * r_plain,
                     name + ": iterative refinement keeps the residual at round-off",
                     testing::values(r_refined, r_plain));

      // A matrix of another pattern, then K again.
      dealii::Vector<double> y = ones;
      solver->factorize(T);
      solver->solve(y);
      const double           r_tri = relative_residual(T, y, ones);
      dealii::Vector<double> again = b;
      solver->factorize(K);
      solver->solve(again);
      again -= x;
      testing::check(r_tri < 1e-14 && again.linfty_norm() <= 1e-12 * x.linfty_norm(),
                     name + ": another pattern, and K again after it, are analysed afresh",
                     testing::values(r_tri, again.linfty_norm() / x.linfty_norm()));

      dealii::Vector<double> z = b;
      bool                   thrown = false;
      try
        {
          solver->factorize(singular);
          solver->solve(z);
        }
      catch (...)
        {
          thrown = true;
        }
      testing::check(!thrown && !std::isfinite(z.linfty_norm()),
                     name + ": a singular matrix gives a non-finite solution, no exception",
                     testing::values(thrown, z.linfty_norm()));
    }

  const std::size_t threshold = spatula::DirectSolver::automatic_threshold;
  testing::check(spatula::DirectSolver::chosen(Kind::automatic, threshold - 1) == Kind::klu &&
                   spatula::DirectSolver::chosen(Kind::automatic, threshold) == Kind::mumps &&
                   spatula::DirectSolver::chosen(Kind::umfpack, threshold) == Kind::umfpack,
                 "auto: KLU below the threshold, MUMPS from it; a named solver is kept");

  const std::string at_30   = "Loading/Peeling angle=30";
  const auto        umfpack = testing::coarse_run("run-UMFPACK", {"Solver/Direct solver=UMFPACK", at_30});
  for (const auto &[kind, name] : solvers)
    if (kind != Kind::umfpack)
      {
        const auto run = testing::coarse_run("run-" + name, {"Solver/Direct solver=" + name, at_30});
        testing::check(
          run.status == "detached" && umfpack.status == "detached" &&
            std::abs(run.events.alpha_star - umfpack.events.alpha_star) < 1e-4 &&
            run.n_steps == umfpack.n_steps,
          name + ": a whole run gives UMFPACK's alpha* to 1e-4 degrees in as many steps",
          testing::values(run.status, run.events.alpha_star, umfpack.events.alpha_star,
                          run.n_steps, umfpack.n_steps));
      }
}
