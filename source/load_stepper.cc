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
    c.transfer(fold_ahead);
    c.transfer(foretold);
    c.transfer(cuts);
    c.transfer(cut_size);
    c.transfer(cut_off);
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

  LoadStepper::Verdict
  LoadStepper::classify(const Outcome &o, const double ds, const double alpha_before)
  {
    // A converged step may still have leapt over an instability: it then
    // releases energy that a quasi-static step cannot, or, when the pad
    // slides during the snap and friction books that energy, it loses the
    // contact, or loses adhesion far faster than the step before; or Newton
    // went far from the predictor, or du/ds fell steeply; or it
    // went past the fold that the last step foretold, which lies beyond the
    // real one (see accepted()), so that it cannot be on the branch it
    // started from. Either way the instability must be bracketed.
    const bool past_fold = s.fold_ahead > 0. && ds > s.fold_ahead;
    // Newton ending farther from the predictor than the predictor went is
    // a kink of the path or a leap, and cutting the step tells which: at a
    // kink it ends off the predictor by O(ds), across a leap by what the
    // leap spans, however short the step. (Type III at 75 deg with three
    // levels at the front: steps of 0.36 and 0.18 nm with departures 1.26
    // and 2.43 ended 1.44 and 1.39 nm off the predictor in max norm, and
    // the second was taken.) The test sits halfway, on a log scale,
    // between the two: off by more than sqrt(ds / cut size) times as much.
    const bool persists = o.converged && o.departure > 1. && s.cut_off > 0. &&
                          ds < s.cut_size &&
                          o.off_predictor > s.cut_off * std::sqrt(ds / s.cut_size);
    const bool jumped =
      o.converged &&
      (std::abs(o.released) > jump_energy || o.ends_contact ||
       o.departure > prm.leap_departure || o.velocity_ratio * prm.leap_velocity_drop < 1. ||
       past_fold || persists ||
       (s.peel_rate >= 0. &&
        std::abs(o.Pi_a_change) > jump_energy + prm.jump_peel_rate * s.peel_rate * ds));
    if (o.converged && !jumped)
      return Verdict::accept;

    ++s.cuts;
    s.failures.emplace_back(ds, alpha_before);
    if (o.converged)
      {
        s.cut_size = ds;
        s.cut_off  = o.off_predictor;
      }
    if (s.bracketing_snap ? !control.at_minimum() : !control.at_jump_size())
      {
        control.cut();
        return Verdict::cut;
      }
    return Verdict::instability;
  }

  void LoadStepper::accepted(const unsigned int iterations, const Outcome &o, const double ds)
  {
    s.peel_rate = std::abs(o.Pi_a_change) / ds;
    // Towards a limit point |du/ds|^2 = a + b / (s_fold - s): where the last
    // step saw it grow, 1 / |du/ds|^2 extrapolated linearly to zero foretells
    // the fold. That function is concave in s, so the line through two of
    // its points meets zero at or beyond s_fold, and each step foretells it
    // nearer than the step before. Growth without a fold (points switching
    // from stick to slip) foretells folds that do not draw nearer like
    // that; those are not taken.
    const double q        = 1. / (o.velocity_ratio * o.velocity_ratio);
    const double foretold = o.velocity_ratio > 1. ? ds * q / (1. - q) : -1.;
    // (Equal for a = 0, up to round-off.)
    const bool nearer = s.foretold >= 0. && foretold <= s.foretold * (1. + 1e-12) - ds;
    s.fold_ahead      = foretold >= 0. && nearer ? foretold : -1.;
    s.foretold        = foretold;
    s.cuts            = 0;
    s.cut_size        = -1.;
    s.cut_off         = -1.;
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
    s.peel_rate     = -1.;
    s.fold_ahead    = -1.;
    s.foretold      = -1.;
    s.cut_size      = -1.;
    s.cut_off       = -1.;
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
