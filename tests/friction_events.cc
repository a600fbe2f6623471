// Type I at 30 degrees with adhesive friction on a coarse pad: the peeling
// events come in the order b <= c < d < e, d is a real limit point (the
// tangent's smallest eigenvalue nearly vanishes there), alpha* does not move
// when the smallest step is halved, and energy and force balance hold.

#include <spatula/peeling_problem.h>

#include "tests.h"

#include <cmath>
#include <fstream>

int main()
{
  const std::vector<std::string> coarse = {"Mesh/Cells along length=60",
                                           "Mesh/Cells through height=3",
                                           "Loading/Peeling angle=30"};
  const auto prm = testing::scene("output-events", coarse);
  spatula::PeelingProblem<2> problem(prm);
  const auto                 s  = problem.run();
  const auto                &ev = s.events;

  testing::check(s.status == "detached", "the strip detaches", s.status);
  testing::check(ev.b && ev.c && ev.d && ev.e, "events b, c, d and e are all found");
  if (!(ev.b && ev.c && ev.d && ev.e))
    return 0;
  testing::check(ev.b->ubar <= ev.c->ubar && ev.c->ubar < ev.d->ubar && ev.d->ubar < ev.e->ubar,
                 "b <= c < d < e along ubar",
                 testing::values(ev.b->ubar, ev.c->ubar, ev.d->ubar, ev.e->ubar));
  testing::check(ev.alpha_star > 15. && ev.alpha_star < 35. && ev.alpha_star > ev.c->alpha,
                 "alpha* in (15, 35) degrees and above alpha at c", testing::values(ev.alpha_star));
  testing::check(std::abs(ev.eigenvalue_ratio_at_d) < 1e-2,
                 "smallest tangent eigenvalue at d below 1e-2 of the initial one",
                 testing::values(ev.eigenvalue_ratio_at_d));
  testing::check(s.energy_balance_error < 5e-3,
                 "W_ext = dPi_int + dPi_a + dPi_t + D_fric + W_visc to 0.5 % of W_ext",
                 testing::values(s.energy_balance_error));

  double equilibrium = 0., slip = 0., D = 0.;
  for (const auto &r : s.records)
    if (!r.jump)
      {
        equilibrium = std::max(equilibrium, std::hypot(r.F_T - r.F_pad_T, r.F_N - r.F_pad_N));
        slip        = std::max(slip, r.slip_fraction);
        D           = r.D_fric;
      }
  testing::check(equilibrium < 1e-6 * s.F_res_max,
                 "reaction at RS = -w_pad * integrated pad traction at every step",
                 testing::values(equilibrium));
  testing::check(slip == 1. && D > 0., "the whole contact zone slides; friction dissipates",
                 testing::values(slip, D));

  std::ifstream csv("output-events/history.csv");
  std::string   header;
  std::getline(csv, header);
  bool columns = true;
  for (const std::string c : {"D_fric_aJ", "W_ext_aJ", "uPx_nm", "contact_length_nm",
                              "slip_fraction", "newton_iterations", "step_size_nm"})
    columns = columns && header.find(c) != std::string::npos;
  testing::check(columns, "history.csv has the friction and pad columns", header);

  auto halved = coarse;
  halved.push_back("Step control/Minimum step=5e-5");
  spatula::PeelingProblem<2> finer(testing::scene("output-events-halved", halved));
  const auto                 t = finer.run();
  testing::check(t.events.d && std::abs(t.events.alpha_star - ev.alpha_star) < 5e-3,
                 "alpha* unchanged (0.005 degrees) when the minimum step is halved",
                 testing::values(ev.alpha_star, t.events.alpha_star));
}
