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
    };

    FrictionLaw(const AdhesionLaw &adhesion,
                const double       coefficient,
                const double       s_cut,
                const double       penalty,
                const double       smoothing = 0.)
      : adhesion(adhesion)
      , coefficient(coefficient)
      , penalty(penalty)
      , smoothing(smoothing)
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
        return {0., 0., 0., ContactState::free};
      const double trial = -penalty * g;
      const double limit = threshold(d);
      if (std::abs(trial) < limit * (1. - 1e-10))
        return {trial, -penalty, 0., ContactState::stick};
      const double s = g > 0 ? 1. : -1.;
      return {-s * limit, 0., -s * threshold_slope(d), ContactState::slip};
    }

    /**
     * The traction of a prescribed branch of the return map, extended past
     * its own range: sticking stays a penalty spring however far it is
     * pulled, slipping keeps its direction. Used to solve with the contact
     * states held fixed (an active-set iteration).
     */
    Response evaluate_on_branch(const double       g,
                                const double       d,
                                const ContactState state,
                                const double       direction) const
    {
      switch (state)
        {
          case ContactState::stick:
            return {-penalty * g, -penalty, 0., state};
          case ContactState::slip:
            if (d < d_cut)
              return {-direction * threshold(d), 0., -direction * threshold_slope(d), state};
            return {0., 0., 0., state};
          default:
            return {0., 0., 0., state};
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
            return xi + r.traction / penalty;
          default:
            return xi;
        }
    }

  private:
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
    const double      d_cut;
    const double      traction_at_cut;
  };
} // namespace spatula

#endif
