// d at a real snap-off (doc/model.md, "Events"). Type III at 85 degrees on
// the coarse test mesh peels smoothly down to a few nm of contact, where
// the threshold on Pi_a of version 1 took d. Now d must be the state before
// the instability (a limit point or a jump) that ends the load-bearing
// contact; every instability before it must have left one; alpha* must not
// move when Continuation/Detached fraction goes from 5 % to 1 %. Type I at
// 30 degrees, whose snap-off is a limit point, keeps the alpha* of
// version 1 (25.717738 degrees on this mesh).
//
// The fold ahead of d: on an exact parabola extrapolate_fold() finds the
// vertex, and it declines states that are not one smooth stretch towards a
// maximum of ubar. On Type III at 85 degrees, bracketed to 1e-4 and to 1e-6
// nm, the two folds agree, and the coarse bracket's fold lies nearer the
// fine bracket's d than the coarse bracket's own d does.

#include "coarse_run.h"

#include <cmath>

namespace
{
  /// States on ubar = 100 - 0.03 (alpha - 25)^2 at the given alphas.
  std::vector<spatula::StepRecord> on_parabola(const std::vector<double> &alphas)
  {
    std::vector<spatula::StepRecord> r(alphas.size());
    for (unsigned int i = 0; i < r.size(); ++i)
      {
        r[i].alpha = alphas[i];
        r[i].ubar  = 100. - 0.03 * (alphas[i] - 25.) * (alphas[i] - 25.);
      }
    return r;
  }

  void check_fold_extrapolation()
  {
    using spatula::extrapolate_fold;
    const auto rising = on_parabola({24.90, 24.95, 24.98});
    const auto fold   = extrapolate_fold(rising, 1e-4);
    testing::check(fold && std::abs(fold->alpha - 25.) < 1e-9 && std::abs(fold->ubar - 100.) < 1e-9,
                   "the fold of three states on a parabola is its vertex",
                   fold ? testing::values(fold->alpha, fold->ubar) : "none");
    const auto falling = on_parabola({25.10, 25.05, 25.02});
    const auto down    = extrapolate_fold(falling, 1e-4);
    testing::check(down && std::abs(down->alpha - 25.) < 1e-9 && std::abs(down->ubar - 100.) < 1e-9,
                   "also where alpha falls towards the fold",
                   down ? testing::values(down->alpha) : "none");
    auto jumped = rising, remeshed = rising, refined = rising, rotated = rising;
    jumped[1].jump      = true;
    remeshed[2].n_dofs  = 1;
    refined[1].W_mesh   = 1e-3;
    rotated[0].theta_sh = 1.;
    // The vertex 4e-4 nm ahead is beyond twice a bracket of 1e-4 nm. Past
    // the vertex ubar falls; with d just past it ubar still rises, but the
    // vertex lies behind d; mirrored, ubar rises away from a minimum.
    const auto far    = on_parabola({24.85, 24.87, 24.88});
    const auto past   = on_parabola({24.98, 24.995, 25.01});
    const auto behind = on_parabola({24.90, 24.95, 25.03});
    auto       valley = on_parabola({25.02, 25.05, 25.10});
    for (auto &r : valley)
      r.ubar = 200. - r.ubar;
    using States = std::vector<spatula::StepRecord>;
    std::string                            accepted;
    const std::pair<const char *, const States *> cases[] = {
      {"jump", &jumped}, {"dofs", &remeshed}, {"W_mesh", &refined}, {"rotation", &rotated},
      {"far", &far},     {"past", &past},     {"behind", &behind},  {"valley", &valley}};
    for (const auto &[name, r] : cases)
      if (extrapolate_fold(*r, 1e-4))
        accepted += std::string(" ") + name;
    testing::check(accepted.empty() && extrapolate_fold(far, 1e-3),
                   "no fold across a jump, a mesh change or a rotation, beyond the bracket, "
                   "where ubar falls, behind d or where ubar rises away from a minimum",
                   "accepted:" + accepted);
  }
} // namespace

int main()
{
  using spatula::Jump;
  check_fold_extrapolation();
  const std::vector<std::string> III85 = {"Loading/Type=III", "Loading/Shaft angle=85"};
  auto                           one   = III85;
  one.push_back("Continuation/Detached fraction=0.01");
  auto tight = III85;
  tight.push_back("Step control/Minimum step=1e-6");
  const auto five = testing::coarse_run("III-85", III85);
  const auto low  = testing::coarse_run("III-85-1", one);
  const auto fine = testing::coarse_run("III-85-fine", tight);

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
  const auto &f = fine.events;
  testing::check(ev.fold && f.d && f.fold && std::abs(ev.fold->alpha - f.fold->alpha) < 1e-3 &&
                   std::abs(ev.fold->alpha - f.alpha_star) < std::abs(ev.alpha_star - f.alpha_star),
                 "bracketed to 1e-4 and 1e-6 nm: the folds agree (0.001 degrees), and the first "
                 "is nearer the second's alpha* than its own alpha* is",
                 ev.fold && f.fold ?
                   testing::values(ev.alpha_star, ev.fold->alpha, f.alpha_star, f.fold->alpha) :
                   "no fold");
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
