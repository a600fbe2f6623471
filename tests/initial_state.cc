// The initial state (model.md §1, §7): the straight strip at d_eq is in
// equilibrium, so it needs no Newton correction, and its adhesion energy is
// -A_pad w_a.

#include <deal.II/lac/vector.h>

#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>

int main()
{
  // The reference discretisation: 240 x 12 cells of degree 2.
  const auto prm = testing::scene("output-initial", {});
  spatula::PeelingProblem<2> problem(prm);

  const spatula::AdhesionLaw law(prm.adhesion.hamaker, prm.adhesion.d0);
  const double A_pad = prm.geometry.pad_fraction * prm.geometry.length * prm.geometry.width;
  const double expected = -A_pad * law.work_of_adhesion();
  const double Pi_a0    = problem.initial_adhesion_energy();
  testing::check(std::abs(Pi_a0 / expected - 1.) < 1e-6,
                 "Pi_a0 = -A_pad w_a = -1518.65 aJ to 1e-6 relative",
                 testing::values(Pi_a0, expected));
  testing::check(std::abs(expected + 1518.65) < 0.01, "A_pad w_a = 1518.65 aJ",
                 testing::values(expected));

  dealii::Vector<double> R;
  problem.system().constrained_residual(problem.solution(), R);
  testing::check(R.linfty_norm() < 0.01 * prm.solver.residual_tolerance,
                 "residual of the initial state below 1/100 of the tolerance: no Newton "
                 "correction",
                 testing::values(R.linfty_norm()));

  const auto r = problem.observe();
  testing::check(r.F_res == 0. && std::abs(r.Pi_int) < 1e-12 && std::abs(r.contact_length - 150.) < 1e-9,
                 "no force, no strain energy, the whole pad in contact",
                 testing::values(r.F_res, r.Pi_int, r.contact_length));
}
