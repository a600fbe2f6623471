#ifndef spatula_contact_history_h
#define spatula_contact_history_h

#include <spatula/checkpoint.h>
#include <spatula/friction_law.h>
#include <spatula/pad_effect.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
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
  class ContactHistory : public EffectHistory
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

    /**
     * The history at other points of the same straight pad, after a mesh
     * change: from the points at reference x_old, now at xi_old, to those at
     * x_new, now at xi_new. The tangential gap xi - xi0 of the penalty spring
     * and the traction are interpolated linearly in the reference x (constant
     * beyond the outermost points), so that the friction traction stays as it
     * was; the state is that of the nearer neighbour. A point where an old
     * one was, at the same position, keeps its history exactly.
     */
    ContactHistory carried_to(const std::vector<double> &x_old,
                              const std::vector<double> &xi_old,
                              const std::vector<double> &x_new,
                              const std::vector<double> &xi_new) const
    {
      std::vector<unsigned int> order(x_old.size());
      std::iota(order.begin(), order.end(), 0u);
      std::sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) {
        return x_old[a] < x_old[b];
      });
      ContactHistory h(x_new);
      for (unsigned int q = 0; q < x_new.size(); ++q)
        {
          const auto it = std::lower_bound(order.begin(), order.end(), x_new[q],
                                           [&](unsigned int k, double x) { return x_old[k] < x; });
          const unsigned int b = it == order.end() ? order.back() : *it;
          const unsigned int a = it == order.begin() || it == order.end() ? b : *(it - 1);
          const double t = x_old[b] > x_old[a] ? (x_new[q] - x_old[a]) / (x_old[b] - x_old[a]) : 1.;
          h.anchor[q] = xi_new[q] - (1. - t) * (xi_old[a] - anchor[a]) -
                        t * (xi_old[b] - anchor[b]);
          h.traction[q] = (1. - t) * traction[a] + t * traction[b];
          h.state[q]    = t < 0.5 ? state[a] : state[b];
        }
      return h;
    }

    std::unique_ptr<EffectHistory> clone() const override
    {
      return std::make_unique<ContactHistory>(*this);
    }

    void transfer(Checkpoint &c) override
    {
      c.transfer(anchor);
      c.transfer(traction);
      c.transfer(state);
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
