// The loading types agree where they coincide (model.md §5): Type II at
// theta_sh = 90 is Type III at 90 degrees. (Type II at theta_sh = 0 against
// Type I at 90 degrees is checked in hard_peeling, which has that run.)

#include "coarse_run.h"

#include <cmath>

int main()
{
  const auto II90  = testing::coarse_run("II-90", {"Loading/Type=II", "Loading/Shaft angle=90"});
  const auto III90 = testing::coarse_run("III-90", {"Loading/Type=III", "Loading/Shaft angle=90"});
  testing::check(II90.events.d && III90.events.d &&
                   std::abs(II90.events.alpha_star - III90.events.alpha_star) < 1e-2,
                 "Type II at theta_sh = 90 gives the alpha* of Type III at 90 degrees (0.01)",
                 testing::values(II90.events.alpha_star, III90.events.alpha_star));
  bool rotated = false;
  for (const auto &r : II90.records)
    rotated = rotated || (r.theta_sh > 89.999 && r.ubar == 0.);
  testing::check(rotated, "the shaft is rotated to 90 degrees before the pull");
}
