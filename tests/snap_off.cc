// d at a real snap-off (doc/model.md, "Events"). Type III at 85 degrees on
// the coarse test mesh peels smoothly down to a few nm of contact, where
// the threshold on Pi_a of version 1 took d. Now d must be the state before
// the instability (a limit point or a jump) that ends the load-bearing
// contact; every instability before it must have left one; alpha* must not
// move when Continuation/Detached fraction goes from 5 % to 1 %. Type I at
// 30 degrees, whose snap-off is a limit point, keeps the alpha* of
// version 1 (25.717738 degrees on this mesh).

#include "coarse_run.h"

#include <cmath>

int main()
{
  using spatula::Jump;
  const std::vector<std::string> III85 = {"Loading/Type=III", "Loading/Shaft angle=85"};
  auto                           one   = III85;
  one.push_back("Continuation/Detached fraction=0.01");
  const auto five = testing::coarse_run("III-85", III85);
  const auto low  = testing::coarse_run("III-85-1", one);

  const auto &ev = five.events;
  testing::check(five.status == "detached" && ev.d && ev.e && !five.jumps.empty(),
                 "Type III at 85 degrees ends at a snap-off", five.status);
  if (!ev.d)
    return 0;
  const Jump &snap = five.jumps[ev.snap_off];
  testing::check(snap.ends_contact && snap.kind != Jump::Kind::solver_failure &&
                   snap.ubar == ev.d->ubar && snap.before.F_res == ev.d->F_res,
                 "d is the state before a limit point or a jump",
                 testing::values(snap.kind_name(), snap.ubar, ev.d->ubar));
  testing::check(snap.after.contact_length == 0. ||
                   (snap.after.F_res < 0.5 * snap.before.F_res &&
                    snap.after.contact_length < snap.before.contact_length),
                 "it ends the load-bearing contact: less than half the force, less contact",
                 testing::values(snap.before.F_res, snap.after.F_res, snap.before.contact_length,
                                 snap.after.contact_length));
  bool kept = true;
  for (unsigned int k = 0; k < ev.snap_off; ++k)
    {
      const Jump &j = five.jumps[k];
      kept = kept && !j.ends_contact &&
             (j.after.F_res >= 0.5 * j.before.F_res ||
              j.after.contact_length >= j.before.contact_length);
    }
  testing::check(kept, "every instability before it leaves a load-bearing contact",
                 testing::values(ev.snap_off));
  testing::check(low.events.d && std::abs(low.events.alpha_star - ev.alpha_star) < 0.01,
                 "alpha* the same with Detached fraction 5 % and 1 % (0.01 degrees)",
                 testing::values(ev.alpha_star, low.events.d ? low.events.alpha_star : 0.));
  testing::check(ev.b && ev.c && ev.b->ubar <= ev.c->ubar && ev.c->ubar < ev.d->ubar &&
                   ev.d->ubar < ev.e->ubar,
                 "events ordered b <= c < d < e",
                 testing::values(ev.b->ubar, ev.c->ubar, ev.d->ubar, ev.e->ubar));

  const auto I = testing::coarse_run("I-30", {"Loading/Type=I", "Loading/Peeling angle=30"});
  testing::check(I.events.d && I.jumps[I.events.snap_off].kind == Jump::Kind::limit_point &&
                   std::abs(I.events.alpha_star - 25.717738) < 1e-3,
                 "Type I at 30 degrees: a limit point, and the alpha* of version 1 (0.001 degrees)",
                 testing::values(I.events.alpha_star));
}
