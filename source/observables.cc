#include <spatula/observables.h>

#include <cmath>

namespace spatula
{
  void PeelingEvents::observe(const std::vector<StepRecord> &records, const double Pi_a0)
  {
    const StepRecord &now = records.back();
    if (!c || now.F_res > c->F_res)
      c = now;

    // b: the pad starts to peel, where alpha has its first local maximum.
    // Without friction alpha stays at 90 degrees; there b is where Pi_a
    // leaves -Pi_a0.
    if (b || records.size() < 3)
      return;
    const StepRecord &mid = records[records.size() - 2];
    const StepRecord &old = records[records.size() - 3];
    constexpr double  resolution = 1e-6; // degrees
    if (!mid.jump && old.F_res > 0 && mid.alpha > old.alpha + resolution && mid.alpha > now.alpha + resolution &&
        mid.F_res > 0)
      b = mid;
    else if (now.Pi_a > -(1. - 1e-3) * std::abs(Pi_a0) && now.F_res > 0 &&
             std::abs(now.F_T) < 1e-6 * std::abs(now.F_N))
      b = now;
  }
} // namespace spatula
