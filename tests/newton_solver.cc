// NewtonSolver on small systems with known Newton iterates: KINSOL's own
// residual probe after each linear solve (a difference quotient for J p) is
// answered from the linear model, so the residual is assembled once per
// iterate, and the iterates are those of a plain Newton loop; with the line
// search, whose sufficient-decrease test uses that J p, Newton still reaches
// the root of arctan from where the full step diverges.

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <spatula/newton_solver.h>

#include "tests.h"

#include <cmath>

using dealii::FullMatrix;
using dealii::Vector;
using spatula::NewtonSolver;

namespace
{
  const double b[4] = {1., 2., -1., 0.5};

  /// F_i = u_i + 0.3 u_i^3 + 0.1 sum_j u_j^2 - b_i.
  void residual(const Vector<double> &u, Vector<double> &F)
  {
    F.reinit(u.size());
    double sum = 0.;
    for (unsigned int j = 0; j < u.size(); ++j)
      sum += u(j) * u(j);
    for (unsigned int i = 0; i < u.size(); ++i)
      F(i) = u(i) + 0.3 * u(i) * u(i) * u(i) + 0.1 * sum - b[i];
  }

  FullMatrix<double> jacobian(const Vector<double> &u)
  {
    FullMatrix<double> J(u.size(), u.size());
    for (unsigned int i = 0; i < u.size(); ++i)
      for (unsigned int j = 0; j < u.size(); ++j)
        J(i, j) = (i == j ? 1. + 0.9 * u(i) * u(i) : 0.) + 0.2 * u(j);
    return J;
  }

  /// The system with counters of its residual assemblies and Jacobians.
  struct Counted
  {
    unsigned int         residuals = 0, jacobians = 0;
    FullMatrix<double>   inverse;
    NewtonSolver::System system;

    template <typename R, typename J>
    Counted(R r, J j)
    {
      system.residual = [this, r](const Vector<double> &u, Vector<double> &F) {
        ++residuals;
        r(u, F);
        return true;
      };
      system.setup_jacobian = [this, j](const Vector<double> &u) {
        ++jacobians;
        inverse.reinit(u.size(), u.size());
        inverse.invert(j(u));
        return true;
      };
      system.solve_jacobian = [this](Vector<double> &rhs) {
        Vector<double> x(rhs.size());
        inverse.vmult(x, rhs);
        rhs = x;
      };
    }
  };
} // namespace

int main()
{
  using testing::check;
  using testing::values;
  spatula::Parameters::Solver prm;

  // Plain Newton against the same iteration written out.
  {
    // KINSOL caps a step at 1000 times |u0| (at 1 for u0 = 0): a start
    // away from zero leaves every step whole.
    Counted        counted(residual, jacobian);
    Vector<double> u(4);
    u                 = 1.;
    const auto result = NewtonSolver(prm).solve(counted.system, u);

    Vector<double> v(4), F;
    v = 1.;
    std::vector<double> history;
    for (unsigned int k = 0; k < 25; ++k)
      {
        residual(v, F);
        history.push_back(F.linfty_norm());
        if (F.linfty_norm() <= prm.residual_tolerance)
          break;
        FullMatrix<double> inverse(4, 4);
        inverse.invert(jacobian(v));
        Vector<double> p(4);
        inverse.vmult(p, F);
        v -= p;
      }
    double largest = 0.;
    for (unsigned int k = 0; k < std::min(history.size(), result.residual_history.size()); ++k)
      largest = std::max(largest,
                         std::abs(history[k] - result.residual_history[k]) /
                           std::max(history[k], 1e-12 * history[0]));
    Vector<double> d = u;
    d -= v;
    check(result.converged && result.iterations + 1 == history.size(),
          "plain Newton converges in the iterations of the loop written out",
          values(result.converged, result.iterations, history.size()));
    check(result.residual_history.size() == history.size() && largest < 1e-10 &&
            d.linfty_norm() < 1e-12,
          "the same residual history and root",
          values(result.residual_history.size(), largest, d.linfty_norm()));
    // One residual per iterate (the first and each new one); KINSOL's probe
    // after each solve would make it one more per Jacobian.
    check(counted.jacobians == result.iterations && counted.residuals == result.iterations + 1,
          "one residual assembly per iterate, none for KINSOL's probe",
          values(counted.jacobians, counted.residuals, result.iterations));
  }

  // arctan(u_i - c_i): the full Newton step from 2 away diverges (beyond
  // about 1.39); the line search takes it to the root.
  {
    const double c[3]  = {0.5, -1., 2.};
    const auto   atan_r = [&](const Vector<double> &u, Vector<double> &F) {
      F.reinit(u.size());
      for (unsigned int i = 0; i < u.size(); ++i)
        F(i) = std::atan(u(i) - c[i]);
    };
    const auto atan_j = [&](const Vector<double> &u) {
      FullMatrix<double> J(u.size(), u.size());
      for (unsigned int i = 0; i < u.size(); ++i)
        J(i, i) = 1. / (1. + (u(i) - c[i]) * (u(i) - c[i]));
      return J;
    };
    Vector<double> start(3);
    for (unsigned int i = 0; i < 3; ++i)
      start(i) = c[i] + 2.;

    Counted        plain(atan_r, atan_j);
    Vector<double> u = start;
    const auto     full = NewtonSolver(prm).solve(plain.system, u);
    check(!full.converged, "full Newton steps from 2 away do not converge",
          values(full.converged, full.residual_norm));

    prm.strategy = spatula::Parameters::Strategy::linesearch;
    Counted searched(atan_r, atan_j);
    u                 = start;
    const auto result = NewtonSolver(prm).solve(searched.system, u);
    double     error  = 0.;
    for (unsigned int i = 0; i < 3; ++i)
      error = std::max(error, std::abs(u(i) - c[i]));
    check(result.converged && error < 1e-9, "the line search reaches the root",
          values(result.converged, result.iterations, error));
  }
  return 0;
}
