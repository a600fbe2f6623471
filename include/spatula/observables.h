#ifndef spatula_observables_h
#define spatula_observables_h

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace spatula
{
  /**
   * What is measured at a converged state (model.md §6), in reported units:
   * forces in nN and energies in aJ for the full width w_pad, lengths in nm,
   * angles in degrees. One row of history.csv.
   */
  struct StepRecord
  {
    unsigned int step     = 0;
    double       ubar     = 0.;
    double       theta_sh = 0.;
    /// Force of the grip on the strip, from the reactions at RS.
    double F_T = 0., F_N = 0., F_res = 0., alpha = 0.;
    /// The same force from the pad: -w_pad times the integrated traction.
    double F_pad_T = 0., F_pad_N = 0.;
    double Pi_int = 0., Pi_a = 0.;
    /// Energy in the sticking penalty springs of the friction model.
    double Pi_t = 0.;
    /// Accumulated friction dissipation, external work, viscous work.
    double D_fric = 0., W_ext = 0., W_visc = 0.;
    /// Stored energy the mesh changes of adaptive refinement added.
    double W_mesh = 0.;
    double uPx = 0.;
    /// Reference length of the pad with d < d_cut, and the part that slips.
    double contact_length = 0., slip_fraction = 0.;
    unsigned int newton_iterations = 0;
    unsigned int step_cuts         = 0;
    double       step_size         = 0.;
    /// The step ended an instability passed by continuation.
    bool jump = false;
    unsigned int n_dofs = 0;

    /// W_ext + W_mesh - (dPi_int + dPi_a + dPi_t + D_fric + W_visc) since
    /// the start.
    double energy_balance_residual(const StepRecord &initial) const
    {
      return W_ext + W_mesh - (Pi_int - initial.Pi_int) - (Pi_a - initial.Pi_a) -
             (Pi_t - initial.Pi_t) - D_fric - W_visc;
    }
  };

  /**
   * An instability passed under displacement control (model.md §6): a step
   * at the smallest size allowed that Newton could not take, or that leapt
   * (it released energy, or lost contact), and where the continuation or
   * the leap landed.
   */
  struct Jump
  {
    enum class Kind
    {
      /// The tangent before it is (nearly) singular, or already indefinite.
      limit_point,
      /// The tangent is regular, but the strip moved to another equilibrium
      /// and released more than Step control/Jump energy.
      jump,
      /// Neither: Newton failed for other reasons (stick/slip switching)
      /// and the continuation only traversed a solver failure.
      solver_failure
    };

    /// What is measured on either side of it.
    struct Side
    {
      double alpha = 0., F_res = 0., contact_length = 0., Pi_a_ratio = 0.;
    };

    double       ubar = 0., theta_sh = 0.;
    /// -(change of stored energy) + work of the grip - friction work.
    double       energy_released = 0.;
    double       viscous_work    = 0.;
    double       adhesion_energy_change = 0.;
    unsigned int pseudo_steps = 0;
    /// Smallest eigenvalue of the tangent before the jump / initial one.
    double       eigenvalue_ratio = 0.;
    Kind         kind = Kind::solver_failure;
    Side         before, after;
    /// It ended the load-bearing contact: the snap-off.
    bool         ends_contact = false;

    /// A real limit point has a (nearly) singular tangent, or one that has
    /// already turned indefinite.
    bool limit_point() const
    {
      return eigenvalue_ratio < 1e-2;
    }

    /// "limit point", "jump" or "solver failure".
    const char *kind_name() const
    {
      return kind == Kind::limit_point ? "limit point" :
             kind == Kind::jump        ? "jump" :
                                         "solver failure";
    }
  };

  /// Where a limit point lies, extrapolated from the equilibria before it.
  struct Fold
  {
    double ubar = 0., alpha = 0.;
  };

  /**
   * The fold that the last three converged states before a limit point lead
   * to, or none. Near a regular fold the branch is ubar = ubar_c - a (alpha -
   * alpha_c)^2, so alpha(d) lags alpha_c by sqrt((ubar_c - ubar_d) / a): with
   * d bracketed to `bracket` nm the lag is of the order of sqrt(bracket / a),
   * and on a sharp fold (small a) it is hundredths of a degree. The parabola
   * through the three states gives alpha_c, the limit of alpha* as the
   * bracket closes. None if the states are not one smooth stretch of the
   * pull (a jump, a mesh change, a shaft rotation between them), or if the
   * parabola's vertex is not a maximum of ubar ahead of d within twice the
   * bracket: then they do not look like a fold.
   */
  std::optional<Fold> extrapolate_fold(const std::vector<StepRecord> &records, double bracket);

  /// The peeling events b, c, d, e of model.md §6 and alpha* = alpha(d).
  struct PeelingEvents
  {
    std::optional<StepRecord> b, c, d, e;
    /// The two signs of b: the first local maximum of alpha, and Pi_a
    /// leaving -Pi_a0 (by 0.1 %).
    std::optional<StepRecord> first_alpha_maximum, adhesion_leaves;

    /// alpha at d, and its change against d found with twice the final step.
    double alpha_star        = 0.;
    double alpha_star_change = 0.;
    double eigenvalue_ratio_at_d = 0.;
    /// The limit point after d, where it is one (extrapolate_fold()).
    std::optional<Fold> fold;
    /// The instability after d (index into RunSummary::jumps).
    unsigned int snap_off = 0;

    /// Update b and c with the newest converged state (jumps excluded).
    void observe(const std::vector<StepRecord> &records, const double Pi_a0);

    /// The strip snapped off from `last_attached` to `landed`: d and e, and
    /// alpha* with the evidence for it.
    void snapped_off(const StepRecord  &last_attached,
                     const StepRecord  &landed,
                     const double       eigenvalue_ratio,
                     const double       change_against_coarser_step,
                     const std::optional<Fold> &fold_ahead,
                     const unsigned int instability)
    {
      d                     = last_attached;
      fold                  = fold_ahead;
      alpha_star            = last_attached.alpha;
      eigenvalue_ratio_at_d = eigenvalue_ratio;
      alpha_star_change     = change_against_coarser_step;
      e                     = landed;
      snap_off              = instability;
    }
  };

  /// The wall time of one part of the run (TimerOutput's sections).
  struct Timing
  {
    std::string  section;
    double       seconds = 0.;
    unsigned int calls   = 0;
  };

  struct RunSummary
  {
    /// detached (a snap-off ended the contact), peeled_off (the contact
    /// ended without an instability), max_displacement_reached, failed or
    /// interrupted.
    std::string             status;
    std::string             message;
    PeelingEvents           events;
    std::vector<Jump>       jumps;
    std::vector<StepRecord> records;
    double       Pi_a0 = 0.;
    double       F_res_max = 0., F_T_max = 0., F_N_max = 0.;
    unsigned int n_steps = 0, n_newton_iterations = 0, n_step_cuts = 0;
    /// Newton iterations spent in attempts that were cut, and in continuation.
    unsigned int n_failed_iterations = 0, n_continuation_iterations = 0;
    /// The largest number of dofs of the run, and how often the mesh changed.
    unsigned int n_dofs = 0, n_mesh_changes = 0;
    double       wall_time = 0.;
    /// max over the run of |energy balance residual| / max(W_ext)
    double       energy_balance_error = 0.;
    double       initial_eigenvalue = 0.;
    std::vector<Timing> timings;
    /// How the program was called.
    std::string command_line;

    /// What supports alpha* besides the state d itself (model.md §6).
    struct Evidence
    {
      /// The largest alpha of the states after c (up to d, or to the end).
      double alpha_max_after_c = 0., ubar_of_alpha_max = 0.;
      /// duPx/dubar over the last nm of pull before d, and whether the pad
      /// slides as a whole there (every point in contact slips).
      double uPx_rate_at_d  = 0.;
      bool   pad_slides_at_d = false;
    } evidence;
  };
} // namespace spatula

#endif
