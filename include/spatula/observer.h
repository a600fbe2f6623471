#ifndef spatula_observer_h
#define spatula_observer_h

#include <deal.II/lac/vector.h>

#include <spatula/assembly.h>
#include <spatula/converged_state.h>
#include <spatula/discretisation.h>
#include <spatula/observables.h>
#include <spatula/output.h>
#include <spatula/pad_effects.h>
#include <spatula/parameters.h>

namespace spatula
{
  /**
   * What is measured at a converged state (model.md §6): the grip force and
   * its angle, the energies by book, the force of the pad tractions, the
   * contact length and slip fraction, uPx, and the pad fields for ParaView.
   */
  template <int dim>
  class Observer
  {
  public:
    Observer(const AllParameters       &prm,
             const Discretisation<dim> &disc,
             const Assembler<dim>      &assembly,
             const PadEffects<dim>     &effects);

    /// The record of state s, its forces from the reactions in R.
    StepRecord observe(const ConvergedState<dim> &s, const dealii::Vector<double> &R) const;
    /// The same with the reactions of the state itself.
    StepRecord observe(const ConvergedState<dim> &s) const
    {
      return observe(s, s.residual_raw);
    }

    /// The pad points of s and every effect's fields there.
    PadField pad_field(const ConvergedState<dim> &s) const;

  private:
    const AllParameters       &prm;
    const Discretisation<dim> &disc;
    const Assembler<dim>      &assembly;
    const PadEffects<dim>     &effects;
    const double               contact_gap;
  };
} // namespace spatula

#endif
