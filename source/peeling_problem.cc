#include <deal.II/base/multithread_info.h>

#include <spatula/checkpoint.h>
#include <spatula/continuation.h>
#include <spatula/file_output.h>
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
    summary.n_dofs       = disc.dof_handler.n_dofs();
    summary.command_line = prm.command_line;
    nonlinear.residual(state.u, state.residual_raw);
    state.energy.Pi_a   = Pi_a0;
    state.energy.stored = balance.stored_energy(state.u);
    records.push_back(observer.observe(state));
    // Values in range can still combine to nothing a double holds.
    if (!std::isfinite(Pi_a0) || !std::isfinite(state.energy.stored) ||
        !std::isfinite(state.residual_raw.linfty_norm()))
      throw InputError("the scene's initial state is not finite (Pi_a0 = " +
                       std::to_string(Pi_a0) + " aJ): 'Adhesion/Hamaker constant' = " +
                       std::to_string(prm.adhesion.hamaker) + " and 'Adhesion/d0' = " +
                       std::to_string(prm.adhesion.d0) +
                       " lie outside what a double represents; allowed: values that give a "
                       "finite adhesion energy (the reference: 0.1 aJ and 0.4 nm)");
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
    try
      {
        LoadStepper::State at = start(resume);
        for (bool resuming = resume; at.stage < load_path.stages().size(); ++at.stage)
          {
            if (!run_stage(at, resuming))
              break;
            resuming = false;
          }
        write_event_vtu();
      }
    catch (const OutputError &e)
      {
        // Everything written before stays whole; the last checkpoint is
        // kept, so that --resume goes on once the file can be written.
        summary.status  = "failed";
        summary.message = e.what();
        output_failed   = true;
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
    // Read before history.csv is started anew; a refused checkpoint is
    // bad input, told in one line without the banner.
    if (resume)
      {
        Checkpoint c = Checkpoint::read(prm.output.directory + "/checkpoint.bin");
        transfer(c, at);
      }
    if (prm.output.verbose)
      print_banner(banner(), prm.output.timings);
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
  std::vector<std::pair<std::string, std::string>> PeelingProblem<dim>::banner() const
  {
    const auto        &p = prm;
    std::ostringstream mesh, effects_on, loading, output;
    mesh << p.mesh.cells_along_length << " x " << p.mesh.cells_through_height << " cells of degree "
         << p.mesh.polynomial_degree << ", " << p.mesh.pad_quadrature_points
         << " pad points per face, " << disc.dof_handler.n_dofs() << " dofs"
         << (p.mesh.adaptive_refinement ?
               ", refined at the front by " + std::to_string(p.mesh.refinement_levels) + " levels" :
               "");
    for (const auto &e : effects.all())
      effects_on << (effects_on.tellp() > 0 ? ", " : "") << e->name();
    if (effects.all().empty())
      effects_on << "none (an elastic strip)";
    const char *type = p.loading.type == Parameters::LoadingType::I  ? "I" :
                       p.loading.type == Parameters::LoadingType::II ? "II" :
                                                                      "III";
    loading << "Type " << type;
    if (p.loading.rotation_angle() > 0)
      loading << ", the shaft rotated by " << p.loading.rotation_angle() << " deg";
    loading << ", pulled at " << p.loading.pull_angle() << " deg to at most "
            << p.loading.maximum_displacement << " nm";
    output << p.output.directory << " (history.csv, summary.json"
           << (p.output.vtu_interval > 0 ?
                 ", VTU every " + std::to_string(p.output.vtu_interval) + " steps and at the events" :
                 "")
           << ")";
    std::vector<std::pair<std::string, std::string>> lines = {
      {"mesh", mesh.str()}, {"effects", effects_on.str()}, {"loading", loading.str()}};
    if (p.output.timings)
      lines.emplace_back("threads", std::to_string(MultithreadInfo::n_threads()));
    lines.emplace_back("output", output.str());
    return lines;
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
        step_start           = {nonlinear.pivoted_values(), summary.n_mesh_changes};
        const Attempt attempt = solve_step(next, ds, stepper.last_resort());
        Candidate     candidate;
        if (attempt.newton.converged)
          candidate = balance.judge(attempt.u);
        LoadStepper::Outcome outcome;
        outcome.converged      = attempt.newton.converged;
        outcome.released       = candidate.released;
        outcome.Pi_a_change    = candidate.Pi_a - state.energy.Pi_a;
        outcome.velocity_ratio = attempt.velocity_ratio;
        outcome.departure      = attempt.departure;
        outcome.off_predictor  = attempt.off_predictor;
        outcome.ends_contact   = attempt.newton.converged && ends_contact(candidate);
        if (debug && attempt.newton.converged)
          std::cerr << "  step to " << next.parameter() << ": departure " << attempt.departure
                    << " (" << attempt.off_predictor << " nm)"
                    << ", velocity ratio " << attempt.velocity_ratio << ", fold ahead "
                    << stepper.fold_ahead() << ", released " << candidate.released
                    << ", Pi_a change " << outcome.Pi_a_change << ", F " << candidate.F_res
                    << ", contact " << candidate.contact_length << std::endl;
        switch (stepper.classify(outcome, ds, records.back().alpha))
          {
            case LoadStepper::Verdict::accept:
              accept(attempt, candidate, next, ds, stepper.cuts(), false);
              stepper.accepted(attempt.newton.iterations, outcome, ds);
              remember_for_path_following();
              if (peeled_off())
                return false;
              break;
            case LoadStepper::Verdict::cut:
              settle();
              ++summary.n_step_cuts;
              summary.n_failed_iterations += attempt.newton.iterations;
              break;
            case LoadStepper::Verdict::instability:
              settle();
              ++summary.n_step_cuts;
              summary.n_failed_iterations += attempt.newton.iterations;
              if (!pass_instability(stepper, attempt, candidate, ds))
                return false;
              break;
          }
      }
    return true;
  }

  template <int dim>
  bool PeelingProblem<dim>::ends_contact(const Candidate &c) const
  {
    const StepRecord &now = records.back();
    return now.contact_length > 0. &&
           (c.contact_length == 0. ||
            (c.contact_length < now.contact_length &&
             c.F_res < prm.continuation.contact_loss_fraction * now.F_res));
  }

  template <int dim>
  bool PeelingProblem<dim>::peeled_off()
  {
    const StepRecord &now = records.back();
    if (now.contact_length > 0. || records.front().contact_length == 0.)
      return false;
    summary.status  = "peeled_off";
    summary.message = "the last pad point left the contact at ubar = " +
                      std::to_string(now.ubar) +
                      " nm in a stable step, without a snap-off: there is no d and no alpha*";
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
    const Vector<double> predicted = nonlinear.predict(next, ds);
    Attempt attempt = nonlinear.solve_from(predicted, next, 0., nullptr, 0, last_resort);
    if (attempt.newton.converged)
      {
        // How far Newton went from the predictor, against how far the
        // predictor went: a few per cent on the path (the predictor is
        // exact to first order), of order one at a kink of the path (the
        // pad starts to slide as a whole), and more where Newton leapt to
        // another branch.
        Vector<double> off = attempt.u, along = predicted;
        off -= predicted;
        along -= state.u;
        attempt.departure     = off.l2_norm() / along.l2_norm();
        attempt.off_predictor = off.linfty_norm();
        // The tangent velocity there, from the factorisation Newton ended
        // with: it grows without bound towards a limit point, so a step
        // that passed one lands where it is far smaller. Where the
        // predictor itself passed, no factorisation belongs to this state.
        // Counted as set up, so that accept() does not factorise it again.
        if (attempt.newton.jacobian_setups == 0)
          {
            nonlinear.factorize_tangent(attempt.u, next);
            attempt.newton.jacobian_setups = 1;
          }
        Vector<double> velocity(state.u.size());
        nonlinear.tangent_velocity(velocity);
        attempt.velocity_ratio = velocity.l2_norm() / state.velocity.l2_norm();
      }
    if (!attempt.newton.converged || !refinement ||
        ++steps_since_check < prm.mesh.refinement_interval)
      return attempt;
    steps_since_check = 0;
    if (!follow_front(attempt.u, {&attempt.u}))
      return attempt;
    // On the mesh that follows the front the same step is solved again,
    // from its carried attempt and the histories carried from the converged
    // state. That state itself is solved again on the new mesh only if the
    // step is not accepted (settle()): at its own load every slipping point
    // lies on its friction cone with no increment to decide its branch, and
    // semi-smooth Newton wandered there for 7-10 iterations at each change.
    unsettled = true;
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
                                             const double ds)
  {
    Jump jump;
    jump.ubar     = state.level.ubar;
    jump.theta_sh = state.level.theta;
    nonlinear.factorize_tangent(state.u, state.level);
    unstable_mode.reinit(0);
    jump.eigenvalue_ratio = nonlinear.smallest_eigenvalue(&unstable_mode) / initial_eigenvalue;
    if (debug)
      std::cerr << "  instability after " << state.level.parameter() << ", eigenvalue ratio "
                << jump.eigenvalue_ratio << std::endl;
    if (stepper.bracket_limit_point(attempt.newton.converged, jump.limit_point()))
      return true;

    const ConvergedState<dim> before         = state;
    const StepRecord          at_instability = records.back();
    const std::optional<Fold> fold =
      jump.limit_point() ? extrapolate_fold(records, prm.step_control.minimum_step) : std::nullopt;
    // Where the strip lands is where the damped flow takes it, also when
    // Newton converged across the instability: it may have converged onto
    // another branch. Continuation runs at a load a jump step past the
    // instability (d itself is bracketed by the failed steps): the larger
    // overshoot drives the strip away from the limit point faster.
    const double remaining = load_path.end_of(state.level.stage) - state.level.parameter();
    const Level  target =
      load_path.advanced(state.level, std::min(std::max(ds, stepper.jump_size()), remaining));
    PseudoTransientContinuation<dim> continuation(prm, nonlinear, balance, state);
    Attempt                          passed;
    const unsigned int               continued = summary.n_continuation_iterations;
    if (!prm.continuation.enabled ||
        !continuation.pass(target, unstable_mode, jump, passed, candidate,
                           summary.n_continuation_iterations))
      {
        state = before;
        if (interrupt::requested)
          {
            // Stopped in the continuation: the run ends before this step,
            // which a resumed run takes again, counting it anew, and with
            // the pivots it started with (the flow may have pivoted afresh).
            if (step_start.pivots && step_start.mesh_changes == summary.n_mesh_changes)
              nonlinear.restore_pivots(*step_start.pivots);
            stepper.undo_failure();
            --summary.n_step_cuts;
            summary.n_failed_iterations -= attempt.newton.iterations;
            summary.n_continuation_iterations = continued;
            return true;
          }
        summary.status  = "failed";
        summary.message = std::string(attempt.newton.converged ?
                                        "a step leapt off the path at the smallest size at " :
                                        "Newton failed at the smallest step at ") +
                          (state.level.stage == LoadPath<dim>::Stage::rotate ? "theta_sh = " :
                                                                              "ubar = ") +
                          std::to_string(state.level.parameter()) +
                          (prm.continuation.enabled ? " and continuation could not pass it" :
                                                      " and Continuation/Enabled = false") +
                          "; " + diagnose(attempt, ds);
        return false;
      }
    attempt = std::move(passed);
    // The snap-off: go back and bracket d with the smallest steps.
    jump.ends_contact = ends_contact(candidate);
    if (jump.ends_contact && stepper.bracket_snap_off())
      {
        state = before;
        return true;
      }
    // Once traced, the tangent Newton left factorised is gone.
    using Through   = Parameters::PathFollowing::Through;
    const auto &pf  = prm.path_following;
    const bool trace = pf.enabled && !traced &&
                       (pf.through == Through::snap_off ? jump.ends_contact : jump.limit_point());
    if (trace && trace_branch(before.level.ubar))
      attempt.newton.jacobian_setups = 0;
    // The last attached state goes to ParaView too, before it is left.
    const unsigned int vtu = prm.output.vtu_interval;
    if (jump.ends_contact && vtu > 0 && at_instability.step % vtu != 0)
      write_vtu(at_instability, before);
    accept(attempt, candidate, target, target.parameter() - before.level.parameter(),
           stepper.cuts(), true);
    if (jump.ends_contact && vtu > 0 && records.back().step % vtu != 0)
      write_vtu(records.back(), state);
    record_jump(jump, at_instability, state.energy.W_visc - before.energy.W_visc);
    if (jump.ends_contact)
      {
        summary.events.snapped_off(at_instability, records.back(), jump.eigenvalue_ratio,
                                   stepper.alpha_star_change(ds, at_instability.alpha), fold,
                                   summary.jumps.size() - 1);
        return false;
      }
    stepper.restart();
    return true;
  }

  template <int dim>
  void PeelingProblem<dim>::record_jump(Jump &jump, const StepRecord &before, const double released)
  {
    const auto side = [&](const StepRecord &r) {
      return Jump::Side{r.alpha, r.F_res, r.contact_length, r.Pi_a / Pi_a0};
    };
    jump.energy_released        = released;
    jump.adhesion_energy_change = records.back().Pi_a - before.Pi_a;
    jump.before                 = side(before);
    jump.after                  = side(records.back());
    jump.kind = jump.limit_point() ? Jump::Kind::limit_point :
                std::abs(released) > prm.step_control.jump_energy * std::abs(Pi_a0) ?
                                     Jump::Kind::jump :
                                     Jump::Kind::solver_failure;
    summary.jumps.push_back(jump);
    if (prm.output.verbose)
      print_jump(jump);
  }

  template <int dim>
  bool PeelingProblem<dim>::trace_branch(const double ubar_d)
  {
    if (state.level.stage == LoadPath<dim>::Stage::rotate || recent.empty())
      {
        std::cout << "note: Path following traces an instability of the pull only\n";
        return false;
      }
    const ConvergedState<dim> passed = state;
    HistoryWriter             out(prm.output.directory + "/branch.csv");
    ArcLengthTracer<dim>(prm, nonlinear, balance, observer, state).trace(recent.front(), ubar_d, out);
    state  = passed;
    traced = true;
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
    // The accepted state is an equilibrium of the mesh it is on.
    unsettled = false;
    // The predictor of the next step uses the tangent Newton converged
    // with, before the history moves on.
    if (attempt.newton.jacobian_setups == 0)
      nonlinear.factorize_tangent(attempt.u, next);
    nonlinear.tangent_velocity(state.velocity);
    const bool vtu = prm.output.vtu_interval > 0;
    if (vtu)
      event_states.previous = state;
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
      print_step(r, state.level.stage == LoadPath<dim>::Stage::rotate, Pi_a0);
    if (!vtu)
      return;
    if (r.step % prm.output.vtu_interval == 0)
      write_vtu(r, state);
    // b is known a step after it, c only at the end: their states are kept.
    const auto &ev = summary.events;
    if (ev.c && ev.c->step == r.step)
      event_states.c = state;
    if (ev.first_alpha_maximum && ev.first_alpha_maximum->step + 1 == r.step &&
        !event_states.b_alpha)
      event_states.b_alpha = event_states.previous;
    if (ev.adhesion_leaves && ev.adhesion_leaves->step == r.step && !event_states.b_leaves)
      event_states.b_leaves = state;
  }

  template <int dim>
  void PeelingProblem<dim>::write_event_vtu()
  {
    const auto        &ev       = summary.events;
    const unsigned int interval = prm.output.vtu_interval;
    if (interval == 0 || !ev.b || !ev.c)
      return;
    const auto &b = ev.first_alpha_maximum && ev.b->step == ev.first_alpha_maximum->step ?
                      event_states.b_alpha :
                      event_states.b_leaves;
    if (b && ev.b->step % interval != 0)
      write_vtu(*ev.b, *b);
    if (event_states.c && ev.c->step % interval != 0)
      write_vtu(*ev.c, *event_states.c);
  }

  template <int dim>
  void PeelingProblem<dim>::write_vtu(const StepRecord &r, const ConvergedState<dim> &s) const
  {
    TimerOutput::Scope t(timer, "observables and output");
    // The load parameter of ParaView: ubar in the pull; in the rotation of
    // Types II and III theta_sh - (the shaft angle), so that it rises
    // through the whole run.
    const double time = r.ubar + r.theta_sh - prm.loading.rotation_angle();
    vtu_writer->write(r.step, time, disc, material, s.u, observer.pad_field(s));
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
    if (summary.status != "interrupted" && !output_failed)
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
    find_evidence();
    const auto calls = timer.get_summary_data(TimerOutput::n_calls);
    summary.timings.clear();
    for (const auto &[section, seconds] : timer.get_summary_data(TimerOutput::total_wall_time))
      summary.timings.push_back({section, seconds, static_cast<unsigned int>(calls.at(section))});
    try
      {
        write_summary(prm.output.directory + "/summary.json", summary, prm.json);
      }
    catch (const OutputError &e)
      {
        summary.message += std::string(summary.message.empty() ? "" : "; ") + e.what() +
                           " (no summary.json)";
        summary.status = "failed";
      }
    if (prm.output.verbose)
      print_summary(summary, prm.output.timings, prm.output.directory);
    return summary;
  }

  template <int dim>
  void PeelingProblem<dim>::find_evidence()
  {
    const auto &ev = summary.events;
    auto       &e  = summary.evidence;
    if (ev.c)
      for (const auto &r : records)
        if (r.step > ev.c->step && (!ev.d || r.step <= ev.d->step) && !r.jump &&
            r.alpha > e.alpha_max_after_c)
          {
            e.alpha_max_after_c = r.alpha;
            e.ubar_of_alpha_max = r.ubar;
          }
    if (!ev.d)
      return;
    // uPx over the last nm of the pull before d.
    const StepRecord *from = &*ev.d;
    for (const auto &r : records)
      if (r.step < ev.d->step && r.ubar >= ev.d->ubar - 1. && r.ubar < from->ubar &&
          r.theta_sh == ev.d->theta_sh)
        from = &r;
    if (from != &*ev.d)
      e.uPx_rate_at_d = (ev.d->uPx - from->uPx) / (ev.d->ubar - from->ubar);
    e.pad_slides_at_d = ev.d->slip_fraction > 0.999 && e.uPx_rate_at_d > 0.05;
  }

  template class PeelingProblem<2>;
} // namespace spatula
