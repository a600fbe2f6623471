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

  std::optional<Fold> extrapolate_fold(const std::vector<StepRecord> &records, const double bracket)
  {
    if (records.size() < 3)
      return std::nullopt;
    const StepRecord &r0 = records[records.size() - 3], &r1 = records[records.size() - 2],
                     &r2 = records.back();
    const auto same_stretch = [&](const StepRecord &r) {
      return !r.jump && r.theta_sh == r2.theta_sh && r.n_dofs == r2.n_dofs &&
             r.W_mesh == r2.W_mesh;
    };
    if (!same_stretch(r0) || !same_stretch(r1) || !(r0.ubar < r1.ubar && r1.ubar < r2.ubar))
      return std::nullopt;
    // ubar - ubar_d = c x^2 + b x in x = alpha - alpha_d, through the three.
    const double x0 = r0.alpha - r2.alpha, x1 = r1.alpha - r2.alpha;
    if (x0 == 0. || x1 == 0. || x0 == x1)
      return std::nullopt;
    const double slope_12 = (r1.ubar - r2.ubar) / x1;
    const double slope_01 = (r1.ubar - r0.ubar) / (x1 - x0);
    const double c        = (slope_12 - slope_01) / -x0;
    const double b        = slope_12 - c * x1;
    if (!(c < 0.))
      return std::nullopt;
    const double x_c = -b / (2. * c), ahead = -b * b / (4. * c);
    // Ahead of d in the direction alpha moved, and within the bracket.
    if (x_c * -x1 <= 0. || ahead > 2. * bracket)
      return std::nullopt;
    return Fold{r2.ubar + ahead, r2.alpha + x_c};
  }
} // namespace spatula
