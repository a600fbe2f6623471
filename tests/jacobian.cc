// The assembled Jacobian (bulk + adhesion, then + friction with sticking,
// slipping and free pad points all present) against central differences of
// the residual, at deformed, partly peeled states taken from real runs.

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <spatula/friction_effect.h>
#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>
#include <random>

using namespace dealii;

namespace
{
  /// Largest relative mismatch between K v and (R(u+hv) - R(u-hv)) / 2h.
  double jacobian_error(const spatula::PeelingProblem<2> &problem,
                        const Vector<double>             &u,
                        const unsigned int                samples)
  {
    const auto &disc = problem.discretisation();
    const auto &c    = problem.system().constraints();
    SparseMatrix<double> K(disc.sparsity_pattern);
    problem.system().jacobian(u, K);

    std::mt19937                           random(7);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    double                                 error = 0.;
    for (unsigned int s = 0; s < samples; ++s)
      {
        Vector<double> v(u.size());
        for (unsigned int i = 0; i < v.size(); ++i)
          v(i) = c.is_constrained(i) ? 0. : uniform(random);
        c.distribute(v);
        Vector<double> Kv(u.size()), Rp, Rm;
        K.vmult(Kv, v);
        const double   h  = 1e-7;
        Vector<double> up = u, um = u;
        up.add(h, v);
        um.add(-h, v);
        problem.system().residual(up, Rp);
        problem.system().residual(um, Rm);
        c.condense(Rp);
        c.condense(Rm);
        Rp -= Rm;
        Rp /= 2 * h;
        for (unsigned int i = 0; i < u.size(); ++i)
          if (c.is_constrained(i))
            Kv(i) = 0.;
        Rp -= Kv;
        error = std::max(error, Rp.linfty_norm() / Kv.linfty_norm());
      }
    return error;
  }

  /// The converged state, moved off the slip surfaces by a small random
  /// displacement (a point exactly on its slip surface has one-sided
  /// derivatives, which differences cannot see).
  Vector<double> perturbed(const spatula::PeelingProblem<2> &problem)
  {
    Vector<double>                         u = problem.solution();
    std::mt19937                           random(3);
    std::uniform_real_distribution<double> uniform(-1e-3, 1e-3);
    const auto                            &c = problem.system().constraints();
    for (unsigned int i = 0; i < u.size(); ++i)
      if (!c.is_constrained(i))
        u(i) += uniform(random);
    problem.discretisation().hanging_node_constraints.distribute(u);
    return u;
  }
} // namespace

int main()
{
  {
    // Frictionless, pulled at 90 degrees until about a third of the pad
    // has peeled.
    const auto prm = testing::scene("output-jacobian-adhesion",
                                    {"Mesh/Cells along length=60",
                                     "Mesh/Cells through height=3",
                                     "Friction/Enabled=false",
                                     "Loading/Maximum displacement=40"});
    spatula::PeelingProblem<2> problem(prm);
    problem.run();
    const auto r = problem.observe();
    testing::check(r.contact_length > 40. && r.contact_length < 140.,
                   "frictionless state is partly peeled", testing::values(r.contact_length));
    const double e = jacobian_error(problem, perturbed(problem), 5);
    testing::check(e < 1e-6, "bulk + adhesion Jacobian = differences of R to 1e-6",
                   testing::values(e));
  }
  {
    // With friction at 30 degrees, while the slip zone spreads.
    const auto prm = testing::scene("output-jacobian-friction",
                                    {"Mesh/Cells along length=60",
                                     "Mesh/Cells through height=3",
                                     "Loading/Peeling angle=30",
                                     "Loading/Maximum displacement=20"});
    spatula::PeelingProblem<2> problem(prm);
    problem.run();
    const Vector<double> u = perturbed(problem);

    const auto *friction = problem.pad_effects().find<spatula::FrictionEffect<2>>();
    const auto &history  = *problem.pad_effects().history_of<spatula::FrictionEffect<2>>(
      problem.converged_state().history);
    const auto  x        = problem.assembler().pad_positions(u);
    unsigned int n[3]    = {0, 0, 0};
    for (unsigned int q = 0; q < x.size(); ++q)
      ++n[static_cast<int>(
        friction->law.evaluate(x[q][0] - history.anchor[q], x[q][1]).state)];
    testing::check(n[0] > 0 && n[1] > 0 && n[2] > 0,
                   "free, sticking and slipping pad points all present",
                   testing::values(n[0], n[1], n[2]));
    const double e = jacobian_error(problem, u, 5);
    testing::check(e < 1e-6, "bulk + adhesion + friction Jacobian = differences of R to 1e-6",
                   testing::values(e));
  }
}
