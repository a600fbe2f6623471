#ifndef spatula_pad_effect_h
#define spatula_pad_effect_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <spatula/friction_law.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace spatula
{
  class Checkpoint;

  /**
   * What one effect remembers at the pad points between converged steps
   * (friction: the anchors). It belongs to the converged state, not to the
   * effect: the effect is a law, the history is data, so that a state is a
   * value that can be copied, restored and checkpointed as a whole.
   */
  class EffectHistory
  {
  public:
    virtual ~EffectHistory() = default;
    virtual std::unique_ptr<EffectHistory> clone() const = 0;
    /// Append it to a checkpoint, or, loading, overwrite it from one.
    virtual void transfer(Checkpoint &c) = 0;
  };

  /// The histories of a scene's effects, one slot per effect (null where
  /// an effect remembers nothing). Copies are deep.
  class PadHistory
  {
  public:
    PadHistory() = default;
    PadHistory(const PadHistory &other)
    {
      *this = other;
    }
    PadHistory &operator=(const PadHistory &other)
    {
      if (this != &other)
        {
          of_effect.clear();
          for (const auto &h : other.of_effect)
            of_effect.push_back(h ? h->clone() : nullptr);
        }
      return *this;
    }
    PadHistory(PadHistory &&)            = default;
    PadHistory &operator=(PadHistory &&) = default;

    std::vector<std::unique_ptr<EffectHistory>> of_effect;
  };

  /// The piece of a non-smooth law a pad point is on (friction: stick, or
  /// slip in a direction), held fixed by the active-set iteration.
  struct Branch
  {
    ContactState state;
    double       direction; ///< sign of g when slipping
  };
  /// Per effect, the branch of every pad point (empty for smooth laws).
  using HeldBranches = std::vector<std::vector<Branch>>;

  /// What the pad tractions depend on besides the positions: the committed
  /// histories and, during an active-set solve, the branches held.
  struct PadContext
  {
    const PadHistory   &history;
    const HeldBranches *held = nullptr;
  };

  /// The energy a pad effect stores, by the column of history.csv it is
  /// reported in.
  enum class EnergyBook
  {
    adhesion,       ///< Pi_a
    friction_spring ///< Pi_t
  };

  /// Named per-point values of the pad, for the pad VTU file.
  using PadFields = std::vector<std::pair<std::string, std::vector<double>>>;

  /**
   * A physical effect acting on the pad points: a traction per unit reference
   * area on the strip as a function of the current position x of the point
   * (the substrate is the plane x_{dim-1} = 0) and of the effect's history.
   * Each effect a scene switches on is one object (pad_effects.h makes the
   * list); an effect that is off does not exist, so nothing of it is
   * allocated, assembled, committed, carried, checkpointed or written.
   *
   * Besides its law an effect owns the life cycle of its history: the
   * initial one, the commit of a converged step with its dissipation, the
   * carrying to a new mesh and its share of the observables and output.
   * The defaults are those of an effect without history.
   */
  template <int dim>
  class PadEffect
  {
  public:
    virtual ~PadEffect() = default;

    virtual std::string name() const = 0;

    /// The history at the pad points of reference x X before any load, or
    /// null if the effect remembers nothing.
    virtual std::unique_ptr<EffectHistory> initial_history(const std::vector<double> &X) const
    {
      (void)X;
      return nullptr;
    }

    /// Add the traction T and its derivative dT/dx at pad point q; held is
    /// the branch the point is held on, or null. False where the position is
    /// inadmissible.
    virtual bool add_traction(const unsigned int        q,
                              const dealii::Point<dim> &x,
                              const EffectHistory      *history,
                              const Branch             *held,
                              dealii::Tensor<1, dim>   &T,
                              dealii::Tensor<2, dim>   &dT_dx) const = 0;

    /// Energy per unit reference area stored in the effect at point q.
    virtual double energy(const unsigned int        q,
                          const dealii::Point<dim> &x,
                          const EffectHistory      *history) const = 0;

    virtual EnergyBook book() const = 0;

    /// A pad point closer to the substrate than this is in contact, as
    /// far as this effect holds it.
    virtual double contact_gap() const = 0;

    /// The dissipation per unit depth of moving the history to the
    /// positions x (weights: the reference measure of each point).
    virtual double dissipation(const EffectHistory           *history,
                               const std::vector<dealii::Point<dim>> &x,
                               const std::vector<double>     &weight) const
    {
      (void)history, (void)x, (void)weight;
      return 0.;
    }

    /// Commit a converged step at positions x; returns its dissipation.
    virtual double commit(EffectHistory                   *history,
                          const std::vector<dealii::Point<dim>> &x,
                          const std::vector<double>       &weight) const
    {
      (void)history, (void)x, (void)weight;
      return 0.;
    }

    /// The history at the pad points of a new mesh: from the points at
    /// reference X_old, now at x_old, to those at X_new, now at x_new.
    virtual std::unique_ptr<EffectHistory>
    carried(const EffectHistory                   *history,
            const std::vector<dealii::Point<dim>> &X_old,
            const std::vector<dealii::Point<dim>> &x_old,
            const std::vector<dealii::Point<dim>> &X_new,
            const std::vector<dealii::Point<dim>> &x_new) const
    {
      (void)history, (void)X_old, (void)x_old, (void)X_new, (void)x_new;
      return nullptr;
    }

    /// The branch of every pad point at positions x (empty: a smooth law).
    virtual std::vector<Branch> branches(const EffectHistory                   *history,
                                         const std::vector<dealii::Point<dim>> &x) const
    {
      (void)history, (void)x;
      return {};
    }

    /// The traction the converged state carries at point q (added to T),
    /// and whether the point slips.
    virtual void observe(const unsigned int        q,
                         const dealii::Point<dim> &x,
                         const EffectHistory      *history,
                         dealii::Tensor<1, dim>   &T,
                         bool                     &slipping) const = 0;

    /// Append the effect's fields at the pad points at x.
    virtual void output(const EffectHistory                   *history,
                        const std::vector<dealii::Point<dim>> &x,
                        PadFields                             &fields) const = 0;
  };
} // namespace spatula

#endif
