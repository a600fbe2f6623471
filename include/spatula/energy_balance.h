#ifndef spatula_energy_balance_h
#define spatula_energy_balance_h

#include <deal.II/base/timer.h>

#include <deal.II/lac/vector.h>

#include <spatula/assembly.h>
#include <spatula/converged_state.h>
#include <spatula/discretisation.h>
#include <spatula/pad_effects.h>
#include <spatula/parameters.h>

#include <vector>

namespace spatula
{
  /**
   * The energies of states and what a step does to the books (model.md §6):
   * stored energy, Pi_a, the judgement of a converged attempt against the
   * converged state (the energy it releases, its force and contact), and
   * the move of the converged state to an accepted one, which is the only
   * place where the effects' histories are committed.
   */
  template <int dim>
  class EnergyBalance
  {
  public:
    using Level = typename LoadPath<dim>::Level;

    /// A converged attempt, judged before it is accepted.
    struct Candidate
    {
      dealii::Vector<double> residual_raw;
      double                 stored_energy = 0.;
      /// External work minus stored energy change and friction dissipation.
      double                 released = 0.;
      double                 Pi_a     = 0.;
      /// |Pi_a| below Continuation/Detached fraction of |Pi_a0|.
      bool                   detached = false;
      /// The force of the grip, nN, and the contact length, nm.
      double                 F_res          = 0.;
      double                 contact_length = 0.;
    };

    EnergyBalance(const AllParameters       &prm,
                  const Discretisation<dim> &disc,
                  const Assembler<dim>      &assembly,
                  const PadEffects<dim>     &effects,
                  const ConvergedState<dim> &state,
                  dealii::TimerOutput       &timer);

    /// Pi_int + Pi_a + Pi_t of a state, aJ.
    double stored_energy(const dealii::Vector<double> &v) const;
    /// Pi_a of the pad points at x, aJ (0 without adhesion).
    double adhesion_energy(const std::vector<dealii::Point<dim>> &x) const;
    /// Pi_a of the unloaded strip, aJ (negative).
    double initial_adhesion_energy() const
    {
      return Pi_a0;
    }
    /// |Pi_a| below Continuation/Detached fraction of |Pi_a0| (never without
    /// adhesion).
    bool detached(const double Pi_a) const;

    Candidate judge(const dealii::Vector<double> &v) const;

    /// Move the state s to v at `next`: the grip's work, the commit of the
    /// effects' histories and their dissipation; across an instability
    /// (jump) what the step releases is booked as viscous work. Without
    /// commit (a branch with its friction frozen) the histories stay as
    /// they are and no dissipation is booked.
    void advance(ConvergedState<dim>          &s,
                 const dealii::Vector<double> &v,
                 const Level                  &next,
                 const Candidate              &c,
                 const bool                    jump,
                 const bool                    commit = true) const;

  private:
    PadContext context() const
    {
      return {state.history, nullptr};
    }

    const AllParameters       &prm;
    const Discretisation<dim> &disc;
    const Assembler<dim>      &assembly;
    const PadEffects<dim>     &effects;
    const ConvergedState<dim> &state;
    dealii::TimerOutput       &timer;
    const bool                 has_adhesion;
    const double               Pi_a0;
  };
} // namespace spatula

#endif
