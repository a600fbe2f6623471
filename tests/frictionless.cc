// Frictionless Type I peeling (model.md §7): the traction is normal to the
// substrate, so the grip force has no tangential part, F_T = 0, alpha = 90
// degrees for any pull angle; and the reaction at RS equals minus the
// integrated pad traction (global equilibrium) at every step.

#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>

int main()
{
  for (const std::string angle : {"90", "45"})
    {
      const auto prm = testing::scene("output-frictionless-" + angle,
                                      {"Mesh/Cells along length=60",
                                       "Mesh/Cells through height=3",
                                       "Friction/Enabled=false",
                                       "Loading/Peeling angle=" + angle});
      spatula::PeelingProblem<2> problem(prm);
      const auto                 s = problem.run();
      testing::check(s.status == "detached" && s.events.d.has_value(),
                     angle + " degrees: the strip detaches", s.status);
      double ratio = 0., equilibrium = 0.;
      for (const auto &r : s.records)
        {
          if (r.F_N > 1e-3 * s.F_N_max)
            ratio = std::max(ratio, std::abs(r.F_T) / r.F_N);
          if (!r.jump)
            equilibrium = std::max(equilibrium, std::hypot(r.F_T - r.F_pad_T, r.F_N - r.F_pad_N));
        }
      testing::check(ratio < 1e-6, angle + " degrees: |F_T| < 1e-6 F_N at every step",
                     testing::values(ratio));
      testing::check(equilibrium < 1e-6 * s.F_res_max,
                     angle + " degrees: reaction at RS = -w_pad * integrated pad traction",
                     testing::values(equilibrium, s.F_res_max));
      testing::check(std::abs(s.events.alpha_star - 90.) < 1e-4,
                     angle + " degrees: alpha* = 90", testing::values(s.events.alpha_star));
    }
}
