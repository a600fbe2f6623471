#include <spatula/adhesion_effect.h>
#include <spatula/friction_effect.h>
#include <spatula/pad_effects.h>

#include <algorithm>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  PadEffects<dim>::PadEffects(List effects)
    : effects(std::move(effects))
  {}

  template <int dim>
  PadHistory PadEffects<dim>::initial_history(const std::vector<Point<dim>> &X) const
  {
    std::vector<double> x(X.size());
    for (unsigned int q = 0; q < X.size(); ++q)
      x[q] = X[q][0];
    PadHistory h;
    for (const auto &e : effects)
      h.of_effect.push_back(e->initial_history(x));
    return h;
  }

  template <int dim>
  double PadEffects<dim>::dissipation(const PadHistory              &h,
                                      const std::vector<Point<dim>> &x,
                                      const std::vector<double>     &weight) const
  {
    double D = 0.;
    for (unsigned int i = 0; i < effects.size(); ++i)
      D += effects[i]->dissipation(h.of_effect[i].get(), x, weight);
    return D;
  }

  template <int dim>
  double PadEffects<dim>::commit(PadHistory                    &h,
                                 const std::vector<Point<dim>> &x,
                                 const std::vector<double>     &weight) const
  {
    double D = 0.;
    for (unsigned int i = 0; i < effects.size(); ++i)
      D += effects[i]->commit(h.of_effect[i].get(), x, weight);
    return D;
  }

  template <int dim>
  PadHistory PadEffects<dim>::carried(const PadHistory              &h,
                                      const std::vector<Point<dim>> &X_old,
                                      const std::vector<Point<dim>> &x_old,
                                      const std::vector<Point<dim>> &X_new,
                                      const std::vector<Point<dim>> &x_new) const
  {
    PadHistory carried;
    for (unsigned int i = 0; i < effects.size(); ++i)
      carried.of_effect.push_back(
        h.of_effect[i] ? effects[i]->carried(h.of_effect[i].get(), X_old, x_old, X_new, x_new) :
                         nullptr);
    return carried;
  }

  template <int dim>
  HeldBranches PadEffects<dim>::branches(const PadHistory              &h,
                                         const std::vector<Point<dim>> &x) const
  {
    HeldBranches b;
    bool         any = false;
    for (unsigned int i = 0; i < effects.size(); ++i)
      {
        b.push_back(effects[i]->branches(h.of_effect[i].get(), x));
        any = any || !b.back().empty();
      }
    return any ? b : HeldBranches();
  }

  template <int dim>
  double PadEffects<dim>::contact_gap() const
  {
    double gap = effects.empty() ? 0. : effects.front()->contact_gap();
    for (const auto &e : effects)
      gap = std::min(gap, e->contact_gap());
    return gap;
  }

  template <int dim>
  void PadEffects<dim>::transfer(PadHistory &h, Checkpoint &c) const
  {
    for (const auto &slot : h.of_effect)
      if (slot)
        slot->transfer(c);
  }

  template <int dim>
  PadEffects<dim> make_pad_effects(const AllParameters &prm, const AdhesionLaw &law)
  {
    typename PadEffects<dim>::List list;
    if (prm.adhesion.enabled)
      list.push_back(std::make_unique<AdhesionEffect<dim>>(law));
    if (prm.friction.enabled)
      list.push_back(std::make_unique<FrictionEffect<dim>>(
        FrictionLaw(law,
                    prm.friction.coefficient,
                    prm.friction.s_cut,
                    prm.friction.penalty,
                    prm.friction.cut_off_smoothing,
                    prm.friction.minimum_stick_width)));
    return PadEffects<dim>(std::move(list));
  }

  template class PadEffects<2>;
  template PadEffects<2> make_pad_effects<2>(const AllParameters &, const AdhesionLaw &);
} // namespace spatula
