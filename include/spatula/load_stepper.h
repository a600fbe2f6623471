#ifndef spatula_load_stepper_h
#define spatula_load_stepper_h

#include <spatula/parameters.h>
#include <spatula/step_control.h>

#include <utility>
#include <vector>

namespace spatula
{
  class Checkpoint;

  /**
   * The load stepping of one stage (model.md §6, "Load stepping"): the
   * adaptive step size, the tests that tell a quasi-static step from one
   * that leapt over an instability, the cutting of failed steps down to the
   * jump size, and the bracketing of d down to the minimum step. It
   * classifies each attempt; what is done with it is the driver's.
   */
  class LoadStepper
  {
  public:
    /// What a step has come to.
    enum class Verdict
    {
      accept, ///< a quasi-static step: take it
      cut,    ///< failed or leapt: retry it smaller
      instability ///< failed or leapt at the smallest size allowed
    };

    /// Where the stepping of a run stands between two steps, for checkpoints.
    struct State
    {
      unsigned int       stage = 0;
      StepControl::State control{};
      /// Steps are being cut to the minimum to bracket the snap-off.
      bool               bracketing_snap = false;
      /// |dPi_a/dload| of the last quasi-static step of the stage; none yet.
      double             peel_rate = -1.;
      /// How far past the last state the growth of du/ds over the last step
      /// foretells a fold; none (-1) where du/ds did not grow.
      double             foretold = -1.;
      /// The same, where it is nearer than the fold the step before
      /// foretold, as towards a limit point; none (-1) otherwise.
      double             fold_ahead = -1.;
      unsigned int       cuts      = 0;
      /// The last attempt from the present state that converged and was
      /// cut: its size and max |u - predictor|; none (-1).
      double             cut_size = -1.;
      double             cut_off  = -1.;
      /// The failed steps since the last jump: step size, alpha before.
      std::vector<std::pair<double, double>> failures;

      void transfer(Checkpoint &c);
    };

    /// jump_energy: the energy (aJ) a step may release and still be
    /// quasi-static.
    LoadStepper(const Parameters::StepControl &prm,
                const bool                     rotating,
                const double                   jump_energy,
                const unsigned int             stage);
    /// Go on from a checkpointed state of this stage.
    void resume(const State &s);

    /// The next step, at most `remaining`.
    double size(const double remaining) const;
    /// A step that may not be cut any further gets the active-set fallback.
    bool last_resort() const;
    /// The step size that continuation targets past an instability.
    double jump_size() const
    {
      return control.jump_size();
    }

    /// What an attempted step came to, as far as the tests of a leap need.
    struct Outcome
    {
      bool   converged = false;
      /// The energy it released (aJ).
      double released = 0.;
      /// It lost the load-bearing contact (the driver's records tell).
      bool   ends_contact = false;
      /// How far Pi_a moved (aJ).
      double Pi_a_change = 0.;
      /// |du/ds| at its solution over |du/ds| at the last state.
      double velocity_ratio = 1.;
      /// |u - predictor| / |predictor - last state| (l2), and max |u - predictor| (nm).
      double departure     = 0.;
      double off_predictor = 0.;
    };

    /**
     * Classify the attempt of a step of size ds. A step that is not accepted
     * is recorded as a failure with alpha before it.
     */
    Verdict classify(const Outcome &o, const double ds, const double alpha_before);

    /// A step was accepted after its iterations.
    void accepted(const unsigned int iterations, const Outcome &o, const double ds);

    /// The fold ahead of the last state (-1: none foretold).
    double fold_ahead() const
    {
      return s.fold_ahead;
    }

    /// At an instability: a nearly singular tangent where Newton failed is
    /// a limit point, which may be d. Bracket it with the smallest steps
    /// first (true: the step was cut for that).
    bool bracket_limit_point(const bool converged, const bool limit_point);
    /// A snap-off found with a step above the minimum: bracket d (true:
    /// the step was cut for that).
    bool bracket_snap_off();
    /// Forget the last failure: the step will be taken again (a signal
    /// stopped the continuation).
    void undo_failure();
    /// After a jump: a fresh start at the initial size.
    void restart();

    /// alpha* against the next larger final step: alpha_d minus the alpha
    /// before the smallest failed step larger than ds (0 if none).
    double alpha_star_change(const double ds, const double alpha_d) const;

    unsigned int cuts() const
    {
      return s.cuts;
    }
    State state() const;

  private:
    const Parameters::StepControl &prm;
    const double                   initial;
    const double                   jump_energy;
    StepControl                    control;
    State                          s;
  };
} // namespace spatula

#endif
