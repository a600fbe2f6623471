#include <spatula/observables.h>

#include <cmath>

namespace spatula
{
  void PeelingEvents::observe(const std::vector<StepRecord> &records, const double Pi_a0)
  {
    const StepRecord &now = records.back();
    if (!c || now.F_res > c->F_res)
      c = now;

    // b: the pad starts to peel. With friction, alpha has its first local
    // maximum there (Type I), unless the shaft is rotated: then alpha rises
    // until just before d, and b is where Pi_a leaves -Pi_a0, as without
    // friction, where alpha stays at 90 degrees.
    if (!adhesion_leaves && now.Pi_a > -(1. - 1e-3) * std::abs(Pi_a0) && now.F_res > 0)
      adhesion_leaves = now;
    if (!first_alpha_maximum && records.size() >= 3)
      {
        const StepRecord &mid        = records[records.size() - 2];
        const StepRecord &old        = records[records.size() - 3];
        constexpr double  resolution = 1e-6; // degrees
        if (!mid.jump && old.F_res > 0 && mid.F_res > 0 && mid.alpha > old.alpha + resolution &&
            mid.alpha > now.alpha + resolution)
          first_alpha_maximum = mid;
      }
    b = first_alpha_maximum && first_alpha_maximum->step <= c->step ? first_alpha_maximum :
                                                                      adhesion_leaves;
  }
} // namespace spatula
