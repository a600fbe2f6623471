#ifndef spatula_peeling_problem_h
#define spatula_peeling_problem_h

#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <spatula/adhesion_law.h>
#include <spatula/assembly.h>
#include <spatula/discretisation.h>
#include <spatula/linear_solver.h>
#include <spatula/load_path.h>
#include <spatula/neo_hookean.h>
#include <spatula/newton_solver.h>
#include <spatula/observables.h>
#include <spatula/pad_effects.h>
#include <spatula/parameters.h>
#include <spatula/step_control.h>

#include <chrono>
#include <functional>
#include <deque>
#include <memory>

namespace spatula
{
  class Checkpoint;
  class HistoryWriter;
  class VtuWriter;
  template <int dim>
  class FrontRefinement;

  /**
   * The driver (step-44's Solid): owns the discretisation, the scene's
   * effects, the load path and the stepping, and writes the outputs.
   * A converged step is the only place where contact history is committed.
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
    /// The last converged displacement.
    const dealii::Vector<double> &solution() const
    {
      return u;
    }
    /// Hanging nodes plus homogeneous Dirichlet rows at RS.
    const dealii::AffineConstraints<double> &newton_constraints() const
    {
      return constraints;
    }
    const FrictionEffect<dim> *friction_effect() const
    {
      return friction.get();
    }
    const AdhesionEffect<dim> *adhesion_effect() const
    {
      return adhesion.get();
    }
    /// The observables of the current converged state (not committed).
    StepRecord observe() const;
    /**
     * Adaptive refinement: refine and coarsen until the mesh follows the
     * cohesive zone of the state `at`, carrying the converged state, the
     * friction history and the given vectors over; the converged state's
     * stored energy is then that of the new mesh, the change booked as
     * W_mesh. Returns false if the mesh already followed the front.
     */
    bool follow_front(const dealii::Vector<double>              &at,
                      const std::vector<dealii::Vector<double> *> &carried = {});
    /**
     * After follow_front(): solve the load level of the converged state
     * again on the new mesh, from that state, and take the solution as the
     * converged state (its friction history committed); the energy it gives
     * off is booked to W_mesh. False if Newton fails (the state stays as it
     * was carried over).
     */
    bool         solve_again();
    /// Newton iterations of the last solve_again().
    unsigned int last_solve_again = 0;
    /// Initial adhesion energy, aJ (negative).
    double initial_adhesion_energy() const
    {
      return Pi_a0;
    }

  private:
    using Level = typename LoadPath<dim>::Level;

    struct Attempt
    {
      dealii::Vector<double> u;
      NewtonSolver::Result   newton;
    };

    /// A converged attempt, judged before it is accepted.
    struct Candidate
    {
      dealii::Vector<double> residual_raw;
      double                 stored_energy = 0.;
      /// External work minus stored energy change and friction dissipation.
      double                 released = 0.;
      double                 Pi_a     = 0.;
      bool                   detached = false;
    };

    /// Everything a step changes, to go back when a jump must be retaken.
    struct Snapshot
    {
      dealii::Vector<double>          u, velocity, residual_raw;
      Level                           level;
      std::vector<double>             grip_reaction;
      std::unique_ptr<ContactHistory> history;
      double                          D_fric, W_ext, W_visc, stored_energy, Pi_a;
    };

    /// Where the stepping through the stages stands between two steps.
    struct Stepping
    {
      unsigned int       stage = 0;
      StepControl::State control{};
      /// Steps are being cut to the minimum to bracket the snap-off.
      bool               bracketing_snap = false;
      /// |dPi_a/dload| of the last quasi-static step of the stage; none yet.
      double             peel_rate = -1.;
      unsigned int       cuts      = 0;
      /// The failed steps since the last jump: step size, alpha before.
      std::vector<std::pair<double, double>> failures;
    };

    /// Constraints, matrix and vectors for the current dofs.
    void setup_system();
    /// One round of the flagged mesh change, carrying the vectors over, and
    /// the per-cell values (by active cell index) if given.
    void execute_mesh_change(const std::vector<dealii::Vector<double> *> &carried,
                             std::vector<double> *cell_data = nullptr);

    /// Write (or, loading, restore) everything a resumed run needs.
    void transfer(Checkpoint &c, Stepping &s);
    void write_checkpoint(Stepping s);

    void set_grip_values(dealii::Vector<double> &v, const Level &level) const;
    void grip_rate(dealii::Vector<double> &g, const Level &level) const;
    void factorize_tangent(const dealii::Vector<double> &at, const Level &level);
    /// du/ds from the factorised tangent and its load term.
    void   update_velocity();
    /// Inverse iteration with the factorised tangent: the eigenvalue of
    /// smallest magnitude and, if asked, its mode.
    double smallest_eigenvalue(dealii::Vector<double> *mode = nullptr) const;

    dealii::Vector<double> predict(const Level &next, const double ds) const;
    Attempt solve_from(dealii::Vector<double>        start,
                       const Level                  &next,
                       const double                  viscosity      = 0.,
                       const dealii::Vector<double> *reference      = nullptr,
                       const unsigned int            max_iterations = 0,
                       const bool                    active_set     = false);
    /// Solve with the friction points held on their stick/slip branches,
    /// updated from each solution; true once they no longer change (the
    /// caller checks the unheld residual). Nothing to do without friction.
    bool settle_branches(dealii::Vector<double>                              &v,
                         const std::function<bool(dealii::Vector<double> &)> &solve_held);
    /// Pi_int + Pi_a + Pi_t of a state, aJ.
    double    stored_energy(const dealii::Vector<double> &v) const;
    Candidate judge(const dealii::Vector<double> &v) const;
    /// Pi_a of the pad points at x, aJ (0 without adhesion).
    double    adhesion_energy(const std::vector<dealii::Point<dim>> &x) const;
    /// Move the converged state to v: external work, friction commit; the
    /// energy a jump releases is booked as dissipated by the jump.
    void advance_state(const dealii::Vector<double> &v,
                       const Level                  &next,
                       const Candidate              &c,
                       const bool                    jump);
    void accept(const Attempt     &attempt,
                const Candidate   &c,
                const Level       &next,
                const double       ds,
                const unsigned int cuts,
                const bool         jump);
    bool     pass_instability(const Level &next, Jump &jump, Attempt &end, Candidate &c);
    /// Why a step failed: its size, the residual history of its Newton
    /// solve and where the largest residual sits.
    std::string diagnose(const Attempt &a, double ds) const;
    Snapshot snapshot() const;
    void     restore(const Snapshot &s);
    /// Arc-length control from the state `from` through the snap-off at
    /// ubar_d until the strip is detached, into branch.csv; the state it
    /// ends in is the caller's to restore.
    void     trace_branch(const Snapshot &from, double ubar_d);

    StepRecord observe(const dealii::Vector<double> &residual_raw) const;
    void       report(const StepRecord &r) const;
    /// VTU of a state (and its friction history), labelled as record r.
    void       write_vtu(const StepRecord             &r,
                         const dealii::Vector<double> &state,
                         const ContactHistory         *history) const;
    void       report(const Jump &j) const;
    void       finish();

    const AllParameters prm;
    const AdhesionLaw   adhesion_law;
    const double        d_eq;

    Discretisation<dim>                  disc;
    const NeoHookean<dim>                material;
    std::unique_ptr<AdhesionEffect<dim>> adhesion;
    std::unique_ptr<FrictionEffect<dim>> friction;
    Assembler<dim>                       assembly;
    const LoadPath<dim>                  load_path;
    const NewtonSolver                   newton;

    dealii::AffineConstraints<double> constraints;
    dealii::SparseMatrix<double>      jacobian;
    std::unique_ptr<DirectSolver>     direct_solver;

    /// Converged state and its predictor direction du/ds.
    dealii::Vector<double> u;
    dealii::Vector<double> velocity;
    /// Rate of the prescribed displacement, and the load term -C^T K g of
    /// the last assembled Jacobian (the predictor's right-hand side).
    dealii::Vector<double> g_rate;
    dealii::Vector<double> load_term;

    Level                   level;
    std::vector<StepRecord> records;
    std::vector<double>     grip_reaction; ///< per grip dof, per unit depth
    dealii::Vector<double>  residual_raw;  ///< R(u) of the converged state
    dealii::Vector<double>  viscous_diagonal;
    /// With path following: the states of the last steps of the pull, the
    /// oldest of them at least Path following/Start before d behind.
    std::deque<Snapshot>    recent;
    /// The softest mode at the last instability, where continuation starts.
    dealii::Vector<double>  unstable_mode;
    double                  Pi_a0 = 0.;
    double                  D_fric = 0., W_ext = 0., W_visc = 0., W_mesh = 0.;
    /// With adaptive refinement: what decides the mesh, the refine and
    /// coarsen flags of every mesh change so far (a resumed run replays
    /// them to get the same cells and dof numbers), and the accepted steps
    /// since the mesh was last checked.
    std::unique_ptr<FrontRefinement<dim>> refinement;
    std::vector<std::vector<char>>        mesh_changes;
    unsigned int                          steps_since_check = 0;
    double                  current_stored_energy = 0.;
    /// Pi_a of the converged state, on the current mesh.
    double                  converged_Pi_a = 0.;
    double                  initial_eigenvalue = 0.;
    /// Wall time of the run before it was last resumed, and when it was.
    double                                earlier_wall_time = 0.;
    std::chrono::steady_clock::time_point run_start;

    RunSummary                     summary;
    std::unique_ptr<HistoryWriter> history_writer;
    std::unique_ptr<VtuWriter>     vtu_writer;
    mutable dealii::TimerOutput    timer;
    /// SPATULA_DEBUG set: every Newton solve is traced on stderr.
    const bool debug;
  };
} // namespace spatula

#endif
