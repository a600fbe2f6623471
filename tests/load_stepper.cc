// The fold that the growth of du/ds foretells (doc/model.md, "Instabilities"):
// with |du/ds|^2 = a + b / (s_fold - s), the fold foretold from two states
// lies at or beyond s_fold (exactly at it for a = 0); a converged, quiet step
// past the foretold fold is cut like a leap, one short of it is accepted; a
// fold is taken only where a step foretells it nearer than the step before,
// as towards a limit point. A step cut after it converged far from its
// predictor, whose retry lands as far off the predictor again, leapt; one
// whose retry lands off it in proportion to its size is at a kink.

#include <spatula/load_stepper.h>

#include "tests.h"

#include <cmath>

using spatula::LoadStepper;

namespace
{
  LoadStepper::Outcome quiet(const double velocity_ratio)
  {
    LoadStepper::Outcome o;
    o.converged      = true;
    o.velocity_ratio = velocity_ratio;
    return o;
  }

  /// Converged off the predictor: departure (relative) and distance (nm).
  LoadStepper::Outcome off(const double departure, const double distance)
  {
    LoadStepper::Outcome o = quiet(1.);
    o.departure            = departure;
    o.off_predictor        = distance;
    return o;
  }
} // namespace

int main()
{
  const spatula::Parameters::StepControl prm;

  bool beyond = true, exact = true, nearer = true;
  for (const double a : {0., 0.5, 1., 10.})
    for (const double s_fold : {1., 3.})
      {
        const auto speed = [&](const double s) { return std::sqrt(a + 1. / (s_fold - s)); };
        const double s0 = 0., s1 = 0.3, s2 = 0.6;
        LoadStepper  stepper(prm, false, 1.5, 0);
        stepper.accepted(3, quiet(speed(s1) / speed(s0)), s1 - s0);
        stepper.accepted(3, quiet(speed(s2) / speed(s1)), s2 - s1);
        const double foretold = s2 + stepper.fold_ahead();
        nearer = nearer && stepper.fold_ahead() > 0.;
        beyond = beyond && foretold >= s_fold - 1e-12;
        if (a == 0.)
          exact = exact && std::abs(foretold - s_fold) < 1e-12;
      }
  testing::check(beyond, "the foretold fold lies at or beyond the fold of a + b / (s_fold - s)");
  testing::check(exact, "and at it when du/ds has no regular part");
  testing::check(nearer, "and the second step foretells it nearer than the first");

  LoadStepper stepper(prm, false, 1.5, 0);
  stepper.accepted(3, quiet(1.2), 0.25);
  testing::check(stepper.fold_ahead() < 0., "one step over which du/ds grew foretells no fold",
                 testing::values(stepper.fold_ahead()));
  stepper.accepted(3, quiet(2.), 0.25);
  const double ahead = stepper.fold_ahead();
  testing::check(std::abs(ahead - 0.25 / 3.) < 1e-14,
                 "du/ds then doubled over 0.25: the fold is foretold 0.25 / 3 ahead",
                 testing::values(ahead));
  testing::check(stepper.classify(quiet(0.9), 1.2 * ahead, 0.) == LoadStepper::Verdict::cut,
                 "a converged, quiet step past it is cut");
  testing::check(stepper.classify(quiet(3.), 1.2 * ahead, 0.) == LoadStepper::Verdict::cut,
                 "also when du/ds grew on");
  testing::check(stepper.classify(quiet(3.), 0.8 * ahead, 0.) == LoadStepper::Verdict::accept,
                 "a step short of it is accepted");
  stepper.accepted(3, quiet(0.9), 0.8 * ahead);
  testing::check(stepper.fold_ahead() < 0. &&
                   stepper.classify(quiet(1.), 2., 0.) == LoadStepper::Verdict::accept,
                 "after a step where du/ds fell no fold is foretold",
                 testing::values(stepper.fold_ahead()));
  stepper.accepted(3, quiet(1.2), 0.25);
  testing::check(stepper.fold_ahead() < 0., "nor after one step of growth that follows it");
  stepper.accepted(3, quiet(1.05), 0.25);
  testing::check(stepper.fold_ahead() < 0.,
                 "nor where the next step foretells a fold farther away than that one",
                 testing::values(stepper.fold_ahead()));
  stepper.accepted(3, quiet(1.5), 0.25);
  testing::check(stepper.fold_ahead() > 0., "but where it foretells one nearer",
                 testing::values(stepper.fold_ahead()));
  stepper.restart();
  testing::check(stepper.fold_ahead() < 0., "a restart after a jump forgets the fold");

  // The leap that Type III at 75 deg made on three levels at the front
  // (doc/model.md, sign 7): a step of 0.356 nm cut for the energy it
  // released (1.70 aJ against 1.5), its retry of 0.178 nm 1.389 nm off the
  // predictor against 1.440, with a departure of 2.43.
  LoadStepper leap(prm, false, 1.5, 0);
  LoadStepper::Outcome released = off(1.26, 1.440);
  released.released             = 1.70;
  testing::check(leap.classify(released, 0.356, 0.) == LoadStepper::Verdict::cut,
                 "a step that released more than the jump energy is cut");
  testing::check(leap.classify(off(2.43, 1.389), 0.178, 0.) == LoadStepper::Verdict::cut,
                 "its retry, off the predictor by as much, is cut too");
  testing::check(leap.classify(off(0.26, 0.076), 0.089, 0.) == LoadStepper::Verdict::accept,
                 "the next retry, close to its predictor, is taken");
  LoadStepper kink(prm, false, 1.5, 0);
  kink.classify(released, 0.356, 0.);
  testing::check(kink.classify(off(2.43, 0.72), 0.178, 0.) == LoadStepper::Verdict::accept,
                 "at a kink the retry lands half as far off in half the step, and is taken");
  kink.classify(released, 0.356, 0.);
  testing::check(kink.classify(off(0.9, 1.389), 0.178, 0.) == LoadStepper::Verdict::accept,
                 "as is a retry that departs less than its predictor moved");
  LoadStepper after(prm, false, 1.5, 0);
  after.classify(released, 0.356, 0.);
  after.accepted(3, quiet(1.), 0.1);
  testing::check(after.classify(off(2.43, 1.389), 0.05, 0.) == LoadStepper::Verdict::accept,
                 "an accepted step forgets the cut one");
}
