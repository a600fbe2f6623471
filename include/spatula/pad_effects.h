#ifndef spatula_pad_effects_h
#define spatula_pad_effects_h

#include <spatula/adhesion_law.h>
#include <spatula/pad_effect.h>
#include <spatula/parameters.h>

#include <memory>
#include <vector>

namespace spatula
{
  /**
   * The effects a scene switches on, in a fixed order (adhesion, friction),
   * and the loops over them that the driver needs: one history per effect,
   * the commit of a step, the carrying to a new mesh, the branches of the
   * active set. Built by make_pad_effects(); the driver holds this list and
   * no typed effect.
   */
  template <int dim>
  class PadEffects
  {
  public:
    using List = std::vector<std::unique_ptr<const PadEffect<dim>>>;

    explicit PadEffects(List effects);

    const List &all() const
    {
      return effects;
    }

    /// The first effect of type E, or null if the scene has none.
    template <class E>
    const E *find() const
    {
      for (const auto &e : effects)
        if (const auto *p = dynamic_cast<const E *>(e.get()))
          return p;
      return nullptr;
    }

    /// The history of the first effect of type E in h, or null.
    template <class E>
    const typename E::History *history_of(const PadHistory &h) const
    {
      for (unsigned int i = 0; i < effects.size(); ++i)
        if (dynamic_cast<const E *>(effects[i].get()))
          return static_cast<const typename E::History *>(h.of_effect[i].get());
      return nullptr;
    }

    /// Every effect's history at the unloaded pad points X.
    PadHistory initial_history(const std::vector<dealii::Point<dim>> &X) const;

    /// Sums over the effects of their dissipation and commit, per unit depth.
    double dissipation(const PadHistory                      &h,
                       const std::vector<dealii::Point<dim>> &x,
                       const std::vector<double>             &weight) const;
    double commit(PadHistory                            &h,
                  const std::vector<dealii::Point<dim>> &x,
                  const std::vector<double>             &weight) const;

    /// Every history carried to the pad points of a new mesh.
    PadHistory carried(const PadHistory                      &h,
                       const std::vector<dealii::Point<dim>> &X_old,
                       const std::vector<dealii::Point<dim>> &x_old,
                       const std::vector<dealii::Point<dim>> &X_new,
                       const std::vector<dealii::Point<dim>> &x_new) const;

    /// The branches of every point for every effect; empty if no law of the
    /// scene has branches.
    HeldBranches branches(const PadHistory &h, const std::vector<dealii::Point<dim>> &x) const;

    /// A point closer than this is in contact: the smallest contact gap of
    /// the effects (friction's d_cut where friction is on), 0 without any.
    double contact_gap() const;

    void transfer(PadHistory &h, Checkpoint &c) const;

  private:
    List effects;
  };

  /// The effects the scene switches on (the parameters refuse friction
  /// without adhesion).
  template <int dim>
  PadEffects<dim> make_pad_effects(const AllParameters &prm, const AdhesionLaw &law);
} // namespace spatula

#endif
