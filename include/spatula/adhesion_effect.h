#ifndef spatula_adhesion_effect_h
#define spatula_adhesion_effect_h

#include <spatula/adhesion_law.h>
#include <spatula/pad_effect.h>

namespace spatula
{
  /// Van der Waals adhesion (model.md §3), conservative and without
  /// history: T = T_n(d) e_n, energy phi(d).
  template <int dim>
  class AdhesionEffect : public PadEffect<dim>
  {
  public:
    explicit AdhesionEffect(const AdhesionLaw &law)
      : law(law)
    {}

    std::string name() const override
    {
      return "adhesion";
    }

    bool add_traction(const unsigned int,
                      const dealii::Point<dim> &x,
                      const EffectHistory *,
                      const Branch *,
                      dealii::Tensor<1, dim> &T,
                      dealii::Tensor<2, dim> &dT_dx) const override
    {
      const double d = x[dim - 1];
      if (!(d > 0.))
        return false;
      T[dim - 1] += law.traction(d);
      dT_dx[dim - 1][dim - 1] += law.stiffness(d);
      return true;
    }

    double energy(const unsigned int, const dealii::Point<dim> &x, const EffectHistory *) const override
    {
      return law.potential(x[dim - 1]);
    }

    EnergyBook book() const override
    {
      return EnergyBook::adhesion;
    }

    /// Up to the gap of the largest attraction, where the law stiffens.
    double contact_gap() const override
    {
      return law.maximum_attraction_gap();
    }

    void observe(const unsigned int        q,
                 const dealii::Point<dim> &x,
                 const EffectHistory      *h,
                 dealii::Tensor<1, dim>   &T,
                 bool &) const override
    {
      dealii::Tensor<2, dim> dT;
      add_traction(q, x, h, nullptr, T, dT);
    }

    void output(const EffectHistory *,
                const std::vector<dealii::Point<dim>> &x,
                PadFields                             &fields) const override
    {
      std::vector<double> T_n(x.size());
      for (unsigned int q = 0; q < x.size(); ++q)
        T_n[q] = x[q][dim - 1] > 0. ? law.traction(x[q][dim - 1]) : 0.;
      fields.emplace_back("T_n_GPa", std::move(T_n));
    }

    const AdhesionLaw law;
  };
} // namespace spatula

#endif
