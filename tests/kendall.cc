// Kendall's steady peeling (model.md §7) on a thin frictionless strip,
// h = 2 nm, pulled at 90 degrees: once the peel front has left the shaft,
// its force sits on a plateau at Kendall's value with stretching,
// f (1 - cos theta) + f^2 / (2 E' h) = w_a.

#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>

int main()
{
  const auto prm = testing::scene("output-kendall",
                                  {"Geometry/Height=2",
                                   "Mesh/Cells along length=400",
                                   "Mesh/Cells through height=4",
                                   "Friction/Enabled=false",
                                   "Loading/Peeling angle=90",
                                   "Loading/Maximum displacement=140"});
  spatula::PeelingProblem<2> problem(prm);
  const auto                 s = problem.run();

  const spatula::AdhesionLaw law(prm.adhesion.hamaker, prm.adhesion.d0);
  const double E_plane = prm.material.youngs_modulus / (1. - std::pow(prm.material.poisson_ratio, 2));
  const double w_a     = law.work_of_adhesion();
  // f + f^2 / (2 E' h) = w_a at 90 degrees
  const double a       = 1. / (2. * E_plane * prm.geometry.height);
  const double f       = (-1. + std::sqrt(1. + 4. * a * w_a)) / (2. * a);
  const double kendall = f * prm.geometry.width;
  testing::check(std::abs(kendall - 10.09) < 0.005, "Kendall with stretching: 10.09 nN",
                 testing::values(kendall));

  // The middle of the pad: 40 % to 80 % of it still in contact.
  const double pad = prm.geometry.pad_fraction * prm.geometry.length;
  double       worst = 0.;
  unsigned int n     = 0;
  for (const auto &r : s.records)
    if (r.contact_length > 0.4 * pad && r.contact_length < 0.8 * pad)
      {
        worst = std::max(worst, std::abs(r.F_res / kendall - 1.));
        ++n;
      }
  testing::check(n >= 20, "at least 20 steps over the middle of the pad", testing::values(n));
  testing::check(worst < 5e-3, "force within 0.5 % of Kendall's over the middle of the pad",
                 testing::values(worst));
}
