// Hard cases of the load path: the pad peels at once (Type I at 90 degrees),
// it slides a long way under large friction forces before it lets go (Type I
// at 5 degrees), and a first load step far too large, which must be cut, not
// fail. The run at 90 degrees also serves the loading types: Type II at
// theta_sh = 0 is Type I at 90 degrees (model.md §5).

#include "hard_cases.h"

#include <cmath>

int main()
{
  const auto I90 = testing::hard_case("I-90", {"Loading/Peeling angle=90"});
  const auto II0 = testing::coarse_run("II-0", {"Loading/Type=II", "Loading/Shaft angle=0"});
  testing::check(I90.events.d && II0.events.d &&
                   std::abs(I90.events.alpha_star - II0.events.alpha_star) < 1e-2,
                 "Type II at theta_sh = 0 gives the alpha* of Type I at 90 degrees (0.01)",
                 testing::values(I90.events.alpha_star, II0.events.alpha_star));

  const auto I5 = testing::hard_case("I-5", {"Loading/Peeling angle=5"});
  testing::check(I5.F_T_max > 5. * I5.F_N_max && I5.events.d && I5.events.d->ubar > 300.,
                 "I-5: friction carries a tangential force several times the normal force, "
                 "and the pad slides hundreds of nm before it lets go",
                 testing::values(I5.F_T_max, I5.F_N_max, I5.events.d ? I5.events.d->ubar : 0.));

  const auto big = testing::hard_case("first-step-50nm",
                                      {"Loading/Peeling angle=30", "Step control/Initial step=50"},
                                      100., 50.);
  testing::check(big.n_step_cuts > 0 && big.records.size() > 1 && big.records[1].ubar < 50.,
                 "first-step-50nm: the 50 nm first step is cut",
                 testing::values(big.n_step_cuts, big.records.size() > 1 ? big.records[1].ubar : 0.));
}
