#ifndef spatula_hard_cases_h
#define spatula_hard_cases_h

// The hard-case suite (issue: hard cases stay numerically stable): each case
// runs on a coarse but honest mesh (60 x 3 cells of degree 2) with two load
// step limits and must end detached, with finite outputs everywhere, the
// energy balance within 0.5 % of W_ext, and alpha* independent of the step
// limit within 0.02 degrees.

#include "coarse_run.h"

#include <cmath>
#include <string>
#include <vector>

namespace testing
{
  inline bool finite(const spatula::RunSummary &s)
  {
    for (const auto &r : s.records)
      for (const double v : {r.ubar, r.theta_sh, r.F_T, r.F_N, r.F_res, r.alpha, r.Pi_int,
                             r.Pi_a, r.Pi_t, r.D_fric, r.W_ext, r.W_visc, r.uPx,
                             r.contact_length, r.slip_fraction})
        if (!std::isfinite(v))
          return false;
    return std::isfinite(s.events.alpha_star) && std::isfinite(s.energy_balance_error);
  }

  inline spatula::RunSummary run_case(const std::string              &name,
                                      const std::vector<std::string> &overrides,
                                      const double                    maximum_step)
  {
    std::vector<std::string> o = {"Step control/Maximum step=" + std::to_string(maximum_step)};
    o.insert(o.end(), overrides.begin(), overrides.end());
    return coarse_run(name, o);
  }

  /// Run a case with two step limits and check what every hard case must
  /// satisfy; returns the run with the larger limit for further checks.
  inline spatula::RunSummary hard_case(const std::string              &name,
                                       const std::vector<std::string> &overrides,
                                       const double                    coarse_step = 2.,
                                       const double                    fine_step   = 1.)
  {
    const auto a = run_case(name + "-a", overrides, coarse_step);
    const auto b = run_case(name + "-b", overrides, fine_step);
    check(a.status == "detached" && b.status == "detached", name + ": detaches",
          values(a.status, a.message, b.status, b.message));
    check(finite(a) && finite(b), name + ": no NaN or inf in the outputs");
    check(a.energy_balance_error < 5e-3 && b.energy_balance_error < 5e-3,
          name + ": energy balance within 0.5 % of W_ext",
          values(a.energy_balance_error, b.energy_balance_error));
    check(a.events.d && b.events.d &&
            std::abs(a.events.alpha_star - b.events.alpha_star) < 0.02,
          name + ": alpha* independent of the step limit (0.02 degrees)",
          values(a.events.alpha_star, b.events.alpha_star));
    return a;
  }
} // namespace testing

#endif
