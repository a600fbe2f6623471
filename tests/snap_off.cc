// The snap-off ends the run wherever the shaft points (model.md §6): Type III
// at 60 degrees peels along a rotated shaft and leaves a remnant of contact
// at the pad's free end after the snap. The snap must still be taken for
// detachment, d must be a limit point, and alpha* must be the one of Type I
// (the critical angle does not depend on the loading) instead of the angle
// at which the remnant finally lets go.

#include "coarse_run.h"

#include <cmath>

int main()
{
  const auto III = testing::coarse_run("III-60", {"Loading/Type=III", "Loading/Shaft angle=60"});
  const auto I   = testing::coarse_run("I-30", {"Loading/Type=I", "Loading/Peeling angle=30"});
  const auto &ev = III.events;
  testing::check(III.status == "detached" && ev.d && ev.e && !III.jumps.empty() &&
                   III.jumps.back().detached && III.jumps.back().limit_point(),
                 "Type III at 60 degrees ends at a snap-off from a limit point",
                 testing::values(III.status, III.jumps.size()));
  testing::check(ev.d && ev.e && std::abs(ev.e->Pi_a) < 0.05 * std::abs(III.Pi_a0) &&
                   std::abs(ev.d->Pi_a) > 0.05 * std::abs(III.Pi_a0),
                 "the snap takes the adhesion from above to below 5 % of Pi_a0",
                 ev.d && ev.e ? testing::values(ev.d->Pi_a, ev.e->Pi_a, III.Pi_a0) : "");
  testing::check(ev.b && ev.c && ev.d && ev.e && ev.b->ubar <= ev.c->ubar &&
                   ev.c->ubar < ev.d->ubar && ev.d->ubar < ev.e->ubar,
                 "events ordered b <= c < d < e",
                 ev.b && ev.c && ev.d && ev.e ?
                   testing::values(ev.b->ubar, ev.c->ubar, ev.d->ubar, ev.e->ubar) : "");
  testing::check(I.events.d && ev.d && std::abs(ev.alpha_star - I.events.alpha_star) < 0.5,
                 "alpha* of Type III at 60 degrees within 0.5 degrees of Type I at 30 degrees",
                 testing::values(ev.alpha_star, I.events.alpha_star));
}
