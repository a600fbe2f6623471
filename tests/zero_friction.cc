// mu_s = 0 reproduces the frictionless results, and a scene without
// friction holds no friction history at all.

#include "coarse_run.h"

#include <cmath>

int main()
{
  const std::vector<std::string> coarse = {"Mesh/Cells along length=60",
                                           "Mesh/Cells through height=3",
                                           "Loading/Peeling angle=60"};
  auto off = coarse;
  off.push_back("Friction/Enabled=false");
  spatula::PeelingProblem<2> frictionless(testing::scene("output-friction-off", off));
  testing::check(frictionless.pad_effects().find<spatula::FrictionEffect<2>>() == nullptr &&
                   testing::friction_history(frictionless) == nullptr,
                 "Friction/Enabled = false: no friction effect and no history exist");
  const auto a = frictionless.run();

  auto zero = coarse;
  zero.push_back("Friction/Coefficient=0");
  spatula::PeelingProblem<2> zero_mu(testing::scene("output-friction-zero", zero));
  testing::check(zero_mu.pad_effects().find<spatula::FrictionEffect<2>>() != nullptr, "Coefficient = 0 keeps the effect");
  const auto b = zero_mu.run();

  bool same = a.records.size() == b.records.size();
  for (unsigned int i = 0; same && i < a.records.size(); ++i)
    same = std::abs(a.records[i].F_res - b.records[i].F_res) <= 1e-9 * a.F_res_max &&
           std::abs(a.records[i].ubar - b.records[i].ubar) <= 1e-12 &&
           b.records[i].D_fric == 0.;
  testing::check(same && a.status == b.status &&
                   std::abs(a.events.alpha_star - b.events.alpha_star) < 1e-9,
                 "mu_s = 0: the same steps, forces and alpha* as without friction, no "
                 "dissipation",
                 testing::values(a.records.size(), b.records.size(), a.events.alpha_star,
                                 b.events.alpha_star));
}
