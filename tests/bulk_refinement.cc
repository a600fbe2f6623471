// The bulk error estimate of adaptive refinement (Mesh/Bulk refinement
// threshold, doc/model.md "Adaptive refinement"), with theta = 40, where it
// refines the upper two of the three cells at the grip: away from the front it
// refines where the Kelly estimate is largest and leaves the rest, never
// beyond the level limit; the force, read from the grip reactions, survives
// the refinement of the cells at the grip; a check at the state solved again
// on the new mesh changes nothing more; left out (theta = 0), it refines
// nothing away from the front.

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/numerics/error_estimator.h>

#include <spatula/refinement.h>

#include "coarse_run.h"

#include <algorithm>
#include <set>
#include <cmath>

namespace
{
  using namespace spatula;

  std::vector<std::string> scene_with(const std::string &theta)
  {
    return {"Mesh/Cells along length=60",       "Mesh/Cells through height=3",
            "Mesh/Adaptive refinement=true",    "Mesh/Refinement levels=2",
            "Mesh/Refinement interval=100000",  "Loading/Maximum displacement=10",
            "Mesh/Bulk refinement threshold=" + theta};
  }

  struct Change
  {
    bool                changed = false;
    /// The cells out of the front's reach, with their Kelly estimate before
    /// the change and whether it refined them.
    std::vector<float>  eta;
    std::vector<bool>   refined;
    unsigned int        max_level = 0;
  };

  /// The mesh change at rest at the end of the run, with what it did away
  /// from the front.
  Change change_at_rest(PeelingProblem<2> &problem, const AllParameters &prm)
  {
    const auto &disc = problem.discretisation();
    const FrontRefinement<2> front(prm.mesh, AdhesionLaw(prm.adhesion.hamaker, prm.adhesion.d0));
    const auto zone =
      front.cohesive_zone(disc.pad.X, problem.assembler().pad_positions(problem.solution()));
    dealii::Vector<float> eta(disc.triangulation.n_active_cells());
    dealii::KellyErrorEstimator<2>::estimate(disc.dof_handler,
                                             dealii::QGauss<1>(disc.fe.degree + 1),
                                             {},
                                             problem.solution(),
                                             eta);
    // Beyond the reach of the front's bands and lead (each 4 nm), with a
    // cell width to spare.
    const double reach = 2 * 4. + 2. + 200. / 60;
    Change c;
    std::vector<std::pair<dealii::CellId, float>> far;
    for (const auto &cell : disc.triangulation.active_cell_iterators())
      {
        const double x = cell->center()[0];
        if (x < zone.front() - reach || x > zone.back() + reach)
          far.emplace_back(cell->id(), eta[cell->active_cell_index()]);
      }
    c.changed = problem.follow_front(problem.solution());
    for (const auto &[id, e] : far)
      {
        c.eta.push_back(e);
        c.refined.push_back(disc.triangulation.create_cell_iterator(id)->has_children());
      }
    for (const auto &cell : disc.triangulation.active_cell_iterators())
      c.max_level = std::max<unsigned int>(c.max_level, cell->level());
    return c;
  }
} // namespace

int main()
{
  {
    const AllParameters prm = testing::scene("output-bulk", scene_with("40"));
    PeelingProblem<2>   problem(prm);
    const RunSummary    run    = problem.run();
    const StepRecord    before = problem.observe();
    const Change        c      = change_at_rest(problem, prm);

    const auto worst     = std::max_element(c.eta.begin(), c.eta.end()) - c.eta.begin();
    const auto n_refined = std::count(c.refined.begin(), c.refined.end(), true);
    float      lowest_in = std::numeric_limits<float>::max();
    for (unsigned int k = 0; k < c.eta.size(); ++k)
      if (c.refined[k])
        lowest_in = std::min(lowest_in, c.eta[k]);
    unsigned int passed_over = 0;
    for (unsigned int k = 0; k < c.eta.size(); ++k)
      passed_over += !c.refined[k] && c.eta[k] > lowest_in;
    testing::check(run.status == "max_displacement_reached" && c.changed && c.refined[worst] &&
                     n_refined > 0 && n_refined < static_cast<long>(c.eta.size()) &&
                     passed_over == 0 && c.max_level <= 2,
                   "away from the front the cells with the largest Kelly estimates are "
                   "refined, no cell with a larger estimate than a refined one is left out, "
                   "not all are refined, and none is finer than 2 levels",
                   testing::values(run.status, c.changed, n_refined, c.eta.size(), passed_over,
                                   c.max_level));

    // The force check below only means something if a hanging node hangs
    // on a grip dof.
    const auto &disc = problem.discretisation();
    const std::set<dealii::types::global_dof_index> grip(disc.grip_dofs.begin(),
                                                          disc.grip_dofs.end());
    unsigned int hanging_on_grip = 0;
    for (const auto &line : disc.hanging_node_constraints.get_lines())
      for (const auto &[master, weight] : line.entries)
        hanging_on_grip += grip.count(master) > 0 && weight != 0.;
    const bool       again = problem.solve_again();
    const StepRecord after = problem.observe();
    testing::check(hanging_on_grip > 0 && again &&
                     std::abs(after.F_res - before.F_res) < 5e-3 * before.F_res &&
                     std::abs(after.alpha - before.alpha) < 0.1,
                   "solved again on the new mesh, with hanging nodes on grip dofs, the force "
                   "from the grip reactions is the same to 0.5 % and its angle to 0.1 degrees",
                   testing::values(hanging_on_grip, again, before.F_res, after.F_res,
                                   before.alpha, after.alpha));

    // Estimated afresh on the re-solved state, the mesh must not change back.
    const unsigned n_dofs = disc.dof_handler.n_dofs();
    testing::check(!problem.follow_front(problem.solution()) &&
                     disc.dof_handler.n_dofs() == n_dofs,
                   "a check at the state solved again on the new mesh leaves the mesh as it is",
                   testing::values(n_dofs, disc.dof_handler.n_dofs()));
  }
  {
    const AllParameters prm = testing::scene("output-front-only", scene_with("0"));
    PeelingProblem<2>   problem(prm);
    problem.run();
    const Change c = change_at_rest(problem, prm);
    testing::check(c.changed && std::count(c.refined.begin(), c.refined.end(), true) == 0,
                   "with theta = 0 the change refines nothing away from the front",
                   testing::values(c.changed, c.refined.size()));
  }
}
