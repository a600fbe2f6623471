// Hard cases of the friction law: friction coefficient 1, and s_cut = 0,
// where the sliding threshold vanishes at d_eq, the gap at which the attached
// pad rests. There the stick region |g| < T_sl / eps_t closes and the slip
// direction of resting points flips between Newton iterations; the minimum
// stick width keeps it open, and alpha* must not depend on that width.

#include "hard_cases.h"

#include <cmath>

int main()
{
  testing::hard_case("mu-1", {"Friction/Coefficient=1"});

  const auto narrow =
    testing::hard_case("s_cut-0", {"Friction/s_cut=0", "Friction/Minimum stick width=1e-4"});
  const auto wide =
    testing::run_case("s_cut-0-wide", {"Friction/s_cut=0", "Friction/Minimum stick width=1e-3"}, 2.);
  testing::check(wide.status == "detached" && narrow.events.d && wide.events.d &&
                   std::abs(narrow.events.alpha_star - wide.events.alpha_star) < 0.02,
                 "s_cut-0: alpha* independent of the minimum stick width (1e-4 and 1e-3 nm, "
                 "0.02 degrees)",
                 testing::values(wide.status, narrow.events.alpha_star, wide.events.alpha_star));
}
