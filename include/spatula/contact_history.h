#ifndef spatula_contact_history_h
#define spatula_contact_history_h

#include <spatula/friction_law.h>

#include <cmath>
#include <type_traits>
#include <vector>

namespace spatula
{
  /**
   * The friction history of the pad points (model.md §4): the anchor xi0
   * where each point is stuck, and the state and traction of the last
   * converged step. Newton iterations only read it; commit() is called once
   * per converged step, never from the residual.
   */
  class ContactHistory
  {
  public:
    /// Every point starts anchored where it is.
    explicit ContactHistory(const std::vector<double> &reference_x)
      : anchor(reference_x)
      , traction(reference_x.size(), 0.)
      , state(reference_x.size(), ContactState::free)
    {}

    /**
     * Accept the converged positions (xi, d) of the points. Returns the
     * dissipation per unit depth, 1/2 (|T_t|^n + |T_t|^{n+1}) |dxi0| summed
     * with the reference weights (trapezoidal in the step).
     */
    double commit(const FrictionLaw         &law,
                  const std::vector<double> &xi,
                  const std::vector<double> &d,
                  const std::vector<double> &weight)
    {
      return visit(*this, law, xi, d, weight);
    }

    /// The dissipation commit() would return, without committing.
    double dissipation(const FrictionLaw         &law,
                       const std::vector<double> &xi,
                       const std::vector<double> &d,
                       const std::vector<double> &weight) const
    {
      return visit(*this, law, xi, d, weight);
    }

    std::vector<double>       anchor;
    std::vector<double>       traction;
    std::vector<ContactState> state;

  private:
    /// The return map at every point; updates the history if H is mutable.
    template <typename H>
    static double visit(H                         &h,
                        const FrictionLaw         &law,
                        const std::vector<double> &xi,
                        const std::vector<double> &d,
                        const std::vector<double> &weight)
    {
      double dissipation = 0.;
      for (unsigned int q = 0; q < h.anchor.size(); ++q)
        {
          const auto   r          = law.evaluate(xi[q] - h.anchor[q], d[q]);
          const double new_anchor = law.updated_anchor(xi[q], h.anchor[q], r);
          dissipation += 0.5 * (std::abs(h.traction[q]) + std::abs(r.traction)) *
                         std::abs(new_anchor - h.anchor[q]) * weight[q];
          if constexpr (!std::is_const_v<H>)
            {
              h.anchor[q]   = new_anchor;
              h.traction[q] = r.traction;
              h.state[q]    = r.state;
            }
        }
      return dissipation;
    }
  };
} // namespace spatula

#endif
