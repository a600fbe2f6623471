// The sticking penalty regularises the friction law; alpha* must not depend
// on it: ten times the penalty moves alpha* by less than 0.02 degrees.

#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>

int main()
{
  double alpha[2];
  int    run = 0;
  for (const std::string penalty : {"200", "2000"})
    {
      spatula::PeelingProblem<2> problem(testing::scene(
        "output-penalty-" + penalty,
        {"Mesh/Cells along length=60", "Mesh/Cells through height=3",
         "Loading/Peeling angle=30", "Friction/Penalty=" + penalty}));
      const auto s = problem.run();
      testing::check(s.status == "detached", "penalty " + penalty + " GPa/nm: detaches", s.status);
      alpha[run++] = s.events.alpha_star;
    }
  testing::check(std::abs(alpha[0] - alpha[1]) < 2e-2,
                 "alpha* changes by less than 0.02 degrees with 10 x the penalty",
                 testing::values(alpha[0], alpha[1]));
}
