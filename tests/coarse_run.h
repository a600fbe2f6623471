#ifndef spatula_coarse_run_h
#define spatula_coarse_run_h

// A run of the default scene on the coarse test mesh (60 x 3 cells of
// degree 2) with further overrides, quiet, in output-NAME.

#include <spatula/friction_effect.h>
#include <spatula/peeling_problem.h>

#include "tests.h"

#include <string>
#include <vector>

namespace testing
{
  /// The friction history of a problem's converged state (null without
  /// friction).
  inline const spatula::ContactHistory *friction_history(const spatula::PeelingProblem<2> &p)
  {
    return p.pad_effects().history_of<spatula::FrictionEffect<2>>(p.converged_state().history);
  }

  inline spatula::RunSummary coarse_run(const std::string              &name,
                                        const std::vector<std::string> &overrides)
  {
    std::vector<std::string> o = {"Mesh/Cells along length=60", "Mesh/Cells through height=3"};
    o.insert(o.end(), overrides.begin(), overrides.end());
    spatula::PeelingProblem<2> problem(scene("output-" + name, o));
    return problem.run();
  }
} // namespace testing

#endif
