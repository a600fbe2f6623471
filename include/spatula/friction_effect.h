#ifndef spatula_friction_effect_h
#define spatula_friction_effect_h

#include <spatula/contact_history.h>
#include <spatula/friction_law.h>
#include <spatula/pad_effect.h>

namespace spatula
{
  /**
   * Adhesive friction, Model EA (model.md §4): the tangential traction of
   * the return map against the committed anchors of its ContactHistory. Its
   * energy is that of the penalty spring, T_t^2 / (2 k), k = eps_t unless
   * the minimum stick width lowers it; it is the same before and after the
   * commit.
   */
  template <int dim>
  class FrictionEffect : public PadEffect<dim>
  {
  public:
    using History = ContactHistory;

    explicit FrictionEffect(const FrictionLaw &law)
      : law(law)
    {}

    std::string name() const override
    {
      return "friction";
    }

    std::unique_ptr<EffectHistory> initial_history(const std::vector<double> &X) const override
    {
      return std::make_unique<ContactHistory>(X);
    }

    bool add_traction(const unsigned int        q,
                      const dealii::Point<dim> &x,
                      const EffectHistory      *h,
                      const Branch             *held,
                      dealii::Tensor<1, dim>   &T,
                      dealii::Tensor<2, dim>   &dT_dx) const override
    {
      const double g = x[0] - of(h).anchor[q];
      const auto   r = held ? law.evaluate_on_branch(g, x[dim - 1], held->state, held->direction) :
                              law.evaluate(g, x[dim - 1]);
      T[0] += r.traction;
      dT_dx[0][0] += r.d_dxi;
      dT_dx[0][dim - 1] += r.d_dd;
      return true;
    }

    double energy(const unsigned int        q,
                  const dealii::Point<dim> &x,
                  const EffectHistory      *h) const override
    {
      return FrictionLaw::spring_energy(law.evaluate(x[0] - of(h).anchor[q], x[dim - 1]));
    }

    EnergyBook book() const override
    {
      return EnergyBook::friction_spring;
    }

    /// The cut-off d_cut, beyond which nothing holds a point tangentially.
    double contact_gap() const override
    {
      return law.d_cut;
    }

    double dissipation(const EffectHistory                   *h,
                       const std::vector<dealii::Point<dim>> &x,
                       const std::vector<double>             &weight) const override
    {
      const auto [xi, d] = components(x);
      return of(h).dissipation(law, xi, d, weight);
    }

    double commit(EffectHistory                         *h,
                  const std::vector<dealii::Point<dim>> &x,
                  const std::vector<double>             &weight) const override
    {
      const auto [xi, d] = components(x);
      return static_cast<ContactHistory &>(*h).commit(law, xi, d, weight);
    }

    std::unique_ptr<EffectHistory> carried(const EffectHistory                   *h,
                                           const std::vector<dealii::Point<dim>> &X_old,
                                           const std::vector<dealii::Point<dim>> &x_old,
                                           const std::vector<dealii::Point<dim>> &X_new,
                                           const std::vector<dealii::Point<dim>> &x_new) const override
    {
      return std::make_unique<ContactHistory>(of(h).carried_to(components(X_old).first,
                                                               components(x_old).first,
                                                               components(X_new).first,
                                                               components(x_new).first));
    }

    std::vector<Branch> branches(const EffectHistory                   *h,
                                 const std::vector<dealii::Point<dim>> &x) const override
    {
      std::vector<Branch> b(x.size());
      for (unsigned int q = 0; q < x.size(); ++q)
        {
          const double g = x[q][0] - of(h).anchor[q];
          b[q]           = {law.evaluate(g, x[q][dim - 1]).state, g > 0 ? 1. : -1.};
        }
      return b;
    }

    /// The traction committed with the state, not evaluated anew.
    void observe(const unsigned int q,
                 const dealii::Point<dim> &,
                 const EffectHistory    *h,
                 dealii::Tensor<1, dim> &T,
                 bool                   &slipping) const override
    {
      T[0] += of(h).traction[q];
      slipping = of(h).state[q] == ContactState::slip;
    }

    void output(const EffectHistory *h,
                const std::vector<dealii::Point<dim>> &,
                PadFields &fields) const override
    {
      fields.emplace_back("T_t_GPa", of(h).traction);
      std::vector<double> state(of(h).state.size());
      for (unsigned int q = 0; q < state.size(); ++q)
        state[q] = static_cast<double>(of(h).state[q]);
      fields.emplace_back("state_free0_stick1_slip2", std::move(state));
    }

    const FrictionLaw law;

    /// The history this effect made (initial_history(), carried()).
    static const ContactHistory &of(const EffectHistory *h)
    {
      return static_cast<const ContactHistory &>(*h);
    }

  private:
    /// The x and the last coordinates of points.
    static std::pair<std::vector<double>, std::vector<double>>
    components(const std::vector<dealii::Point<dim>> &x)
    {
      std::pair<std::vector<double>, std::vector<double>> c;
      c.first.resize(x.size());
      c.second.resize(x.size());
      for (unsigned int q = 0; q < x.size(); ++q)
        {
          c.first[q]  = x[q][0];
          c.second[q] = x[q][dim - 1];
        }
      return c;
    }
  };
} // namespace spatula

#endif
