// The driver's checkpoints: one list of what a resumed run needs, which
// both writes and reads it.

#include <deal.II/base/multithread_info.h>

#include <spatula/checkpoint.h>
#include <spatula/output.h>
#include <spatula/peeling_problem.h>

#include <chrono>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  void PeelingProblem<dim>::transfer(Checkpoint &c, LoadStepper::State &s)
  {
    // What the checkpoint was written for, checked before anything is read.
    std::string scene = prm.json;
    c.transfer(scene);
    if (c.loading())
      require_same_scene(scene, prm.json);
    // The assembly's sums depend on how many threads share the cells.
    unsigned int threads = MultithreadInfo::n_threads();
    c.transfer(threads);
    if (c.loading() && threads != MultithreadInfo::n_threads())
      throw InputError("--resume: the checkpoint was written with --threads " +
                       std::to_string(threads) + ", this run has " +
                       std::to_string(MultithreadInfo::n_threads()) +
                       "; allowed: the thread count of the checkpointed run, so that the "
                       "history goes on as it would have");
    if (refinement)
      {
        c.transfer(mesh_changes);
        if (c.loading())
          {
            // The same rounds of refinement give the same cells and dofs.
            for (const auto &flags : mesh_changes)
              {
                // Refine flags come first, dim per active cell.
                const std::size_t n = dim * disc.triangulation.n_active_cells();
                disc.triangulation.load_refine_flags(
                  std::vector<bool>(flags.begin(), flags.begin() + n));
                disc.triangulation.load_coarsen_flags(
                  std::vector<bool>(flags.begin() + n, flags.end()));
                execute_mesh_change({});
              }
            setup_system();
          }
        c.transfer(steps_since_check);
        c.transfer(summary.n_mesh_changes);
        c.transfer(summary.n_dofs);
      }
    unsigned int n_dofs = disc.dof_handler.n_dofs();
    c.transfer(n_dofs);
    if (c.loading() && n_dofs != disc.dof_handler.n_dofs())
      throw InputError("--resume: the checkpoint has " + std::to_string(n_dofs) +
                       " dofs, the scene " + std::to_string(disc.dof_handler.n_dofs()));
    // KLU reuses the pivots of its last full factorisation through the
    // load steps: the resumed run factorises the same matrix to pivot as
    // the run that went on.
    const auto          in_hand = nonlinear.pivoted_values();
    std::vector<double> pivoted = in_hand ? *in_hand : std::vector<double>();
    c.transfer(pivoted);
    if (c.loading() && !pivoted.empty())
      {
        if (pivoted.size() != disc.sparsity_pattern.n_nonzero_elements())
          throw InputError("--resume: the checkpoint's pivots are for " +
                           std::to_string(pivoted.size()) + " matrix entries, the mesh has " +
                           std::to_string(disc.sparsity_pattern.n_nonzero_elements()));
        nonlinear.restore_pivots(pivoted);
      }

    s.transfer(c);
    state.transfer(c, effects);
    c.transfer(initial_eigenvalue);
    c.transfer(records);

    c.transfer(summary.events);
    c.transfer(summary.jumps);
    c.transfer(summary.n_newton_iterations);
    c.transfer(summary.n_step_cuts);
    c.transfer(summary.n_failed_iterations);
    c.transfer(summary.n_continuation_iterations);
    c.transfer(summary.initial_eigenvalue);
    c.transfer(summary.wall_time);
    if (c.loading())
      earlier_wall_time = summary.wall_time;
    c.transfer(vtu_writer->listed());
  }

  template <int dim>
  void PeelingProblem<dim>::write_checkpoint(LoadStepper::State s)
  {
    TimerOutput::Scope t(timer, "observables and output");
    summary.wall_time =
      earlier_wall_time +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    Checkpoint c;
    transfer(c, s);
    c.write(prm.output.directory + "/checkpoint.bin");
  }

  template void PeelingProblem<2>::transfer(Checkpoint &, LoadStepper::State &);
  template void PeelingProblem<2>::write_checkpoint(LoadStepper::State);
} // namespace spatula
