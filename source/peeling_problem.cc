#include <spatula/checkpoint.h>
#include <spatula/continuation.h>
#include <spatula/interrupt.h>
#include <spatula/output.h>
#include <spatula/path_following.h>
#include <spatula/peeling_problem.h>
#include <spatula/refinement.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    /// The unloaded strip: at rest, the histories as the effects start them.
    template <int dim>
    ConvergedState<dim> initial_state(const Discretisation<dim> &disc,
                                      const PadEffects<dim>     &effects)
    {
      ConvergedState<dim> s;
      s.u.reinit(disc.dof_handler.n_dofs());
      s.velocity.reinit(disc.dof_handler.n_dofs());
      s.grip_reaction.assign(disc.grip_dofs.size(), 0.);
      s.history = effects.initial_history(disc.pad.X);
      return s;
    }
  } // namespace

  template <int dim>
  PeelingProblem<dim>::PeelingProblem(const AllParameters &parameters)
    : prm(parameters)
    , adhesion_law(prm.adhesion.hamaker, prm.adhesion.d0)
    , timer(std::cout, TimerOutput::never, TimerOutput::wall_times)
    , disc(prm, adhesion_law.equilibrium_gap())
    , material(prm.material.youngs_modulus, prm.material.poisson_ratio)
    , effects(make_pad_effects<dim>(prm, adhesion_law))
    , assembly(disc, material, effects)
    , load_path(prm, adhesion_law.equilibrium_gap())
    , state(initial_state(disc, effects))
    , nonlinear(prm, disc, assembly, effects, load_path, state, timer)
    , balance(prm, disc, assembly, effects, state, timer)
    , observer(prm, disc, assembly, effects)
    , Pi_a0(balance.initial_adhesion_energy())
    , debug(std::getenv("SPATULA_DEBUG") != nullptr)
  {
    if (prm.mesh.adaptive_refinement)
      refinement = std::make_unique<FrontRefinement<dim>>(prm.mesh, adhesion_law);
    summary.n_dofs = disc.dof_handler.n_dofs();
    nonlinear.residual(state.u, state.residual_raw);
    state.energy.Pi_a   = Pi_a0;
    state.energy.stored = balance.stored_energy(state.u);
    records.push_back(observer.observe(state));
  }

  template <int dim>
  PeelingProblem<dim>::~PeelingProblem() = default;

  template <int dim>
  StepRecord PeelingProblem<dim>::observe() const
  {
    Vector<double> R;
    nonlinear.residual(state.u, R);
    return observer.observe(state, R);
  }

  template <int dim>
  RunSummary PeelingProblem<dim>::run(const bool resume)
  {
    LoadStepper::State at = start(resume);
    for (bool resuming = resume; at.stage < load_path.stages().size(); ++at.stage)
      {
        if (!run_stage(at, resuming))
          break;
        resuming = false;
      }
    return finish();
  }

  template <int dim>
  LoadStepper::State PeelingProblem<dim>::start(const bool resume)
  {
    run_start = std::chrono::steady_clock::now();
    std::filesystem::create_directories(prm.output.directory);
    vtu_writer = std::make_unique<VtuWriter>(prm.output.directory);
    LoadStepper::State at;
    // Read before history.csv is started anew.
    if (resume)
      {
        Checkpoint c = Checkpoint::read(prm.output.directory + "/checkpoint.bin");
        transfer(c, at);
      }
    history_writer = std::make_unique<HistoryWriter>(prm.output.directory + "/history.csv");
    summary.Pi_a0  = Pi_a0;
    if (resume)
      {
        // The rows the stopped run wrote after its checkpoint are dropped.
        for (const auto &r : records)
          history_writer->write(r);
        if (prm.output.verbose)
          std::cout << "resumed from " << prm.output.directory << "/checkpoint.bin after step "
                    << records.size() - 1 << std::endl;
      }
    else
      {
        history_writer->write(records.front());
        state.level.stage = load_path.stages().front();
        nonlinear.factorize_tangent(state.u, state.level);
        initial_eigenvalue         = nonlinear.smallest_eigenvalue();
        summary.initial_eigenvalue = initial_eigenvalue;
      }
    last_checkpoint = records.size() - 1;
    return at;
  }

  template <int dim>
  bool PeelingProblem<dim>::run_stage(LoadStepper::State &at, const bool resuming)
  {
    const auto stage    = load_path.stages()[at.stage];
    const bool rotating = stage == LoadPath<dim>::Stage::rotate;
    // A resumed stage keeps the predictor of the step it stopped after.
    if (!resuming)
      {
        state.level.stage = stage;
        nonlinear.factorize_tangent(state.u, state.level);
        nonlinear.tangent_velocity(state.velocity);
      }
    LoadStepper stepper(prm.step_control,
                        rotating,
                        prm.step_control.jump_energy * std::abs(Pi_a0),
                        at.stage);
    if (resuming)
      stepper.resume(at);
    recent.clear();
    if (prm.path_following.enabled && !rotating)
      recent.push_back(state);

    const double end_of_stage = load_path.end_of(stage);
    while (state.level.parameter() < end_of_stage * (1. - 1e-14))
      {
        if (stop_or_checkpoint(stepper))
          return false;
        const double ds      = stepper.size(end_of_stage - state.level.parameter());
        const Level  next    = load_path.advanced(state.level, ds);
        const Attempt attempt = solve_step(next, ds, stepper.last_resort());
        Candidate     candidate;
        if (attempt.newton.converged)
          candidate = balance.judge(attempt.u);
        const double Pi_a_change = candidate.Pi_a - state.energy.Pi_a;

        switch (stepper.classify(attempt.newton.converged, candidate.released,
                                 candidate.detached, Pi_a_change, ds, records.back().alpha))
          {
            case LoadStepper::Verdict::accept:
              accept(attempt, candidate, next, ds, stepper.cuts(), false);
              stepper.accepted(attempt.newton.iterations, Pi_a_change, ds);
              remember_for_path_following();
              break;
            case LoadStepper::Verdict::cut:
              ++summary.n_step_cuts;
              summary.n_failed_iterations += attempt.newton.iterations;
              break;
            case LoadStepper::Verdict::instability:
              ++summary.n_step_cuts;
              summary.n_failed_iterations += attempt.newton.iterations;
              if (!pass_instability(stepper, attempt, candidate, next, ds))
                return false;
              break;
          }
      }
    return true;
  }

  template <int dim>
  bool PeelingProblem<dim>::stop_or_checkpoint(const LoadStepper &stepper)
  {
    const unsigned int interval = prm.output.checkpoint_interval;
    if (interrupt::requested)
      {
        summary.status  = "interrupted";
        summary.message = std::string("stopped by signal ") +
                          std::to_string(interrupt::requested) + " after step " +
                          std::to_string(records.size() - 1);
        if (interval > 0)
          write_checkpoint(stepper.state());
        return true;
      }
    if (interval > 0 && records.size() - 1 >= last_checkpoint + interval)
      {
        write_checkpoint(stepper.state());
        last_checkpoint = records.size() - 1;
      }
    return false;
  }

  template <int dim>
  typename PeelingProblem<dim>::Attempt
  PeelingProblem<dim>::solve_step(const Level &next, const double ds, const bool last_resort)
  {
    Attempt attempt =
      nonlinear.solve_from(nonlinear.predict(next, ds), next, 0., nullptr, 0, last_resort);
    if (!attempt.newton.converged || !refinement ||
        ++steps_since_check < prm.mesh.refinement_interval)
      return attempt;
    steps_since_check = 0;
    if (!follow_front(attempt.u, {&attempt.u}))
      return attempt;
    // On the mesh that follows the front the same step is solved again.
    if (solve_again())
      // The states of the old mesh are gone; path following starts at the
      // latest from here.
      remember_for_path_following();
    else if (prm.output.verbose)
      std::cout << "      note: the last converged state does not converge again on the "
                   "new mesh; the step goes on from it"
                << std::endl;
    const unsigned int before = attempt.newton.iterations;
    attempt = nonlinear.solve_from(attempt.u, next, 0., nullptr, 0, last_resort);
    attempt.newton.iterations += before;
    return attempt;
  }

  template <int dim>
  void PeelingProblem<dim>::remember_for_path_following()
  {
    if (!prm.path_following.enabled || state.level.stage == LoadPath<dim>::Stage::rotate)
      return;
    recent.push_back(state);
    while (recent.size() > 1 &&
           recent[1].level.ubar <= state.level.ubar - prm.path_following.start_before_d)
      recent.pop_front();
  }

  template <int dim>
  bool PeelingProblem<dim>::pass_instability(LoadStepper &stepper,
                                             Attempt      attempt,
                                             Candidate    candidate,
                                             const Level &next,
                                             const double ds)
  {
    Jump jump;
    jump.ubar     = state.level.ubar;
    jump.theta_sh = state.level.theta;
    nonlinear.factorize_tangent(state.u, state.level);
    jump.eigenvalue_ratio = nonlinear.smallest_eigenvalue(&unstable_mode) / initial_eigenvalue;
    if (debug)
      std::cerr << "  instability after " << state.level.parameter() << ", eigenvalue ratio "
                << jump.eigenvalue_ratio << std::endl;
    if (stepper.bracket_limit_point(attempt.newton.converged, jump.limit_point()))
      return true;

    const ConvergedState<dim> before         = state;
    const StepRecord          at_instability = records.back();
    // Continuation runs at a load a jump step past the instability (d itself
    // is bracketed by the failed steps): the larger overshoot drives the
    // strip away from the limit point faster.
    Level target = next;
    if (!attempt.newton.converged)
      {
        const double remaining = load_path.end_of(state.level.stage) - state.level.parameter();
        target = load_path.advanced(state.level,
                                    std::min(std::max(ds, stepper.jump_size()), remaining));
        PseudoTransientContinuation<dim> continuation(prm, nonlinear, balance, state);
        Attempt                          passed;
        if (!prm.continuation.enabled ||
            !continuation.pass(target, unstable_mode, jump, passed, candidate,
                               summary.n_continuation_iterations))
          {
            state = before;
            if (interrupt::requested)
              {
                // Stopped in the continuation: the run ends before this
                // step, which a resumed run takes again.
                stepper.undo_failure();
                --summary.n_step_cuts;
                return true;
              }
            summary.status  = "failed";
            summary.message = std::string("Newton failed at the smallest step at ") +
                              (state.level.stage == LoadPath<dim>::Stage::rotate ? "theta_sh = " :
                                                                                  "ubar = ") +
                              std::to_string(state.level.parameter()) +
                              (prm.continuation.enabled ?
                                 " and continuation could not pass it" :
                                 " and Continuation/Enabled = false") +
                              "; " + diagnose(attempt, ds);
            return false;
          }
        attempt = std::move(passed);
      }
    // The snap-off: go back and bracket d with the smallest steps.
    if (candidate.detached && stepper.bracket_snap_off())
      {
        state = before;
        return true;
      }
    // Once traced, the tangent Newton left factorised is gone.
    if (candidate.detached && prm.path_following.enabled && trace_branch(before.level.ubar))
      attempt.newton.jacobian_setups = 0;
    // The last attached state goes to ParaView too, before it is left.
    const unsigned int vtu = prm.output.vtu_interval;
    if (candidate.detached && vtu > 0 && at_instability.step % vtu != 0)
      write_vtu(at_instability, before);
    accept(attempt, candidate, target, target.parameter() - before.level.parameter(),
           stepper.cuts(), true);
    if (candidate.detached && vtu > 0 && records.back().step % vtu != 0)
      write_vtu(records.back(), state);

    jump.detached        = candidate.detached;
    jump.energy_released = attempt.newton.converged && jump.pseudo_steps == 0 ?
                             candidate.released :
                             state.energy.W_visc - before.energy.W_visc;
    jump.adhesion_energy_change = records.back().Pi_a - at_instability.Pi_a;
    summary.jumps.push_back(jump);
    if (prm.output.verbose)
      print_jump(jump);
    if (jump.detached)
      {
        summary.events.snapped_off(at_instability, records.back(), jump.eigenvalue_ratio,
                                   stepper.alpha_star_change(ds, at_instability.alpha));
        return false;
      }
    stepper.restart();
    return true;
  }

  template <int dim>
  bool PeelingProblem<dim>::trace_branch(const double ubar_d)
  {
    if (state.level.stage == LoadPath<dim>::Stage::rotate || recent.empty())
      {
        std::cout << "note: Path following traces a snap-off in the pull only\n";
        return false;
      }
    const ConvergedState<dim> passed = state;
    HistoryWriter             out(prm.output.directory + "/branch.csv");
    ArcLengthTracer<dim>(prm, nonlinear, balance, observer, state).trace(recent.front(), ubar_d, out);
    state = passed;
    return true;
  }

  template <int dim>
  void PeelingProblem<dim>::accept(const Attempt     &attempt,
                                   const Candidate   &c,
                                   const Level       &next,
                                   const double       ds,
                                   const unsigned int cuts,
                                   const bool         jump)
  {
    // The predictor of the next step uses the tangent Newton converged
    // with, before the history moves on.
    if (attempt.newton.jacobian_setups == 0)
      nonlinear.factorize_tangent(attempt.u, next);
    nonlinear.tangent_velocity(state.velocity);
    balance.advance(state, attempt.u, next, c, jump);

    TimerOutput::Scope t(timer, "observables and output");
    StepRecord         r = observer.observe(state);
    r.step               = records.size();
    r.newton_iterations  = attempt.newton.iterations;
    r.step_cuts          = cuts;
    r.step_size          = ds;
    r.jump               = jump;
    records.push_back(r);
    summary.events.observe(records, Pi_a0);
    summary.n_newton_iterations += attempt.newton.iterations;
    history_writer->write(r);
    if (prm.output.verbose)
      print_step(r, state.level.stage == LoadPath<dim>::Stage::rotate);
    if (prm.output.vtu_interval > 0 && r.step % prm.output.vtu_interval == 0)
      write_vtu(r, state);
  }

  template <int dim>
  void PeelingProblem<dim>::write_vtu(const StepRecord &r, const ConvergedState<dim> &s) const
  {
    TimerOutput::Scope t(timer, "observables and output");
    vtu_writer->write(r.step, r.ubar, disc, material, s.u, observer.pad_field(s));
  }

  template <int dim>
  std::string PeelingProblem<dim>::diagnose(const Attempt &a, const double ds) const
  {
    std::ostringstream why;
    why << std::setprecision(3) << "last step " << ds << ", residual max-norm per iteration";
    for (const double r : a.newton.residual_history)
      why << ' ' << r;
    Vector<double> R;
    if (!nonlinear.constrained_residual(a.u, R))
      return why.str() + "; the residual cannot be evaluated there (inverted cells)";
    unsigned int largest = 0;
    for (unsigned int i = 0; i < R.size(); ++i)
      if (std::abs(R(i)) > std::abs(R(largest)))
        largest = i;
    const auto [X, component] = disc.locate(largest);
    why << "; largest residual " << R(largest) << " at (" << X[0] << ", " << X[1]
        << ") nm (reference), component " << "xyz"[component];
    return why.str();
  }

  template <int dim>
  RunSummary PeelingProblem<dim>::finish()
  {
    auto &events = summary.events;
    if (summary.status.empty())
      summary.status = events.d ? "detached" : "max_displacement_reached";
    if (events.d && !events.e)
      events.e = records.back();
    summary.wall_time =
      earlier_wall_time +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    if (summary.status != "interrupted")
      std::filesystem::remove(prm.output.directory + "/checkpoint.bin");

    summary.records = records;
    summary.n_steps = records.size() - 1;
    double W_max = 0., error = 0.;
    for (const auto &r : records)
      {
        summary.F_res_max = std::max(summary.F_res_max, r.F_res);
        summary.F_T_max   = std::max(summary.F_T_max, std::abs(r.F_T));
        summary.F_N_max   = std::max(summary.F_N_max, std::abs(r.F_N));
        W_max             = std::max(W_max, std::abs(r.W_ext));
        error = std::max(error, std::abs(r.energy_balance_residual(records.front())));
      }
    summary.energy_balance_error = W_max > 0 ? error / W_max : 0.;
    const auto calls = timer.get_summary_data(TimerOutput::n_calls);
    summary.timings.clear();
    for (const auto &[section, seconds] : timer.get_summary_data(TimerOutput::total_wall_time))
      summary.timings.push_back({section, seconds, static_cast<unsigned int>(calls.at(section))});
    write_summary(prm.output.directory + "/summary.json", summary, prm.json);
    if (prm.output.verbose)
      print_summary(summary, prm.output.timings, prm.output.directory);
    return summary;
  }

  template class PeelingProblem<2>;
} // namespace spatula
