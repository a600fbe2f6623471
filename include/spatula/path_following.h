#ifndef spatula_path_following_h
#define spatula_path_following_h

#include <spatula/converged_state.h>
#include <spatula/energy_balance.h>
#include <spatula/nonlinear_problem.h>
#include <spatula/observer.h>
#include <spatula/output.h>
#include <spatula/parameters.h>

namespace spatula
{
  /**
   * Arc-length path following through the snap-off (model.md, "Path
   * following"): the pull becomes a second unknown and each step moves the
   * state a fixed l2 distance from the last one, so that the equilibrium
   * branch can be followed past d, where displacement control jumps.
   */
  template <int dim>
  class ArcLengthTracer
  {
  public:
    ArcLengthTracer(const AllParameters      &prm,
                    NonlinearProblem<dim>    &system,
                    const EnergyBalance<dim> &balance,
                    const Observer<dim>      &observer,
                    ConvergedState<dim>      &state);

    /// Trace from the state `from` through the snap-off at ubar_d until the
    /// strip is detached, every state into `out`; the state is left where
    /// the branch ends, for the caller to put back.
    void trace(const ConvergedState<dim> &from, const double ubar_d, HistoryWriter &out);

  private:
    using Level = typename LoadPath<dim>::Level;

    /// Newton on the bordered system at arc length ds from the state; v and
    /// its load level `at` are the start and, converged, the solution.
    bool arc_newton(dealii::Vector<double> &v, Level &at, const double ds, unsigned int &it);

    /// One arc step of length ds from the state: predictor along the
    /// tangent, Newton, the active-set fallback; true if it converged to a
    /// point ahead of the state, with Newton's departure from the predictor
    /// (relative to the predictor's move).
    bool arc_step(const double            ds,
                  dealii::Vector<double> &v,
                  Level                  &at,
                  unsigned int           &it,
                  double                 &departure);

    const AllParameters      &prm;
    NonlinearProblem<dim>    &system;
    const EnergyBalance<dim> &balance;
    const Observer<dim>      &observer;
    ConvergedState<dim>      &state;
    /// Path following/Friction along the branch = frozen, in a scene with
    /// friction: the branches of the start are held throughout.
    bool frozen = false;
    /// The last arc step's move and change of the pull, which orient the
    /// next predictor when frozen.
    dealii::Vector<double> last_move;
    double                 last_pull = 0.;
  };
} // namespace spatula

#endif
