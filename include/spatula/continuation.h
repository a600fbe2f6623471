#ifndef spatula_continuation_h
#define spatula_continuation_h

#include <deal.II/lac/vector.h>

#include <spatula/converged_state.h>
#include <spatula/energy_balance.h>
#include <spatula/nonlinear_problem.h>
#include <spatula/observables.h>
#include <spatula/parameters.h>

namespace spatula
{
  /**
   * Pseudo-transient continuation (model.md §6) from the converged state to
   * a load level where Newton fails at every step size: implicit pseudo-time
   * steps of R(u) + c E (u - u_prev) = 0, with c adapted so that each moves
   * the strip about a fixed stride, until plain Newton converges. Each
   * pseudo step is a converged state of a viscous problem, so it commits
   * friction history and moves the converged state; the energy it releases
   * is the work of the viscosity.
   */
  template <int dim>
  class PseudoTransientContinuation
  {
  public:
    using Level     = typename LoadPath<dim>::Level;
    using Attempt   = typename NonlinearProblem<dim>::Attempt;
    using Candidate = typename EnergyBalance<dim>::Candidate;

    PseudoTransientContinuation(const AllParameters       &prm,
                                NonlinearProblem<dim>     &system,
                                const EnergyBalance<dim>  &balance,
                                ConvergedState<dim>       &state);

    /**
     * Pass to `next`. Past a limit point (jump.limit_point()) the strip
     * starts off along the softest mode, downhill. True with the plain
     * Newton solution `end` and its judgement once the strip has come to
     * rest; false if it did not within the allowed pseudo steps or a
     * signal asked to stop, with the state moved along the way (the caller
     * goes back). The Newton iterations spent are added to `iterations`.
     *
     * Where it lands is where the flow comes to rest: Newton is tried once
     * the strip is at rest, every 20 pseudo steps, and at every one once no
     * pad point is in contact, but its solution is taken only within a
     * stride of the flow, so that Newton does not pick another equilibrium
     * than the one the flow reaches. No threshold on Pi_a or the force
     * stops it earlier.
     */
    bool pass(const Level                  &next,
              const dealii::Vector<double> &unstable_mode,
              Jump                         &jump,
              Attempt                      &end,
              Candidate                    &c_end,
              unsigned int                 &iterations);

  private:
    const AllParameters      &prm;
    NonlinearProblem<dim>    &system;
    const EnergyBalance<dim> &balance;
    ConvergedState<dim>      &state;
  };
} // namespace spatula

#endif
