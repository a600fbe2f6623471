#ifndef spatula_step_control_h
#define spatula_step_control_h

#include <spatula/parameters.h>

#include <algorithm>

namespace spatula
{
  /**
   * The adaptive load increment of one stage: it grows after easy steps,
   * is cut after a failure down to a minimum, and does not grow on the step
   * right after a cut (which would only fail again).
   */
  class StepControl
  {
  public:
    /// scale converts the nm sizes of the parameters to the stage's unit.
    StepControl(const Parameters::StepControl &prm, const double initial, const double scale)
      : prm(prm)
      , minimum(prm.minimum_step * scale)
      , maximum(prm.maximum_step * scale)
      , jump(prm.jump_step * scale)
      , current(initial)
    {}

    double size() const
    {
      return current;
    }

    /// A step of the current size converged in the given iterations.
    void succeeded(const unsigned int iterations)
    {
      if (!just_cut && iterations <= prm.easy_iterations)
        current = std::min(current * prm.growth_factor, maximum);
      just_cut = false;
    }

    /// Cut after a failure; false if the step was already at the minimum.
    bool cut()
    {
      if (at_minimum())
        return false;
      current  = std::max(current * prm.cut_factor, minimum);
      just_cut = true;
      return true;
    }

    bool at_minimum() const
    {
      return current <= minimum * (1. + 1e-12);
    }

    /// Small enough that a failure is taken for an instability.
    bool at_jump_size() const
    {
      return current <= jump * (1. + 1e-12);
    }

    /// The size below which a failure is taken for an instability.
    double jump_size() const
    {
      return jump;
    }

    void restart(const double size)
    {
      current  = std::clamp(size, minimum, maximum);
      just_cut = false;
    }

    /// What a checkpoint keeps of it.
    struct State
    {
      double current;
      bool   just_cut;
    };
    State state() const
    {
      return {current, just_cut};
    }
    void resume(const State &s)
    {
      current  = s.current;
      just_cut = s.just_cut;
    }

  private:
    const Parameters::StepControl &prm;
    const double                   minimum, maximum, jump;
    double                         current;
    bool                           just_cut = false;
  };
} // namespace spatula

#endif
