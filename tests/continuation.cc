// A coarse pad at 30 degrees has an intermediate instability before the
// final snap-off: the run passes it by continuation, records it, reaches the
// snap-off, and alpha* does not depend on the continuation's viscosity.

#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>

int main()
{
  const std::vector<std::string> coarse = {"Mesh/Cells along length=80",
                                           "Mesh/Cells through height=4",
                                           "Loading/Peeling angle=30"};
  double       alpha[2];
  unsigned int run = 0;
  for (const std::string viscosity : {"1e-2", "1e-1"})
    {
      auto overrides = coarse;
      overrides.push_back("Continuation/Initial viscosity=" + viscosity);
      spatula::PeelingProblem<2> problem(testing::scene("output-continuation-" + viscosity, overrides));
      const auto                 s = problem.run();
      unsigned int               intermediate = 0;
      bool                       recorded     = true;
      for (const auto &j : s.jumps)
        if (j.limit_point() && !j.ends_contact)
          {
            ++intermediate;
            recorded = recorded && j.energy_released > 0. && j.ubar > 0. &&
                       std::abs(j.viscous_work / j.energy_released - 1.) < 0.25;
          }
      testing::check(intermediate >= 1 && recorded,
                     "viscosity " + viscosity +
                       ": an intermediate jump is passed and recorded (energy released, "
                       "viscous work within 25 % of it)",
                     testing::values(intermediate));
      testing::check(s.status == "detached" && s.events.d && s.jumps.back().ends_contact,
                     "viscosity " + viscosity + ": the run goes on to the final snap-off",
                     s.status);
      alpha[run++] = s.events.alpha_star;
    }
  testing::check(std::abs(alpha[0] - alpha[1]) < 1e-2,
                 "alpha* independent of the continuation viscosity (0.01 degrees)",
                 testing::values(alpha[0], alpha[1]));
}
