#ifndef spatula_converged_state_h
#define spatula_converged_state_h

#include <deal.II/lac/vector.h>

#include <spatula/checkpoint.h>
#include <spatula/energy_ledger.h>
#include <spatula/load_path.h>
#include <spatula/pad_effects.h>

#include <vector>

namespace spatula
{
  /**
   * The last converged equilibrium and everything a step reads from it: the
   * displacement and its predictor direction du/ds, the raw residual R(u)
   * (whose grip rows are the reactions), the load level, the grip
   * reactions the external work is integrated from, the effects'
   * histories and the energy books. A value: a snapshot is a copy, going
   * back is an assignment.
   */
  template <int dim>
  struct ConvergedState
  {
    dealii::Vector<double>         u;
    dealii::Vector<double>         velocity;
    dealii::Vector<double>         residual_raw;
    typename LoadPath<dim>::Level level;
    /// Per grip dof, per unit depth.
    std::vector<double> grip_reaction;
    PadHistory          history;
    EnergyLedger        energy;

    /// Append it to a checkpoint or, loading, overwrite it from one.
    void transfer(Checkpoint &c, const PadEffects<dim> &effects)
    {
      c.transfer(u);
      c.transfer(velocity);
      c.transfer(residual_raw);
      c.transfer(level);
      c.transfer(grip_reaction);
      effects.transfer(history, c);
      c.transfer(energy);
    }
  };
} // namespace spatula

#endif
