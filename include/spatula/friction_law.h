#ifndef spatula_friction_law_h
#define spatula_friction_law_h

#include <spatula/adhesion_law.h>

#include <cmath>
#include <utility>

namespace spatula
{
  enum class ContactState : unsigned char
  {
    free  = 0, ///< d >= d_cut: no friction
    stick = 1,
    slip  = 2
  };

  /**
   * Model EA of Mergel, Sahli, Scheibert & Sauer (2019) on a rigid flat
   * substrate (model.md §4): the sliding threshold follows the signed
   * adhesion traction,
   *   T_sl(d) = mu_s [ T_n(d) - T_n(d_cut) ]  for d < d_cut, else 0,
   * and sticking is regularised by a penalty eps_t on the tangential gap
   * g = xi - xi0 to the anchor xi0. The return map is a pure function of the
   * current (xi, d) and the committed anchor.
   *
   * The threshold has a kink at d_cut (its slope jumps from mu_s T_n'(d_cut)
   * to 0), except for s_cut = 1 where T_n' vanishes. With s_cut = 0 the kink
   * sits at d_eq, where the attached pad rests, and Newton can stall on it.
   * A smoothing width delta > 0 blends the threshold to zero over
   * [d_cut - delta, d_cut] with the cubic w(x) = 1 - 3x^2 + 2x^3, which makes
   * it C1; delta = 0 is Model EA as published.
   *
   * With s_cut = 0 the threshold also vanishes where the pad rests, and so
   * does the stick region |g| < T_sl / eps_t: a point there flips its slip
   * direction from one Newton iteration to the next. A minimum stick width
   * g_min > 0 lowers the spring of weakly held points to
   * k(d) = min(eps_t, T_sl(d) / g_min), so that the stick region is never
   * narrower than g_min and the traction -T_sl clamp(g / g_min) fades with
   * the threshold instead of jumping. Points with T_sl >= eps_t g_min are
   * unaffected; g_min = 0 is Model EA as published.
   */
  class FrictionLaw
  {
  public:
    struct Response
    {
      double       traction;  ///< T_t per reference area
      double       d_dxi;     ///< dT_t / dxi
      double       d_dd;      ///< dT_t / dd
      ContactState state;
      double       stiffness; ///< the spring k(d) of the sticking penalty
    };

    FrictionLaw(const AdhesionLaw &adhesion,
                const double       coefficient,
                const double       s_cut,
                const double       penalty,
                const double       smoothing = 0.,
                const double       minimum_stick_width = 0.)
      : adhesion(adhesion)
      , coefficient(coefficient)
      , penalty(penalty)
      , smoothing(smoothing)
      , minimum_stick_width(minimum_stick_width)
      , d_cut(s_cut * adhesion.maximum_attraction_gap() +
              (1. - s_cut) * adhesion.equilibrium_gap())
      , traction_at_cut(adhesion.traction(d_cut))
    {}

    double threshold(const double d) const
    {
      if (d >= d_cut)
        return 0.;
      return coefficient * (adhesion.traction(d) - traction_at_cut) * blend(d).first;
    }

    /// dT_sl / dd.
    double threshold_slope(const double d) const
    {
      if (d >= d_cut)
        return 0.;
      const auto [w, dw] = blend(d);
      return coefficient * (adhesion.stiffness(d) * w + (adhesion.traction(d) - traction_at_cut) * dw);
    }

    /**
     * Predictor-corrector return map for the tangential gap g at gap d.
     * A point on its slip surface (to round-off) counts as slipping: that is
     * where a slipping point sits once its anchor has been updated, and its
     * tangent must stay the slip tangent there, not the penalty stiffness
     * (model.md §6 on the predictor).
     */
    Response evaluate(const double g, const double d) const
    {
      if (d >= d_cut)
        return {0., 0., 0., ContactState::free, penalty};
      const double limit    = threshold(d);
      const auto [k, dk_dd] = spring(d, limit);
      const double trial    = -k * g;
      if (std::abs(trial) < limit * (1. - 1e-10))
        return {trial, -k, -dk_dd * g, ContactState::stick, k};
      const double s = g > 0 ? 1. : -1.;
      return {-s * limit, 0., -s * threshold_slope(d), ContactState::slip, k};
    }

    /**
     * The traction of a prescribed branch of the return map, extended past
     * its own range: sticking stays a spring however far it is pulled (the
     * spring k(d), which fades with the threshold where g_min lowers it, so
     * that a held point beyond d_cut carries nothing), slipping keeps its
     * direction. Used to solve with the contact states held fixed (an
     * active-set iteration).
     */
    Response evaluate_on_branch(const double       g,
                                const double       d,
                                const ContactState state,
                                const double       direction) const
    {
      switch (state)
        {
          case ContactState::stick:
            {
              const auto [k, dk_dd] = spring(d);
              return {-k * g, -k, -dk_dd * g, state, k};
            }
          case ContactState::slip:
            if (d < d_cut)
              return {-direction * threshold(d),
                      0.,
                      -direction * threshold_slope(d),
                      state,
                      spring(d).first};
            return {0., 0., 0., state, penalty};
          default:
            return {0., 0., 0., state, penalty};
        }
    }

    /// The anchor after a converged step that ended in response r at xi.
    double updated_anchor(const double xi, const double anchor, const Response &r) const
    {
      switch (r.state)
        {
          case ContactState::stick:
            return anchor;
          case ContactState::slip:
            return r.stiffness > 0 ? xi + r.traction / r.stiffness : xi;
          default:
            return xi;
        }
    }

    /// The energy T_t^2 / (2 k) of the sticking spring in state r.
    static double spring_energy(const Response &r)
    {
      return r.stiffness > 0 ? 0.5 * r.traction * r.traction / r.stiffness : 0.;
    }

  private:
    /// The spring k(d) = min(eps_t, T_sl(d) / g_min) and dk/dd at gap d with
    /// threshold T_sl(d) (zero, and so k = 0 for g_min > 0, from d_cut on).
    std::pair<double, double> spring(const double d, const double limit) const
    {
      if (minimum_stick_width <= 0. || limit >= penalty * minimum_stick_width)
        return {penalty, 0.};
      return {limit / minimum_stick_width, threshold_slope(d) / minimum_stick_width};
    }

    /// The same where the threshold is not at hand; it is evaluated only
    /// when a minimum stick width is set.
    std::pair<double, double> spring(const double d) const
    {
      return minimum_stick_width > 0. ? spring(d, threshold(d)) :
                                        std::pair<double, double>(penalty, 0.);
    }

    /// The smoothing factor w and dw/dd at d < d_cut (1 and 0 below the
    /// smoothing width).
    std::pair<double, double> blend(const double d) const
    {
      if (d <= d_cut - smoothing)
        return {1., 0.};
      const double x = (d - d_cut + smoothing) / smoothing;
      return {1. - x * x * (3. - 2. * x), -6. * x * (1. - x) / smoothing};
    }

  public:
    const AdhesionLaw adhesion;
    const double      coefficient;
    const double      penalty;
    const double      smoothing; ///< delta in nm
    const double      minimum_stick_width; ///< g_min in nm
    const double      d_cut;
    const double      traction_at_cut;
  };
} // namespace spatula

#endif
