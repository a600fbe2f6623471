// The driver's mesh adaptation (doc/model.md, "Adaptive refinement"): the
// mesh follows the peel front, and the converged state is carried over.

#include <deal.II/numerics/cell_data_transfer.h>
#include <deal.II/numerics/solution_transfer.h>

#include <spatula/peeling_problem.h>
#include <spatula/refinement.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <tuple>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  void PeelingProblem<dim>::setup_system()
  {
    nonlinear.setup();
    summary.n_dofs = std::max(summary.n_dofs, disc.dof_handler.n_dofs());
  }

  template <int dim>
  void PeelingProblem<dim>::execute_mesh_change(const std::vector<Vector<double> *> &carried,
                                                std::vector<double> *cell_data)
  {
    std::vector<Vector<double>> in;
    for (const auto *v : carried)
      in.push_back(*v);
    SolutionTransfer<dim> transfer(disc.dof_handler);
    if (!in.empty())
      transfer.prepare_for_coarsening_and_refinement(in);
    // Per-cell values go to the children, and a coarsened cell keeps the
    // largest of its children's.
    std::unique_ptr<CellDataTransfer<dim, dim, Vector<double>>> cells;
    if (cell_data)
      {
        cells = std::make_unique<CellDataTransfer<dim, dim, Vector<double>>>(
          disc.triangulation,
          &AdaptationStrategies::Refinement::preserve<dim, dim, double>,
          &AdaptationStrategies::Coarsening::max<dim, dim, double>);
        cells->prepare_for_coarsening_and_refinement();
      }
    nonlinear.release_matrix();
    disc.triangulation.execute_coarsening_and_refinement();
    disc.setup_dofs();
    if (cells)
      {
        const Vector<double> old(cell_data->begin(), cell_data->end());
        Vector<double>       out(disc.triangulation.n_active_cells());
        cells->unpack(old, out);
        cell_data->assign(out.begin(), out.end());
      }
    if (in.empty())
      return;
    std::vector<Vector<double>> out(in.size(), Vector<double>(disc.dof_handler.n_dofs()));
    transfer.interpolate(in, out);
    for (unsigned int k = 0; k < carried.size(); ++k)
      {
        disc.hanging_node_constraints.distribute(out[k]);
        *carried[k] = std::move(out[k]);
      }
  }

  template <int dim>
  bool PeelingProblem<dim>::follow_front(const Vector<double>                &at,
                                         const std::vector<Vector<double> *> &carried)
  {
    if (!refinement)
      return false;
    // The zone of the converged state too: a step that is then cut must
    // not have coarsened the front it goes back to.
    auto       zone = refinement->cohesive_zone(disc.pad.X, assembly.pad_positions(at));
    const auto here = refinement->cohesive_zone(disc.pad.X, assembly.pad_positions(state.u));
    zone.insert(zone.end(), here.begin(), here.end());
    std::sort(zone.begin(), zone.end());
    if (zone.empty())
      return false;
    // The estimate is made once, on the converged state; a solution only
    // carried to a finer mesh would not show its finer error.
    std::vector<double> bulk;
    if (prm.mesh.bulk_refinement_threshold > 0.)
      {
        TimerOutput::Scope t(timer, "error estimate");
        bulk = refinement->bulk_levels(disc.dof_handler, state.u);
      }
    if (!refinement->needs_change(disc.triangulation, zone, bulk) ||
        !refinement->flag(disc.triangulation, zone, bulk))
      return false;
    TimerOutput::Scope t(timer, "mesh changes");

    // The reactions are kept where the grip dofs stay (the cells at RS are
    // normally far from the front).
    std::map<std::tuple<double, double, unsigned int>, double> reaction;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      reaction[{disc.grip_dof_support[k][0], disc.grip_dof_support[k][dim - 1],
                disc.grip_dof_component[k]}] = state.grip_reaction[k];
    const std::vector<Point<dim>> X_old = disc.pad.X;
    const std::vector<Point<dim>> x_old = assembly.pad_positions(state.u);

    std::vector<Vector<double> *> all = {&state.u, &state.velocity};
    all.insert(all.end(), carried.begin(), carried.end());
    for (unsigned int round = 0; round < 2 * refinement->levels + 2; ++round)
      {
        std::vector<bool> refine, coarsen;
        disc.triangulation.save_refine_flags(refine);
        disc.triangulation.save_coarsen_flags(coarsen);
        std::vector<char> flags(refine.begin(), refine.end());
        flags.insert(flags.end(), coarsen.begin(), coarsen.end());
        mesh_changes.push_back(std::move(flags));
        execute_mesh_change(all, bulk.empty() ? nullptr : &bulk);
        ++summary.n_mesh_changes;
        if (!refinement->flag(disc.triangulation, zone, bulk))
          break;
      }
    for (const auto &cell : disc.triangulation.active_cell_iterators())
      {
        cell->clear_refine_flag();
        cell->clear_coarsen_flag();
      }
    setup_system();
    state.history =
      effects.carried(state.history, X_old, x_old, disc.pad.X, assembly.pad_positions(state.u));
    nonlinear.residual(state.u, state.residual_raw);
    // If the grip cells changed, all reactions come from the carried state,
    // not a mix of old and new nodes.
    std::vector<double> kept;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      {
        const auto it = reaction.find({disc.grip_dof_support[k][0],
                                       disc.grip_dof_support[k][dim - 1],
                                       disc.grip_dof_component[k]});
        if (it == reaction.end())
          break;
        kept.push_back(it->second);
      }
    if (kept.size() != disc.grip_dofs.size())
      {
        kept.clear();
        for (const auto i : disc.grip_dofs)
          kept.push_back(state.residual_raw(i));
      }
    state.grip_reaction = std::move(kept);
    state.energy.remeshed(balance.stored_energy(state.u),
                          balance.adhesion_energy(assembly.pad_positions(state.u)));
    recent.clear();
    if (prm.output.verbose)
      std::cout << "      mesh follows the front at x = " << zone.front() << " to "
                << zone.back() << " nm: " << disc.triangulation.n_active_cells()
                << " cells, " << disc.dof_handler.n_dofs() << " dofs" << std::endl;
    return true;
  }

  template <int dim>
  void PeelingProblem<dim>::settle()
  {
    if (!unsettled)
      return;
    unsettled = false;
    if (solve_again())
      // The states of the old mesh are gone; path following starts at the
      // latest from here.
      remember_for_path_following();
    else if (prm.output.verbose)
      std::cout << "      note: the last converged state does not converge again on the "
                   "new mesh; the step goes on from it"
                << std::endl;
  }

  template <int dim>
  bool PeelingProblem<dim>::solve_again()
  {
    const Attempt a = nonlinear.solve_from(state.u, state.level, 0., nullptr, 0, true);
    summary.n_newton_iterations += a.newton.iterations;
    last_solve_again = a.newton.iterations;
    if (!a.newton.converged)
      return false;
    const EnergyLedger before = state.energy;
    balance.advance(state, a.u, state.level, balance.judge(a.u), false);
    state.energy.settled_since(before);
    return true;
  }

  template void PeelingProblem<2>::setup_system();
  template void PeelingProblem<2>::execute_mesh_change(const std::vector<Vector<double> *> &,
                                                       std::vector<double> *);
  template bool PeelingProblem<2>::follow_front(const Vector<double> &,
                                                const std::vector<Vector<double> *> &);
  template void PeelingProblem<2>::settle();
  template bool PeelingProblem<2>::solve_again();
} // namespace spatula
