#include <spatula/checkpoint.h>
#include <spatula/load_stepper.h>

#include <algorithm>
#include <cmath>

namespace spatula
{
  namespace
  {
    /// Converts the nm sizes of the step control to the stage's unit.
    double scale_of(const Parameters::StepControl &prm, const bool rotating)
    {
      return rotating ? prm.rotation_step / prm.initial_step : 1.;
    }
  } // namespace

  void LoadStepper::State::transfer(Checkpoint &c)
  {
    c.transfer(stage);
    c.transfer(control);
    c.transfer(bracketing_snap);
    c.transfer(peel_rate);
    c.transfer(cuts);
    c.transfer(failures);
  }

  LoadStepper::LoadStepper(const Parameters::StepControl &prm,
                           const bool                     rotating,
                           const double                   jump_energy,
                           const unsigned int             stage)
    : prm(prm)
    , initial(prm.initial_step * scale_of(prm, rotating))
    , jump_energy(jump_energy)
    , control(prm, initial, scale_of(prm, rotating))
  {
    s.stage = stage;
  }

  void LoadStepper::resume(const State &state)
  {
    s = state;
    control.resume(s.control);
  }

  double LoadStepper::size(const double remaining) const
  {
    return std::min(control.size(), remaining);
  }

  bool LoadStepper::last_resort() const
  {
    return s.bracketing_snap ? control.at_minimum() : control.at_jump_size();
  }

  LoadStepper::Verdict LoadStepper::classify(const bool   converged,
                                             const double released,
                                             const bool   lost_contact,
                                             const double Pi_a_change,
                                             const double ds,
                                             const double alpha_before)
  {
    // A converged step may still have leapt over an instability: it then
    // releases energy that a quasi-static step cannot, or, when the pad
    // slides during the snap and friction books that energy, it loses the
    // contact, or loses adhesion far faster than the step before; either
    // way the instability must be bracketed.
    const bool jumped =
      converged && (std::abs(released) > jump_energy || lost_contact ||
                    (s.peel_rate >= 0. &&
                     std::abs(Pi_a_change) > jump_energy + prm.jump_peel_rate * s.peel_rate * ds));
    if (converged && !jumped)
      return Verdict::accept;

    ++s.cuts;
    s.failures.emplace_back(ds, alpha_before);
    if (s.bracketing_snap ? !control.at_minimum() : !control.at_jump_size())
      {
        control.cut();
        return Verdict::cut;
      }
    return Verdict::instability;
  }

  void LoadStepper::accepted(const unsigned int iterations, const double Pi_a_change, const double ds)
  {
    s.peel_rate = std::abs(Pi_a_change) / ds;
    s.cuts      = 0;
    control.succeeded(iterations);
  }

  bool LoadStepper::bracket_limit_point(const bool converged, const bool limit_point)
  {
    // Run first at the jump size, the continuation took as many pseudo steps
    // as the second run, only to learn that d had to be bracketed.
    if (converged || s.bracketing_snap || !limit_point)
      return false;
    s.bracketing_snap = true;
    control.cut();
    return true;
  }

  bool LoadStepper::bracket_snap_off()
  {
    if (control.at_minimum())
      return false;
    s.bracketing_snap = true;
    control.cut();
    return true;
  }

  void LoadStepper::undo_failure()
  {
    --s.cuts;
    s.failures.pop_back();
  }

  void LoadStepper::restart()
  {
    s.cuts            = 0;
    s.bracketing_snap = false;
    s.failures.clear();
    control.restart(initial);
    s.peel_rate = -1.;
  }

  double LoadStepper::alpha_star_change(const double ds, const double alpha_d) const
  {
    double coarser = 0., change = 0.;
    for (const auto &[size, alpha] : s.failures)
      if (size > ds * (1. + 1e-9) && (coarser == 0. || size <= coarser))
        {
          coarser = size;
          change  = alpha_d - alpha;
        }
    return change;
  }

  LoadStepper::State LoadStepper::state() const
  {
    State copy   = s;
    copy.control = control.state();
    return copy;
  }
} // namespace spatula
