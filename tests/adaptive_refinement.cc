// Adaptive refinement at the peel front (doc/model.md, "Adaptive
// refinement"): a mesh change without a load change keeps the state
// converged and the friction anchors where they were, and an adaptive run
// finds the alpha* of the uniformly fine mesh it refines to.

#include "coarse_run.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
  std::vector<double> x_of(const std::vector<dealii::Point<2>> &points)
  {
    std::vector<double> x;
    for (const auto &p : points)
      x.push_back(p[0]);
    return x;
  }

  /// Reference and current x of the pad points of the converged state.
  std::pair<std::vector<double>, std::vector<double>> pad_x(const spatula::PeelingProblem<2> &p)
  {
    return {x_of(p.discretisation().pad.X), x_of(p.assembler().pad_positions(p.solution()))};
  }
} // namespace

int main()
{
  using namespace spatula;
  {
    // The mesh is never checked during the run, so it changes only at rest.
    PeelingProblem<2> problem(testing::scene(
      "output-at-rest",
      {"Mesh/Cells along length=60", "Mesh/Cells through height=3",
       "Mesh/Adaptive refinement=true", "Mesh/Refinement levels=2",
       "Mesh/Refinement interval=100000", "Loading/Maximum displacement=10"}));
    const RunSummary run     = problem.run();
    const StepRecord before  = problem.observe();
    const auto [X_old, x_old] = pad_x(problem);
    const auto       history = *testing::friction_history(problem);
    const unsigned   n_old   = problem.discretisation().dof_handler.n_dofs();
    const bool       changed = problem.follow_front(problem.solution());
    const auto [X_new, x_new] = pad_x(problem);
    const auto       carried = *testing::friction_history(problem);
    const unsigned   n_new   = problem.discretisation().dof_handler.n_dofs();

    testing::check(run.status == "max_displacement_reached" && changed && n_new > n_old,
                   "at 10 nm the mesh changes to follow the front",
                   testing::values(run.status, n_old, n_new));

    // Sticking points keep their friction spring: where an old point was,
    // its anchor; in between, the gap xi - xi0 on the line through their
    // neighbours'.
    std::map<double, unsigned int> old_at;
    for (unsigned int q = 0; q < X_old.size(); ++q)
      old_at[X_old[q]] = q;
    unsigned int same = 0, between = 0;
    double       worst = 0.;
    for (unsigned int q = 0; q < X_new.size(); ++q)
      {
        const auto hi = old_at.lower_bound(X_new[q]);
        if (hi == old_at.end() || hi == old_at.begin())
          continue;
        const auto lo = std::prev(hi);
        const auto a = lo->second, b = hi->second;
        if (hi->first == X_new[q] && history.state[b] == ContactState::stick)
          {
            worst = std::max({worst, std::abs(carried.anchor[q] - history.anchor[b]),
                              std::abs(x_new[q] - x_old[b])});
            ++same;
          }
        else if (hi->first != X_new[q] && history.state[a] == ContactState::stick &&
                 history.state[b] == ContactState::stick)
          {
            const double t = (X_new[q] - X_old[a]) / (X_old[b] - X_old[a]);
            const double g = (1 - t) * (x_old[a] - history.anchor[a]) +
                             t * (x_old[b] - history.anchor[b]);
            worst = std::max(worst, std::abs((x_new[q] - carried.anchor[q]) - g));
            ++between;
          }
      }
    testing::check(same >= 10 && between >= 10 && worst < 1e-12,
                   "sticking points keep their anchors (>= 10 at old points, >= 10 between, "
                   "to 1e-12 nm)",
                   testing::values(same, between, worst));

    const bool       again = problem.solve_again();
    const StepRecord after = problem.observe();
    testing::check(again && problem.last_solve_again <= 10,
                   "the state carried to the new mesh converges again in <= 10 Newton "
                   "iterations", testing::values(again, problem.last_solve_again));
    testing::check(std::abs(after.F_res - before.F_res) < 5e-3 * before.F_res &&
                     std::abs(after.alpha - before.alpha) < 0.1,
                   "the force is the same to 0.5 % and its angle to 0.1 degrees",
                   testing::values(before.F_res, after.F_res, before.alpha, after.alpha));
    const double balance_before = before.energy_balance_residual(run.records.front());
    const double balance_after  = after.energy_balance_residual(run.records.front());
    testing::check(std::abs(balance_after - balance_before) < 1e-4 * after.W_ext &&
                     after.W_ext == before.W_ext && after.W_mesh != 0.,
                   "the change leaves the energy balance as it was to 1e-4 of W_ext "
                   "(its energy booked as W_mesh)",
                   testing::values(balance_before, balance_after, after.W_mesh, after.W_ext));
  }

  // The coarse mesh alone is 0.032 degrees off (doc/accuracy-cost.md): the
  // agreement asked for is 0.01 degrees, tighter than issue 5's 0.05.
  const auto fine     = testing::coarse_run("uniform", {"Mesh/Cells along length=120",
                                                        "Mesh/Cells through height=6"});
  const auto adaptive = testing::coarse_run("adaptive", {"Mesh/Adaptive refinement=true",
                                                         "Mesh/Refinement levels=1"});
  testing::check(fine.status == "detached" && adaptive.status == "detached" &&
                   adaptive.n_mesh_changes > 0,
                   "both runs detach, the adaptive one after mesh changes",
                   testing::values(fine.status, adaptive.status, adaptive.n_mesh_changes));
  testing::check(std::abs(fine.events.alpha_star - adaptive.events.alpha_star) < 0.01,
                 "60 x 3 refined once at the front gives the alpha* of 120 x 6 to 0.01 degrees",
                 testing::values(fine.events.alpha_star, adaptive.events.alpha_star));
  testing::check(adaptive.n_dofs < fine.n_dofs && adaptive.energy_balance_error < 1e-3,
                 "with fewer dofs, and the energy balance to 1e-3 of W_ext",
                 testing::values(adaptive.n_dofs, fine.n_dofs, adaptive.energy_balance_error));
}
