#ifndef spatula_peeling_problem_h
#define spatula_peeling_problem_h

#include <deal.II/base/timer.h>

#include <deal.II/lac/vector.h>

#include <spatula/adhesion_law.h>
#include <spatula/assembly.h>
#include <spatula/converged_state.h>
#include <spatula/discretisation.h>
#include <spatula/energy_balance.h>
#include <spatula/load_path.h>
#include <spatula/load_stepper.h>
#include <spatula/neo_hookean.h>
#include <spatula/nonlinear_problem.h>
#include <spatula/observables.h>
#include <spatula/observer.h>
#include <spatula/pad_effects.h>
#include <spatula/parameters.h>

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace spatula
{
  class Checkpoint;
  class HistoryWriter;
  class VtuWriter;
  template <int dim>
  class FrontRefinement;

  /**
   * The driver (step-44's Solid): it owns the discretisation, the scene's
   * effects and the converged state, and runs the load path stage by stage:
   * each step is solved by the nonlinear problem, classified by the load
   * stepper and, if accepted, moved into the converged state by the energy
   * balance. Instabilities go to the continuation, the branch through the
   * snap-off to the arc-length tracer. Its member functions are spread over
   * peeling_problem.cc (the stepping), mesh_adaptation.cc and
   * checkpoint_restart.cc.
   */
  template <int dim>
  class PeelingProblem
  {
  public:
    explicit PeelingProblem(const AllParameters &prm);
    ~PeelingProblem();

    /// Load the strip until it detaches (or the load path ends); with
    /// resume, go on from the checkpoint in the output directory.
    RunSummary run(bool resume = false);

    const Discretisation<dim> &discretisation() const
    {
      return disc;
    }
    const Assembler<dim> &assembler() const
    {
      return assembly;
    }
    const PadEffects<dim> &pad_effects() const
    {
      return effects;
    }
    /// The residual, Jacobian and constraints about the converged state.
    const NonlinearProblem<dim> &system() const
    {
      return nonlinear;
    }
    const ConvergedState<dim> &converged_state() const
    {
      return state;
    }
    /// The last converged displacement.
    const dealii::Vector<double> &solution() const
    {
      return state.u;
    }
    /// The observables of the converged state, with its residual evaluated
    /// anew (after the commit).
    StepRecord observe() const;
    /// Initial adhesion energy, aJ (negative).
    double initial_adhesion_energy() const
    {
      return Pi_a0;
    }

    /**
     * Adaptive refinement: refine and coarsen until the mesh follows the
     * cohesive zone of the state `at` and of the converged state, carrying
     * the converged state and the given vectors over; the converged state's
     * stored energy is then that of the new mesh, the change booked as
     * W_mesh. Returns false if the mesh already followed the front.
     */
    bool follow_front(const dealii::Vector<double>              &at,
                      const std::vector<dealii::Vector<double> *> &carried = {});
    /**
     * After follow_front(): solve the load level of the converged state
     * again on the new mesh, from that state, and take the solution as the
     * converged state (its histories committed); the energy it gives off is
     * booked to W_mesh. False if Newton fails (the state stays as it was
     * carried over).
     */
    bool         solve_again();
    /// Newton iterations of the last solve_again().
    unsigned int last_solve_again = 0;

  private:
    using Level     = typename LoadPath<dim>::Level;
    using Attempt   = typename NonlinearProblem<dim>::Attempt;
    using Candidate = typename EnergyBalance<dim>::Candidate;

    /// Outputs opened, and the state read from the checkpoint (resume) or
    /// the initial tangent factorised; the stepping state to start from.
    LoadStepper::State start(const bool resume);
    /// Load steps through one stage until its end (true) or until the run
    /// ends (false: snap-off, failure, signal).
    bool run_stage(LoadStepper::State &at, const bool resuming);
    /// A signal ends the run (true); else a checkpoint is due or not.
    bool stop_or_checkpoint(const LoadStepper &stepper);
    /// Solve one step of size ds to `next`; with adaptive refinement the
    /// mesh may follow the front first, and the step is then solved again.
    Attempt solve_step(const Level &next, const double ds, const bool last_resort);
    /// If the mesh changed since the converged state was accepted: solve
    /// that state again on the new mesh (solve_again()), so that a step cut
    /// after the change starts from an equilibrium of the mesh it is on.
    void settle();
    /// The instability between the converged state and `next` (Newton
    /// failed or leapt at the smallest size allowed): bracket it, pass it by
    /// continuation, record it. False when the run ends there.
    bool pass_instability(LoadStepper &stepper, Attempt attempt, Candidate candidate,
                          const double ds);
    /// The candidate leaves no contact, or shrinks it while the force falls
    /// below Contact loss fraction of the converged state's: it ended the
    /// load-bearing contact.
    bool ends_contact(const Candidate &c) const;
    /// The last accepted step left no pad point in contact without an
    /// instability: the run ends with status peeled_off.
    bool peeled_off();
    /// Complete the record of an instability passed and list it.
    void record_jump(Jump &jump, const StepRecord &before, const double released);
    /// Take the attempt as the new converged state and record it.
    void accept(const Attempt     &attempt,
                const Candidate   &c,
                const Level       &next,
                const double       ds,
                const unsigned int cuts,
                const bool         jump);
    /// Path following keeps the states of the last steps of the pull.
    void remember_for_path_following();
    /// Arc-length from the oldest state remembered through the snap-off
    /// into branch.csv, the state put back after it; false if there is
    /// none to start from.
    bool trace_branch(const double ubar_d);
    RunSummary finish();
    /// What the start-up banner says of the run.
    std::vector<std::pair<std::string, std::string>> banner() const;
    /// The evidence for alpha* from the records (RunSummary::Evidence).
    void       find_evidence();

    void setup_system();
    /// One round of the flagged mesh change, carrying the vectors over, and
    /// the per-cell values (by active cell index) if given.
    void execute_mesh_change(const std::vector<dealii::Vector<double> *> &carried,
                             std::vector<double> *cell_data = nullptr);
    /// Why a step failed: its size, the residual history of its Newton
    /// solve and where the largest residual sits.
    std::string diagnose(const Attempt &a, double ds) const;
    /// VTU of a state, labelled as record r.
    void write_vtu(const StepRecord &r, const ConvergedState<dim> &s) const;
    /// VTU of b and c where the interval has not written them.
    void write_event_vtu();

    /// Write (or, loading, restore) everything a resumed run needs.
    void transfer(Checkpoint &c, LoadStepper::State &s);
    void write_checkpoint(LoadStepper::State s);

    const AllParameters       prm;
    const AdhesionLaw         adhesion_law;
    mutable dealii::TimerOutput timer;
    Discretisation<dim>       disc;
    const NeoHookean<dim>     material;
    const PadEffects<dim>     effects;
    Assembler<dim>            assembly;
    const LoadPath<dim>       load_path;
    ConvergedState<dim>       state;
    NonlinearProblem<dim>     nonlinear;
    const EnergyBalance<dim>  balance;
    const Observer<dim>       observer;

    std::vector<StepRecord> records;
    /// With path following: the states of the last steps of the pull, the
    /// oldest of them at least Path following/Start before d behind.
    std::deque<ConvergedState<dim>> recent;
    /// The softest mode at the last instability, where continuation starts.
    dealii::Vector<double> unstable_mode;
    const double           Pi_a0;
    double                 initial_eigenvalue = 0.;
    /// With adaptive refinement: what decides the mesh, the refine and
    /// coarsen flags of every mesh change so far (a resumed run replays
    /// them to get the same cells and dof numbers), and the accepted steps
    /// since the mesh was last checked.
    std::unique_ptr<FrontRefinement<dim>> refinement;
    std::vector<std::vector<char>>        mesh_changes;
    unsigned int                          steps_since_check = 0;
    /// The mesh changed after the converged state was accepted, and that
    /// state was carried over but not solved again (settle()).
    bool                                  unsettled = false;
    unsigned int                          last_checkpoint   = 0;
    /// A write failed: the run ended there (its checkpoint is kept).
    bool                                  output_failed = false;
    /// Path following has traced its branch.
    bool                                  traced = false;
    /// The pivots KLU held when the load step in hand began, and on which
    /// mesh: a run stopped in that step's continuation goes back to them.
    struct
    {
      std::shared_ptr<const std::vector<double>> pivots;
      unsigned int                               mesh_changes = 0;
    } step_start;
    /// For ParaView: the states that may be b (the first alpha maximum, seen
    /// a step after it; Pi_a leaving -Pi_a0) and c (known only at the end),
    /// and the state before the last step.
    struct
    {
      std::optional<ConvergedState<dim>> previous, b_alpha, b_leaves, c;
    } event_states;
    /// Wall time of the run before it was last resumed, and when it was.
    double                                earlier_wall_time = 0.;
    std::chrono::steady_clock::time_point run_start;

    RunSummary                     summary;
    std::unique_ptr<HistoryWriter> history_writer;
    std::unique_ptr<VtuWriter>     vtu_writer;
    /// SPATULA_DEBUG set: the instabilities are traced on stderr.
    const bool debug;
  };
} // namespace spatula

#endif
