// Model EA's return map (model.md §4): stick below the sliding threshold,
// slip at it, the anchor update, no friction beyond d_cut, the tangent
// against finite differences in stick and in slip, and the smoothed cut-off
// (Friction/Cut-off smoothing).

#include <spatula/friction_law.h>

#include "tests.h"

#include <cmath>

using spatula::ContactState;

int main()
{
  const spatula::AdhesionLaw adhesion(0.1, 0.4);
  const spatula::FrictionLaw law(adhesion, 0.3, 1.0, 200.);
  const double               d_eq = adhesion.equilibrium_gap();

  testing::check(std::abs(law.d_cut - adhesion.maximum_attraction_gap()) < 1e-15,
                 "s_cut = 1: d_cut = d_max");
  const spatula::FrictionLaw half(adhesion, 0.3, 0.5, 200.);
  testing::check(std::abs(half.d_cut - 0.5 * (d_eq + adhesion.maximum_attraction_gap())) <
                   1e-15,
                 "s_cut = 0.5: d_cut halfway between d_eq and d_max");
  testing::check(std::abs(law.threshold(d_eq) - 0.3 * (0. - adhesion.traction(law.d_cut))) <
                     1e-15 &&
                   law.threshold(law.d_cut) == 0. && law.threshold(0.24) > law.threshold(d_eq),
                 "T_sl = mu_s [T_n(d) - T_n(d_cut)]: positive at d_eq, zero at d_cut, "
                 "larger in compression");

  const double limit = law.threshold(d_eq);
  const auto   stick = law.evaluate(0.5 * limit / 200., d_eq);
  testing::check(stick.state == ContactState::stick &&
                   std::abs(stick.traction + 0.5 * limit) < 1e-15 && stick.d_dxi == -200. &&
                   stick.d_dd == 0.,
                 "below the threshold: stick, T_t = -eps g, tangent (-eps, 0)");
  const auto slip = law.evaluate(3. * limit / 200., d_eq);
  testing::check(slip.state == ContactState::slip && std::abs(slip.traction + limit) < 1e-15 &&
                   slip.d_dxi == 0.,
                 "beyond the threshold: slip, T_t = -T_sl sign(g)");
  const auto back = law.evaluate(-3. * limit / 200., d_eq);
  testing::check(back.state == ContactState::slip && std::abs(back.traction - limit) < 1e-15,
                 "slip in the other direction: T_t = +T_sl");
  const auto off = law.evaluate(1., law.d_cut + 1e-9);
  testing::check(off.state == ContactState::free && off.traction == 0. && off.d_dxi == 0. &&
                   off.d_dd == 0.,
                 "d >= d_cut: no friction");

  // Anchors after the commit.
  const double xi = 10., anchor = 10. - 3. * limit / 200.;
  testing::check(law.updated_anchor(xi, anchor, stick) == anchor, "stick keeps the anchor");
  const double new_anchor = law.updated_anchor(xi, anchor, slip);
  testing::check(std::abs(-200. * (xi - new_anchor) - slip.traction) < 1e-12,
                 "slip moves the anchor onto the slip surface: -eps (xi - xi0) = T_t");
  testing::check(law.updated_anchor(xi, anchor, off) == xi, "a free point is anchored where it is");
  const auto again = law.evaluate(xi - new_anchor, d_eq);
  testing::check(again.state == ContactState::slip && again.d_dxi == 0.,
                 "on its slip surface a point keeps the slip tangent");

  // Tangent against central differences in (xi, d).
  const auto fd_error = [&](const double g, const double d) {
    const auto   r = law.evaluate(g, d);
    const double h = 1e-8;
    const double dxi =
      (law.evaluate(g + h, d).traction - law.evaluate(g - h, d).traction) / (2 * h);
    const double dd =
      (law.evaluate(g, d + h).traction - law.evaluate(g, d - h).traction) / (2 * h);
    return std::max(std::abs(dxi - r.d_dxi) / 200., std::abs(dd - r.d_dd) / (std::abs(r.d_dd) + 1e-3));
  };
  const double e_stick = std::max(fd_error(0.3 * limit / 200., 0.25), fd_error(-0.2 * limit / 200., 0.27));
  const double e_slip  = std::max(fd_error(5. * limit / 200., 0.25), fd_error(-4. * limit / 200., 0.29));
  testing::check(e_stick < 1e-6, "stick tangent against finite differences",
                 testing::values(e_stick));
  testing::check(e_slip < 1e-6, "slip tangent against finite differences (non-symmetric)",
                 testing::values(e_slip));

  // The smoothed cut-off at s_cut = 0, where the kink would sit at d_eq.
  const double               delta = 0.01;
  const spatula::FrictionLaw sharp(adhesion, 0.3, 0., 200.);
  const spatula::FrictionLaw smooth(adhesion, 0.3, 0., 200., delta);
  const double               c = smooth.d_cut, h = 1e-7;
  testing::check(smooth.threshold(c - delta - 1e-3) == sharp.threshold(c - delta - 1e-3) &&
                   smooth.threshold(c) == 0. &&
                   smooth.threshold(c - 0.5 * delta) < sharp.threshold(c - 0.5 * delta) &&
                   smooth.threshold(c - 0.5 * delta) > 0.,
                 "smoothed: unchanged below d_cut - delta, zero at d_cut, between 0 and the "
                 "sharp threshold in the blend");
  const double kink_sharp  = std::abs(sharp.threshold_slope(c - h));
  const double kink_smooth = std::abs(smooth.threshold_slope(c - h));
  const double join = std::abs(smooth.threshold_slope(c - delta + h) -
                               smooth.threshold_slope(c - delta - h));
  testing::check(kink_sharp > 1. && kink_smooth < 1e-4 * kink_sharp &&
                   join < 1e-4 * kink_sharp,
                 "its slope is continuous at d_cut - delta and goes to 0 at d_cut (the sharp "
                 "law's jumps there)",
                 testing::values(kink_sharp, kink_smooth, join));
  const auto fd_smooth = [&](const double g, const double d) {
    const auto   r  = smooth.evaluate(g, d);
    const double e  = 1e-8;
    const double dd = (smooth.evaluate(g, d + e).traction - smooth.evaluate(g, d - e).traction) /
                      (2 * e);
    return std::abs(dd - r.d_dd) / (std::abs(r.d_dd) + 1e-3);
  };
  double e_blend = 0.;
  for (const double t : {0.1, 0.4, 0.7, 0.95})
    {
      const double d = c - delta + t * delta;
      const double g = 5. * smooth.threshold(d) / 200.;
      e_blend        = std::max({e_blend, fd_smooth(g, d), fd_smooth(-g, d)});
      const auto b   = smooth.evaluate_on_branch(g, d, ContactState::slip, 1.);
      e_blend        = std::max(e_blend, std::abs(b.d_dd - smooth.evaluate(g, d).d_dd));
    }
  testing::check(e_blend < 1e-6,
                 "slip tangent in the blend against finite differences, on and off the "
                 "held branch",
                 testing::values(e_blend));

  // The minimum stick width at s_cut = 0 (without the smoothing, as the
  // hard case runs it): weakly held points stick on the softer spring
  // T_sl / g_min.
  const double               g_min = 1e-4;
  const spatula::FrictionLaw wide(adhesion, 0.3, 0., 200., 0., g_min);
  const double               d_weak = c - 0.002, d_firm = 0.24;
  const double               t_weak = wide.threshold(d_weak);
  testing::check(t_weak > 0. && t_weak < 200. * g_min && wide.threshold(d_firm) > 200. * g_min,
                 "the two test gaps lie below and above the threshold eps_t g_min",
                 testing::values(t_weak, wide.threshold(d_firm)));
  const auto firm_w = wide.evaluate(0.3 * wide.threshold(d_firm) / 200., d_firm);
  const auto firm_s = sharp.evaluate(0.3 * wide.threshold(d_firm) / 200., d_firm);
  testing::check(firm_w.traction == firm_s.traction && firm_w.d_dxi == -200. &&
                   firm_w.d_dd == 0. && firm_w.stiffness == 200.,
                 "g_min: a firmly held point keeps the penalty spring");
  const auto weak_in  = wide.evaluate(0.5 * g_min, d_weak);
  const auto weak_out = wide.evaluate(1.5 * g_min, d_weak);
  testing::check(weak_in.state == ContactState::stick &&
                   std::abs(weak_in.traction + 0.5 * t_weak) < 1e-12 * t_weak &&
                   std::abs(weak_in.stiffness - t_weak / g_min) < 1e-12 * t_weak / g_min &&
                   weak_out.state == ContactState::slip &&
                   std::abs(weak_out.traction + t_weak) < 1e-12 * t_weak,
                 "g_min: a weakly held point sticks for |g| < g_min with T_t = -T_sl g / g_min "
                 "and slips beyond");
  const double edge_gap = wide.evaluate(g_min * (1. - 1e-6), d_weak).traction -
                          wide.evaluate(g_min * (1. + 1e-6), d_weak).traction;
  testing::check(std::abs(edge_gap) < 1e-5 * t_weak,
                 "g_min: the traction is continuous at the edge of the stick region",
                 testing::values(edge_gap, t_weak));
  const double weak_anchor = wide.updated_anchor(10., 10. - 1.5 * g_min, weak_out);
  testing::check(std::abs(10. - weak_anchor - g_min) < 1e-12 &&
                   wide.evaluate(10. - weak_anchor, d_weak).state == ContactState::slip,
                 "g_min: slip leaves the point on the edge of its stick region, still slipping");
  const auto fd_wide = [&](const double g, const double d) {
    const auto   r   = wide.evaluate(g, d);
    const double e   = 1e-9;
    const double dxi = (wide.evaluate(g + e, d).traction - wide.evaluate(g - e, d).traction) /
                       (2 * e);
    const double dd  = (wide.evaluate(g, d + e).traction - wide.evaluate(g, d - e).traction) /
                      (2 * e);
    return std::max(std::abs(dxi - r.d_dxi) / (std::abs(r.d_dxi) + 1e-3),
                    std::abs(dd - r.d_dd) / (std::abs(r.d_dd) + 1e-3));
  };
  double e_wide = 0., weakest_margin = 1.;
  for (const double d : {c - 0.002, c - 0.005, c - 0.0005})
    {
      weakest_margin = std::min(weakest_margin, 1. - wide.threshold(d) / (200. * g_min));
      for (const double t : {-0.6, 0.3, 0.8})
        {
          e_wide          = std::max(e_wide, fd_wide(t * g_min, d));
          const auto held = wide.evaluate_on_branch(t * g_min, d, ContactState::stick, 1.);
          const auto free = wide.evaluate(t * g_min, d);
          e_wide          = std::max(e_wide, std::abs(held.d_dd - free.d_dd) +
                                               std::abs(held.traction - free.traction) / 1e-3);
        }
      // Beyond the stick region the held branch is the extended spring.
      const auto beyond = wide.evaluate_on_branch(2. * g_min, d, ContactState::stick, 1.);
      e_wide            = std::max(e_wide, std::abs(beyond.traction + 2. * wide.threshold(d)) /
                                             wide.threshold(d));
    }
  const auto past_cut = wide.evaluate_on_branch(0.5 * g_min, c + 1e-3, ContactState::stick, 1.);
  testing::check(weakest_margin > 0. && e_wide < 1e-6 && past_cut.traction == 0. &&
                   past_cut.d_dxi == 0.,
                 "g_min: at weakly held points the soft stick tangent (dT_t/dxi = -k, "
                 "dT_t/dd = -g dk/dd) against finite differences, the held stick branch equal "
                 "to it inside the stick region and the extended spring beyond, nothing held "
                 "past d_cut",
                 testing::values(weakest_margin, e_wide, past_cut.traction));
  const double expected_energy = 0.5 * t_weak / g_min * 0.25 * g_min * g_min;
  testing::check(std::abs(spatula::FrictionLaw::spring_energy(weak_in) - expected_energy) <
                   1e-12 * expected_energy,
                 "g_min: the spring energy is k g^2 / 2 with the softer spring");
}
