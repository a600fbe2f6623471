#ifndef spatula_nonlinear_problem_h
#define spatula_nonlinear_problem_h

#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <spatula/assembly.h>
#include <spatula/converged_state.h>
#include <spatula/discretisation.h>
#include <spatula/linear_solver.h>
#include <spatula/load_path.h>
#include <spatula/newton_solver.h>
#include <spatula/pad_effects.h>
#include <spatula/parameters.h>

#include <functional>
#include <memory>
#include <vector>

namespace spatula
{
  /**
   * The discrete equilibrium at a load level, linearised about the converged
   * state (its committed histories), between the driver and KINSOL (lethe's
   * split of the physics from the nonlinear solver): the constraints, the
   * Jacobian and its direct solver, the grip's prescribed values and rate,
   * the load term of the predictor, the viscous term of continuation, and
   * the solves themselves, with the active-set fallback for stick/slip
   * cycling. It reads the converged state and never changes it.
   */
  template <int dim>
  class NonlinearProblem
  {
  public:
    using Level = typename LoadPath<dim>::Level;

    struct Attempt
    {
      dealii::Vector<double> u;
      NewtonSolver::Result   newton;
      /// |u - predictor| / |predictor - converged state| (l2), where the
      /// caller measured it (0 otherwise).
      double                 departure = 0.;
      /// max |u - predictor| (nm), where departure was measured.
      double                 off_predictor = 0.;
      /// |du/ds| there / |du/ds| at the converged state (1 if not measured).
      double                 velocity_ratio = 1.;
      /// Converged only with the pad points held on their branches.
      bool                   settled = false;
    };

    NonlinearProblem(const AllParameters        &prm,
                     const Discretisation<dim>  &disc,
                     const Assembler<dim>       &assembly,
                     const PadEffects<dim>      &effects,
                     const LoadPath<dim>        &load_path,
                     const ConvergedState<dim>  &state,
                     dealii::TimerOutput        &timer);

    /// Constraints, matrix, direct solver and vectors for the current dofs;
    /// after every mesh change.
    void setup();
    /// The matrix lets go of the sparsity pattern before it is rebuilt.
    void release_matrix();

    /// Hanging nodes plus homogeneous Dirichlet rows at RS.
    const dealii::AffineConstraints<double> &constraints() const
    {
      return newton_constraints;
    }

    /// Put the grip's prescribed displacement at `level` into v.
    void set_grip_values(dealii::Vector<double> &v, const Level &level) const;

    /// R(v) as the assembler gives it (reactions in the grip rows), with
    /// the branches held during an active-set solve. False where v is
    /// inadmissible.
    bool residual(const dealii::Vector<double> &v, dealii::Vector<double> &R) const;
    /// The same with the constrained rows zeroed: what Newton drives to 0.
    bool constrained_residual(const dealii::Vector<double> &v, dealii::Vector<double> &R) const;
    /// The Jacobian at v, condensed (for checks; solves factorise their own).
    bool jacobian(const dealii::Vector<double> &v, dealii::SparseMatrix<double> &K) const;

    /// The pivots the factorisations reuse, for a checkpoint
    /// (DirectSolver::pivoted_values), and the same restored on resume.
    std::shared_ptr<const std::vector<double>> pivoted_values() const
    {
      return direct_solver->pivoted_values();
    }
    void restore_pivots(const std::vector<double> &values)
    {
      direct_solver->restore_pivots(matrix, values);
    }

    /// Assemble and factorise the tangent at `at`, with the load term of
    /// the stage of `level`.
    void factorize_tangent(const dealii::Vector<double> &at, const Level &level);
    /// du/ds from the factorised tangent and its load term.
    void tangent_velocity(dealii::Vector<double> &velocity) const;
    /// rhs <- K^{-1} rhs with the factorised tangent, constraints distributed.
    void solve_tangent(dealii::Vector<double> &rhs, const bool refine) const;
    /// Inverse iteration with the factorised tangent: the eigenvalue of
    /// smallest magnitude and, if asked, its mode. Started from `mode` if
    /// it holds one of the right size (to track it along the path), else
    /// from a fixed random vector; at most `iterations` steps, to a
    /// relative change of `tolerance`.
    double smallest_eigenvalue(dealii::Vector<double> *mode       = nullptr,
                               const unsigned int      iterations = 100,
                               const double            tolerance  = 1e-8) const;
    /// -C^T K g and g of the last factorised tangent.
    const dealii::Vector<double> &load_term() const
    {
      return load;
    }
    const dealii::Vector<double> &grip_rate() const
    {
      return g_rate;
    }

    /// The converged state moved along its tangent by ds, with the grip
    /// values of `next` (model.md §6 on the predictor).
    dealii::Vector<double> predict(const Level &next, const double ds) const;

    /**
     * Newton from `start` to the equilibrium at `next`. With viscosity > 0
     * the problem is the viscous one of continuation, R(u) + c D (u - ref)
     * = 0 (D from set_damping()). With active_set, a failed solve
     * is tried again with the stick/slip branches held.
     */
    Attempt solve_from(dealii::Vector<double>        start,
                       const Level                  &next,
                       const double                  viscosity      = 0.,
                       const dealii::Vector<double> *reference      = nullptr,
                       const unsigned int            max_iterations = 0,
                       const bool                    active_set     = false);

    /// Solve with the pad points held on their branches, updated from each
    /// solution; true once they no longer change (the caller checks the
    /// unheld residual). False at once if no law of the scene has branches.
    bool settle_branches(dealii::Vector<double>                              &v,
                         const std::function<bool(dealii::Vector<double> &)> &solve_held);

    /// Hold every pad point on the branch it has at v for all later
    /// solves (path following with frozen friction), until release_branches().
    /// False, and nothing held, if no law of the scene has branches.
    bool freeze_branches(const dealii::Vector<double> &v)
    {
      frozen = effects.branches(state.history, assembly.pad_positions(v));
      held   = frozen.empty() ? nullptr : &frozen;
      return held != nullptr;
    }
    void release_branches()
    {
      held = nullptr;
      frozen.clear();
    }

    /// The damping M of continuation's flow (Continuation/Damping), times
    /// Young's modulus: the lumped mass matrix scaled to 1 on an interior
    /// node of the coarse mesh of degree 1, or 1 on every free dof. (The
    /// stiffness diagonal would make penalty-stiff sticking points hardly
    /// move at all.)
    void set_damping();
    const dealii::Vector<double> &viscous_diagonal() const
    {
      return damping;
    }

    /// Current positions of the pad points.
    std::vector<dealii::Point<dim>> pad_positions(const dealii::Vector<double> &v) const
    {
      return assembly.pad_positions(v);
    }

  private:
    PadContext context() const
    {
      return {state.history, held};
    }
    void compute_grip_rate(const Level &level);

    const AllParameters       &prm;
    const Discretisation<dim> &disc;
    const Assembler<dim>      &assembly;
    const PadEffects<dim>     &effects;
    const LoadPath<dim>       &load_path;
    const ConvergedState<dim> &state;
    const NewtonSolver         newton;
    dealii::TimerOutput       &timer;

    dealii::AffineConstraints<double> newton_constraints;
    dealii::SparseMatrix<double>      matrix;
    std::unique_ptr<DirectSolver>     direct_solver;
    /// Rate of the prescribed displacement, and the load term -C^T K g of
    /// the last assembled Jacobian (the predictor's right-hand side).
    dealii::Vector<double> g_rate, load;
    dealii::Vector<double> damping;
    /// The branches held while settle_branches() solves, or those frozen
    /// by freeze_branches(), else null.
    const HeldBranches *held = nullptr;
    HeldBranches        frozen;
    /// SPATULA_DEBUG set: every Newton solve is traced on stderr.
    const bool debug;
  };
} // namespace spatula

#endif
