#include <deal.II/base/utilities.h>

#include <deal.II/numerics/cell_data_transfer.h>
#include <deal.II/numerics/solution_transfer.h>

#include <spatula/checkpoint.h>
#include <spatula/output.h>
#include <spatula/peeling_problem.h>
#include <spatula/interrupt.h>
#include <spatula/refinement.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    std::vector<const PadEffect<dim> *> effects_of(const AdhesionEffect<dim> *a,
                                                   const FrictionEffect<dim> *f)
    {
      std::vector<const PadEffect<dim> *> effects;
      if (a)
        effects.push_back(a);
      if (f)
        effects.push_back(f);
      return effects;
    }

    /// The x coordinates of points (of the pad).
    template <int dim>
    std::vector<double> x_of(const std::vector<Point<dim>> &points)
    {
      std::vector<double> x(points.size());
      for (unsigned int q = 0; q < points.size(); ++q)
        x[q] = points[q][0];
      return x;
    }

    double degrees(const double radians)
    {
      return radians * 180. / M_PI;
    }
  } // namespace

  template <int dim>
  PeelingProblem<dim>::PeelingProblem(const AllParameters &parameters)
    : prm(parameters)
    , adhesion_law(prm.adhesion.hamaker, prm.adhesion.d0)
    , d_eq(adhesion_law.equilibrium_gap())
    , disc(prm, d_eq)
    , material(prm.material.youngs_modulus, prm.material.poisson_ratio)
    , adhesion(prm.adhesion.enabled ? std::make_unique<AdhesionEffect<dim>>(adhesion_law) :
                                      nullptr)
    , friction(prm.friction.enabled ?
                 std::make_unique<FrictionEffect<dim>>(FrictionLaw(adhesion_law,
                                                                   prm.friction.coefficient,
                                                                   prm.friction.s_cut,
                                                                   prm.friction.penalty,
                                                                   prm.friction.cut_off_smoothing,
                                                                   prm.friction.minimum_stick_width),
                                                       x_of(disc.pad.X)) :
                 nullptr)
    , assembly(disc, material, effects_of<dim>(adhesion.get(), friction.get()))
    , load_path(prm, d_eq)
    , newton(prm.solver)
    , timer(std::cout, TimerOutput::never, TimerOutput::wall_times)
    , debug(std::getenv("SPATULA_DEBUG") != nullptr)
  {
    if (prm.mesh.adaptive_refinement)
      refinement = std::make_unique<FrontRefinement<dim>>(prm.mesh, adhesion_law);
    setup_system();
    u.reinit(disc.dof_handler.n_dofs());
    velocity.reinit(disc.dof_handler.n_dofs());
    grip_reaction.assign(disc.grip_dofs.size(), 0.);

    TimerOutput::Scope t(timer, "assembly (residual)");
    assembly.residual(u, residual_raw);
    records.push_back(observe(residual_raw));
    Pi_a0 = converged_Pi_a = records.back().Pi_a;
  }

  template <int dim>
  PeelingProblem<dim>::~PeelingProblem() = default;

  template <int dim>
  void PeelingProblem<dim>::setup_system()
  {
    constraints.clear();
    constraints.merge(disc.hanging_node_constraints);
    for (const auto i : disc.grip_dofs)
      if (!constraints.is_constrained(i))
        constraints.add_line(i);
    constraints.close();
    jacobian.reinit(disc.sparsity_pattern);
    // A new solver for a new mesh: its analysis belongs to the old pattern,
    // and the number of unknowns may call for another one.
    direct_solver = DirectSolver::create(prm.solver.direct_solver, disc.dof_handler.n_dofs());

    const unsigned int n = disc.dof_handler.n_dofs();
    g_rate.reinit(n);
    load_term.reinit(n);
    viscous_diagonal.reinit(n);
    summary.n_dofs = std::max(summary.n_dofs, n);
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
    // The matrix must let go of the pattern before it is rebuilt.
    jacobian.clear();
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
    const auto here = refinement->cohesive_zone(disc.pad.X, assembly.pad_positions(u));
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
        bulk = refinement->bulk_levels(disc.dof_handler, u);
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
                disc.grip_dof_component[k]}] = grip_reaction[k];
    const std::vector<double> old_x  = x_of(disc.pad.X);
    const std::vector<double> old_xi = x_of(assembly.pad_positions(u));
    std::unique_ptr<ContactHistory> old_history;
    if (friction)
      old_history = std::make_unique<ContactHistory>(friction->history);

    std::vector<Vector<double> *> all = {&u, &velocity};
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
    if (friction)
      friction->history = old_history->carried_to(old_x,
                                                  old_xi,
                                                  x_of(disc.pad.X),
                                                  x_of(assembly.pad_positions(u)));
    {
      TimerOutput::Scope t(timer, "assembly (residual)");
      assembly.residual(u, residual_raw);
    }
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
          kept.push_back(residual_raw(i));
      }
    grip_reaction = std::move(kept);
    const double before   = current_stored_energy;
    current_stored_energy = stored_energy(u);
    converged_Pi_a        = adhesion_energy(assembly.pad_positions(u));
    W_mesh += current_stored_energy - before;
    recent.clear();
    if (prm.output.verbose)
      std::cout << "      mesh follows the front at x = " << zone.front() << " to "
                << zone.back() << " nm: " << disc.triangulation.n_active_cells()
                << " cells, " << disc.dof_handler.n_dofs() << " dofs" << std::endl;
    return true;
  }

  template <int dim>
  bool PeelingProblem<dim>::solve_again()
  {
    const Attempt a = solve_from(u, level, 0., nullptr, 0, true);
    summary.n_newton_iterations += a.newton.iterations;
    last_solve_again = a.newton.iterations;
    if (!a.newton.converged)
      return false;
    const double E = current_stored_energy, D = D_fric;
    advance_state(a.u, level, judge(a.u), false);
    // What the state gives off as it settles on the new mesh belongs to the
    // mesh change, not to the next step.
    W_mesh += (current_stored_energy - E) + (D_fric - D);
    return true;
  }

  template <int dim>
  void PeelingProblem<dim>::set_grip_values(Vector<double> &v, const Level &l) const
  {
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      v(disc.grip_dofs[k]) =
        load_path.displacement(disc.grip_dof_support[k], l)[disc.grip_dof_component[k]];
    disc.hanging_node_constraints.distribute(v);
  }

  template <int dim>
  void PeelingProblem<dim>::grip_rate(Vector<double> &g, const Level &l) const
  {
    g = 0;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      g(disc.grip_dofs[k]) =
        load_path.rate(disc.grip_dof_support[k], l)[disc.grip_dof_component[k]];
  }

  template <int dim>
  void PeelingProblem<dim>::factorize_tangent(const Vector<double> &at, const Level &l)
  {
    grip_rate(g_rate, l);
    {
      TimerOutput::Scope t(timer, "assembly (Jacobian)");
      assembly.jacobian(at, constraints, jacobian, &g_rate, &load_term);
    }
    TimerOutput::Scope t(timer, "factorisation");
    direct_solver->factorize(jacobian);
  }

  template <int dim>
  void PeelingProblem<dim>::update_velocity()
  {
    TimerOutput::Scope t(timer, "back-substitution");
    velocity = load_term;
    direct_solver->solve(velocity);
    constraints.distribute(velocity);
    velocity += g_rate;
    disc.hanging_node_constraints.distribute(velocity);
  }

  template <int dim>
  double PeelingProblem<dim>::smallest_eigenvalue(Vector<double> *mode) const
  {
    // Inverse iteration with the factorised tangent; the constrained rows are
    // decoupled, so a start vector without them never sees them.
    TimerOutput::Scope t(timer, "back-substitution");
    Vector<double>     x(u.size()), y(u.size());
    std::mt19937       random(42);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    for (unsigned int i = 0; i < x.size(); ++i)
      x(i) = constraints.is_constrained(i) ? 0. : uniform(random);
    x /= x.l2_norm();
    double lambda = 0.;
    for (unsigned int k = 0; k < 100; ++k)
      {
        y = x;
        direct_solver->solve(y);
        for (unsigned int i = 0; i < y.size(); ++i)
          if (constraints.is_constrained(i))
            y(i) = 0.;
        const double next = 1. / (x * y);
        x                 = y;
        x /= y.l2_norm();
        const bool done = k > 3 && std::abs(next - lambda) < 1e-8 * std::abs(next);
        lambda          = next;
        if (done)
          break;
      }
    if (mode)
      *mode = x;
    return lambda;
  }

  template <int dim>
  Vector<double> PeelingProblem<dim>::predict(const Level &next, const double ds) const
  {
    Vector<double> start = u;
    start.add(ds, velocity);
    set_grip_values(start, next);
    return start;
  }

  template <int dim>
  bool PeelingProblem<dim>::settle_branches(
    Vector<double>                              &v,
    const std::function<bool(Vector<double> &)> &solve_held)
  {
    // Semi-smooth Newton can cycle when pad points switch between stick and
    // slip from one iteration to the next. Then hold every point on its
    // branch, solve that smooth problem, and update the branches from the
    // solution until they no longer change (an active-set iteration).
    if (!friction)
      return false;
    auto held = friction->branches(assembly.pad_positions(v));
    for (unsigned int k = 0; k < prm.solver.active_set_iterations; ++k)
      {
        friction->hold(held);
        const bool converged = solve_held(v);
        friction->hold({});
        if (!converged)
          return false;
        const auto now     = friction->branches(assembly.pad_positions(v));
        bool       changed = false;
        for (unsigned int q = 0; q < now.size(); ++q)
          changed = changed || now[q].state != held[q].state ||
                    (now[q].state == ContactState::slip && now[q].direction != held[q].direction);
        if (!changed)
          return true;
        held = now;
      }
    return false;
  }

  template <int dim>
  typename PeelingProblem<dim>::Attempt
  PeelingProblem<dim>::solve_from(Vector<double>        start,
                                  const Level          &next,
                                  const double          viscosity,
                                  const Vector<double> *reference,
                                  const unsigned int    max_iterations,
                                  const bool            active_set)
  {
    grip_rate(g_rate, next);
    NewtonSolver::System system;
    system.residual = [&](const Vector<double> &v, Vector<double> &F) {
      TimerOutput::Scope t(timer, "assembly (residual)");
      if (!assembly.residual(v, F))
        return false;
      constraints.condense(F);
      if (viscosity > 0)
        for (unsigned int i = 0; i < F.size(); ++i)
          F(i) += viscosity * viscous_diagonal(i) * (v(i) - (*reference)(i));
      return true;
    };
    system.setup_jacobian = [&](const Vector<double> &v) {
      bool ok;
      {
        TimerOutput::Scope t(timer, "assembly (Jacobian)");
        ok = assembly.jacobian(v, constraints, jacobian, &g_rate, &load_term);
        if (viscosity > 0)
          for (unsigned int i = 0; i < v.size(); ++i)
            if (viscous_diagonal(i) != 0.)
              jacobian.diag_element(i) += viscosity * viscous_diagonal(i);
      }
      TimerOutput::Scope t(timer, "factorisation");
      direct_solver->factorize(jacobian);
      return ok;
    };
    system.solve_jacobian = [&](Vector<double> &rhs) {
      TimerOutput::Scope t(timer, "back-substitution");
      direct_solver->solve(rhs);
      constraints.distribute(rhs);
    };

    Attempt attempt;
    attempt.u      = start;
    attempt.newton = newton.solve(system, attempt.u, max_iterations, viscosity == 0.);

    if (!attempt.newton.converged && active_set)
      {
        Vector<double>       v     = start;
        unsigned int         spent = attempt.newton.iterations;
        NewtonSolver::Result r;
        Vector<double>       F;
        if (settle_branches(v,
                            [&](Vector<double> &x) {
                              r = newton.solve(system, x, max_iterations, viscosity == 0.);
                              spent += r.iterations;
                              return r.converged;
                            }) &&
            system.residual(v, F) && F.linfty_norm() <= prm.solver.residual_tolerance)
          {
            attempt.u                    = v;
            attempt.newton               = r;
            attempt.newton.converged     = true;
            attempt.newton.residual_norm = F.linfty_norm();
          }
        attempt.newton.iterations = spent;
      }
    if (debug)
      {
        std::cerr << "  solve to " << next.parameter() << " viscosity " << viscosity
                  << (attempt.newton.converged ? " converged" : " failed") << " ("
                  << attempt.newton.message << "):";
        for (const double r : attempt.newton.residual_history)
          std::cerr << ' ' << r;
        std::cerr << std::endl;
      }
    return attempt;
  }

  template <int dim>
  double PeelingProblem<dim>::stored_energy(const Vector<double> &v) const
  {
    const double w = prm.geometry.width;
    double       E = assembly.internal_energy(v);
    if (adhesion || friction)
      {
        const auto x = assembly.pad_positions(v);
        for (unsigned int q = 0; q < x.size(); ++q)
          for (const PadEffect<dim> *e :
               {static_cast<const PadEffect<dim> *>(adhesion.get()),
                static_cast<const PadEffect<dim> *>(friction.get())})
            if (e)
              E += disc.pad.weight[q] * e->energy(q, x[q]);
      }
    return w * E;
  }

  template <int dim>
  double PeelingProblem<dim>::adhesion_energy(const std::vector<Point<dim>> &x) const
  {
    double Pa = 0.;
    if (adhesion)
      for (unsigned int q = 0; q < x.size(); ++q)
        Pa += prm.geometry.width * disc.pad.weight[q] * adhesion->energy(q, x[q]);
    return Pa;
  }

  template <int dim>
  typename PeelingProblem<dim>::Candidate
  PeelingProblem<dim>::judge(const Vector<double> &v) const
  {
    TimerOutput::Scope t(timer, "observables and output");
    Candidate          c;
    assembly.residual(v, c.residual_raw);
    c.stored_energy = stored_energy(v);

    const double w = prm.geometry.width;
    double       W = 0.;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      {
        const auto i = disc.grip_dofs[k];
        W += w * 0.5 * (grip_reaction[k] + c.residual_raw(i)) * (v(i) - u(i));
      }
    const auto x = assembly.pad_positions(v);
    double     D = 0.;
    if (friction)
      {
        std::vector<double> xi(x.size()), d(x.size());
        for (unsigned int q = 0; q < x.size(); ++q)
          {
            xi[q] = x[q][0];
            d[q]  = x[q][dim - 1];
          }
        D = w * friction->history.dissipation(friction->law, xi, d, disc.pad.weight);
      }
    const double Pa = adhesion_energy(x);
    c.released      = W - (c.stored_energy - current_stored_energy) - D;
    c.Pi_a     = Pa;
    c.detached = adhesion && std::abs(Pa) < prm.continuation.detached_fraction * std::abs(Pi_a0);
    return c;
  }

  template <int dim>
  void PeelingProblem<dim>::advance_state(const Vector<double> &v,
                                          const Level          &next,
                                          const Candidate      &c,
                                          const bool            jump)
  {
    const double w      = prm.geometry.width;
    const double W_prev = W_ext, D_prev = D_fric;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      {
        const auto   i = disc.grip_dofs[k];
        const double r = c.residual_raw(i);
        W_ext += w * 0.5 * (grip_reaction[k] + r) * (v(i) - u(i));
        grip_reaction[k] = r;
      }
    if (friction)
      {
        const auto          x = assembly.pad_positions(v);
        std::vector<double> xi(x.size()), d(x.size());
        for (unsigned int q = 0; q < x.size(); ++q)
          {
            xi[q] = x[q][0];
            d[q]  = x[q][dim - 1];
          }
        D_fric += w * friction->history.commit(friction->law, xi, d, disc.pad.weight);
      }
    if (jump)
      W_visc += (W_ext - W_prev) - (c.stored_energy - current_stored_energy) - (D_fric - D_prev);
    current_stored_energy = c.stored_energy;
    converged_Pi_a        = c.Pi_a;
    residual_raw          = c.residual_raw;
    u                     = v;
    level                 = next;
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
      factorize_tangent(attempt.u, next);
    update_velocity();
    advance_state(attempt.u, next, c, jump);

    TimerOutput::Scope t(timer, "observables and output");
    StepRecord         r = observe(residual_raw);
    r.step               = records.size();
    r.newton_iterations  = attempt.newton.iterations;
    r.step_cuts          = cuts;
    r.step_size          = ds;
    r.jump               = jump;
    records.push_back(r);
    summary.events.observe(records, Pi_a0);
    summary.n_newton_iterations += attempt.newton.iterations;
    history_writer->write(r);
    report(r);
    if (prm.output.vtu_interval > 0 && r.step % prm.output.vtu_interval == 0)
      write_vtu(r, u, friction ? &friction->history : nullptr);
  }

  template <int dim>
  void PeelingProblem<dim>::write_vtu(const StepRecord     &r,
                                      const Vector<double> &state,
                                      const ContactHistory *history) const
  {
    TimerOutput::Scope t(timer, "observables and output");
    PadField           pad;
    pad.x = assembly.pad_positions(state);
    for (unsigned int q = 0; q < pad.x.size(); ++q)
      {
        Tensor<1, dim> T;
        Tensor<2, dim> dT;
        if (adhesion)
          adhesion->add_traction(q, pad.x[q], T, dT);
        pad.T_n.push_back(T[dim - 1]);
        pad.T_t.push_back(history ? history->traction[q] : 0.);
        pad.state.push_back(history ? history->state[q] : ContactState::free);
      }
    vtu_writer->write(r.step, r.ubar, disc, material, state, pad);
  }

  template <int dim>
  typename PeelingProblem<dim>::Snapshot PeelingProblem<dim>::snapshot() const
  {
    Snapshot s{u, velocity, residual_raw, level, grip_reaction, nullptr,
               D_fric, W_ext, W_visc, current_stored_energy, converged_Pi_a};
    if (friction)
      s.history = std::make_unique<ContactHistory>(friction->history);
    return s;
  }

  template <int dim>
  void PeelingProblem<dim>::restore(const Snapshot &s)
  {
    u             = s.u;
    velocity      = s.velocity;
    residual_raw  = s.residual_raw;
    level         = s.level;
    grip_reaction = s.grip_reaction;
    if (friction)
      friction->history = *s.history;
    D_fric                = s.D_fric;
    W_ext                 = s.W_ext;
    W_visc                = s.W_visc;
    current_stored_energy = s.stored_energy;
    converged_Pi_a        = s.Pi_a;
  }

  /**
   * Pseudo-transient continuation from the converged state to the load level
   * `next`, where Newton fails at every step size: implicit pseudo-time steps
   * of R(u) + c D (u - u_prev) = 0, D the stiffness diagonal, with c falling
   * after easy steps, until plain Newton converges. Each pseudo step is a
   * converged state of a viscous problem, so it commits friction history;
   * the energy it releases is the work of the viscosity.
   */
  template <int dim>
  bool PeelingProblem<dim>::pass_instability(const Level &next,
                                             Jump        &jump,
                                             Attempt     &end,
                                             Candidate   &c_end)
  {
    // A uniform viscosity in units of the modulus: the stiffness diagonal
    // would make the penalty-stiff sticking points hardly move at all.
    for (unsigned int i = 0; i < u.size(); ++i)
      viscous_diagonal(i) = constraints.is_constrained(i) ? 0. : prm.material.youngs_modulus;

    const auto    &cp = prm.continuation;
    double         c  = cp.initial_viscosity;
    const double   w  = prm.geometry.width;
    Vector<double> reference = u;
    set_grip_values(reference, next);
    const double pseudo_length =
      cp.pseudo_step_length * prm.geometry.length / prm.mesh.cells_along_length;

    // Past a limit point the strip sits near a saddle, from which pseudo time
    // escapes only slowly; start it off along the softest mode, downhill.
    if (jump.limit_point())
    {
      Vector<double> R;
      if (assembly.residual(reference, R))
        {
          constraints.condense(R);
          const double scale = cp.initial_push * pseudo_length / unstable_mode.linfty_norm();
          Vector<double> pushed = reference;
          pushed.add(((R * unstable_mode) > 0 ? -1. : 1.) * scale, unstable_mode);
          constraints.distribute(pushed);
          set_grip_values(pushed, next);
          if (assembly.residual(pushed, R))
            reference = pushed;
        }
    }
    Vector<double> f_previous(u.size()), f_now(u.size()), du(u.size());
    unsigned int   since_try = 0;
    double         farthest = 0., failed_at = 0., stride = pseudo_length;

    for (jump.pseudo_steps = 0; jump.pseudo_steps < cp.max_pseudo_steps; ++jump.pseudo_steps)
      {
        // A signal must not wait for hundreds of pseudo steps.
        if (interrupt::requested)
          return false;
        const Attempt a = solve_from(reference, next, c, &reference, 10, true);
        summary.n_continuation_iterations += a.newton.iterations;
        if (!a.newton.converged)
          {
            failed_at = c;
            c *= 4.;
            if (c > 1e6 * cp.initial_viscosity)
              return false;
            continue;
          }
        for (unsigned int i = 0; i < u.size(); ++i)
          f_now(i) = c * viscous_diagonal(i) * (a.u(i) - reference(i));
        du = a.u;
        du -= u;
        jump.viscous_work += w * 0.5 * ((f_previous * du) + (f_now * du));
        const Candidate now = judge(a.u);
        advance_state(a.u, next, now, true);
        f_previous = f_now;
        reference  = a.u;
        const double moved = du.linfty_norm();

        // The viscosity sets how far a pseudo step moves: aim at a fixed
        // stride, so that slow creep speeds up and the snap itself is
        // resolved; its share of the tangent keeps the viscous problem
        // well posed where the strip is unstable. Once detached, what is
        // left is the spring-back of the strip; a soft one (E / 100,
        // stretched threefold) springs back hundreds of nm, so the stride
        // doubles each pseudo step from then on. Below a viscosity that
        // just failed it would fail again; that memory fades as the strip
        // moves on.
        farthest = std::max(farthest, moved);
        stride = now.detached ? std::min(2. * stride, 64. * pseudo_length) : pseudo_length;
        c = std::max(c * std::clamp(moved / stride, 0.1, 4.), 2. * failed_at);
        failed_at *= 0.5;
        if (prm.output.verbose && (jump.pseudo_steps + 1) % 25 == 0)
          std::cout << "      continuation towards ubar " << next.ubar << ": pseudo step "
                    << jump.pseudo_steps + 1 << ", viscosity " << c << ", moved " << moved
                    << " nm" << (now.detached ? ", detached" : "") << std::endl;

        // Plain Newton once the strip has come to rest, or now and then.
        // Once detached, what is left is the spring-back of a free strip.
        const bool at_rest = farthest > 0.5 * pseudo_length && moved < 1e-2 * pseudo_length;
        if (at_rest || now.detached || ++since_try >= 20)
          {
            since_try = 0;
            end       = solve_from(reference, next, 0., nullptr, 10);
            summary.n_continuation_iterations += end.newton.iterations;
            if (end.newton.converged)
              {
                du = end.u;
                du -= u;
                jump.viscous_work += w * 0.5 * (f_previous * du);
                c_end = judge(end.u);
                return true;
              }
          }
      }
    return false;
  }

  template <int dim>
  void PeelingProblem<dim>::trace_branch(const Snapshot &from, const double ubar_d)
  {
    // The pull is a second unknown, and each step moves the state a fixed
    // distance ds (l2 norm of du, all dofs) from the last one. The Newton
    // correction of the bordered system comes from two solves with the
    // displacement-controlled tangent (du = a + dl w), which is singular only
    // at the turning point itself, not on the steps around it.
    const auto &pf = prm.path_following;
    restore(from);
    HistoryWriter out(prm.output.directory + "/branch.csv");
    StepRecord    r = observe(residual_raw);
    r.step          = 0;
    out.write(r);
    factorize_tangent(u, level);
    update_velocity();

    const auto adhesion_energy_along = [&](const double along) {
      Vector<double> x = u;
      x.add(along, velocity);
      return adhesion_energy(assembly.pad_positions(x));
    };
    double         ds = pf.arc_step * velocity.l2_norm();
    Vector<double> R, a, w, du;
    // Newton on the bordered system at arc length ds from u; v and its
    // load level at are the start and, converged, the solution.
    const auto arc_newton = [&](Vector<double> &v, Level &at, unsigned int &it) {
      for (it = 0; it <= prm.solver.max_newton_iterations; ++it)
        {
          if (!assembly.residual(v, R))
            return false;
          constraints.condense(R);
          du = v;
          du -= u;
          const double f = (du * du) / (ds * ds) - 1.;
          if (R.linfty_norm() <= prm.solver.residual_tolerance && std::abs(f) < 1e-8)
            return true;
          factorize_tangent(v, at);
          TimerOutput::Scope t(timer, "back-substitution");
          a = R;
          a *= -1.;
          direct_solver->solve(a, true);
          constraints.distribute(a);
          w = load_term;
          direct_solver->solve(w, true);
          constraints.distribute(w);
          w += g_rate;
          const double dl = -(f * ds * ds + 2. * (du * a)) / (2. * (du * w));
          if (!std::isfinite(dl))
            return false;
          v.add(1., a, dl, w);
          at.ubar += dl;
          set_grip_values(v, at);
        }
      return false;
    };
    const double   ds_max = 20. * ds, ds_min = 1e-4 * ds;
    Vector<double> v;
    unsigned int   steps = 0, iterations = 0;
    StepRecord     turning = r;
    std::string    end = "the step limit";
    while (steps < pf.max_steps)
      {
        if (interrupt::requested)
          {
            end = "a signal";
            break;
          }
        // Forward is where the peel front advances: along the tangent,
        // the way in which the adhesion energy rises. (Which way the last
        // step went is no guide: at the turning point the friction states
        // change, and with them the tangent, which can then point back
        // onto the unloading path with its reversed friction.)
        const double eps   = 1e-3 * ds / velocity.l2_norm();
        const double sign  = adhesion_energy_along(eps) < adhesion_energy_along(-eps) ? -1. : 1.;
        const double scale = sign * ds / velocity.l2_norm();
        Level at = level;
        at.ubar += scale;
        v = u;
        v.add(scale, velocity);
        set_grip_values(v, at);
        const Vector<double> predicted = v;
        const Level          predicted_at = at;

        unsigned int it        = 0;
        bool         converged = arc_newton(v, at, it);
        // As in displacement control: stick/slip switching can make Newton
        // cycle.
        if (!converged)
          {
            v  = predicted;
            at = predicted_at;
            unsigned int spent = 0;
            converged          = settle_branches(v,
                                        [&](Vector<double> &x) {
                                          const bool ok = arc_newton(x, at, spent);
                                          it += spent;
                                          return ok;
                                        }) &&
                        arc_newton(v, at, spent);
            it += spent;
          }
        iterations += it;
        if (!converged)
          {
            ds *= 0.5;
            if (ds < ds_min)
              {
                end = "a step that would not converge";
                break;
              }
            continue;
          }
        const Candidate c = judge(v);
        advance_state(v, at, c, false);
        factorize_tangent(u, level);
        update_velocity();

        r                   = observe(residual_raw);
        r.step              = ++steps;
        r.newton_iterations = it;
        r.step_size         = ds;
        out.write(r);
        if (r.ubar > turning.ubar)
          turning = r;
        if (it <= prm.step_control.easy_iterations)
          ds = std::min(ds * prm.step_control.growth_factor, ds_max);
        if (c.detached)
          {
            end = "detachment";
            break;
          }
      }
    if (prm.output.verbose)
      std::cout << "      path following from ubar " << from.level.ubar << ": " << steps
                << " arc-length steps (" << iterations << " Newton iterations) to " << end
                << " at ubar " << level.ubar << "; turning point at ubar " << turning.ubar
                << " (d at " << ubar_d << "), alpha " << turning.alpha << " deg; branch.csv"
                << std::endl;
  }

  template <int dim>
  std::string PeelingProblem<dim>::diagnose(const Attempt &a, const double ds) const
  {
    std::ostringstream why;
    why << std::setprecision(3) << "last step " << ds << ", residual max-norm per iteration";
    for (const double r : a.newton.residual_history)
      why << ' ' << r;
    Vector<double> R;
    if (!assembly.residual(a.u, R))
      return why.str() + "; the residual cannot be evaluated there (inverted cells)";
    constraints.condense(R);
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
  StepRecord PeelingProblem<dim>::observe() const
  {
    Vector<double> R;
    assembly.residual(u, R);
    return observe(R);
  }

  template <int dim>
  StepRecord PeelingProblem<dim>::observe(const Vector<double> &R) const
  {
    const double w = prm.geometry.width;
    StepRecord   r;
    r.ubar     = level.ubar;
    r.theta_sh = level.theta;

    Tensor<1, dim> F;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      F[disc.grip_dof_component[k]] += R(disc.grip_dofs[k]);
    F *= w;
    r.F_T   = F[0];
    r.F_N   = F[dim - 1];
    r.F_res = F.norm();
    r.alpha = degrees(std::atan2(r.F_N, r.F_T));

    r.Pi_int = w * assembly.internal_energy(u);
    const auto   x     = assembly.pad_positions(u);
    const double d_cut = prm.friction.s_cut * adhesion_law.maximum_attraction_gap() +
                         (1. - prm.friction.s_cut) * d_eq;
    Tensor<1, dim> F_pad;
    double         slipping = 0.;
    for (unsigned int q = 0; q < x.size(); ++q)
      {
        const double   wq = disc.pad.weight[q];
        Tensor<1, dim> T;
        Tensor<2, dim> dT;
        if (adhesion)
          {
            r.Pi_a += w * wq * adhesion->energy(q, x[q]);
            adhesion->add_traction(q, x[q], T, dT);
          }
        if (friction)
          {
            r.Pi_t += w * wq * friction->energy(q, x[q]);
            T[0] += friction->history.traction[q];
          }
        F_pad -= w * wq * T;
        if (x[q][dim - 1] < d_cut)
          {
            r.contact_length += wq;
            if (friction && friction->history.state[q] == ContactState::slip)
              slipping += wq;
          }
      }
    r.F_pad_T       = F_pad[0];
    r.F_pad_N       = F_pad[dim - 1];
    r.slip_fraction = r.contact_length > 0 ? slipping / r.contact_length : 0.;
    r.uPx           = disc.corner_P_dof == numbers::invalid_dof_index ? 0. : u(disc.corner_P_dof);
    r.D_fric        = D_fric;
    r.W_ext         = W_ext;
    r.W_visc        = W_visc;
    r.W_mesh        = W_mesh;
    r.n_dofs        = disc.dof_handler.n_dofs();
    return r;
  }

  template <int dim>
  void PeelingProblem<dim>::report(const StepRecord &r) const
  {
    if (!prm.output.verbose)
      return;
    std::cout << "step " << std::setw(5) << r.step << std::fixed << std::setprecision(4);
    if (level.stage == LoadPath<dim>::Stage::rotate)
      std::cout << "  theta_sh " << std::setw(9) << r.theta_sh << " deg";
    else
      std::cout << "  ubar " << std::setw(10) << r.ubar << " nm";
    std::cout << "  alpha " << std::setw(8) << r.alpha << " deg"
              << "  F_res " << std::setw(10) << r.F_res << " nN"
              << "  newton " << std::setw(2) << r.newton_iterations << "  step "
              << std::setprecision(6) << r.step_size << (r.jump ? "  (jump)" : "")
              << std::defaultfloat << std::endl;
  }

  template <int dim>
  void PeelingProblem<dim>::report(const Jump &j) const
  {
    if (prm.output.verbose)
      std::cout << "      "
                << (j.detached        ? "snap-off" :
                    j.limit_point()   ? "jump" :
                                        "solver failure passed")
                << " at "
                << (j.theta_sh > 0 && j.ubar == 0 ? "theta_sh " : "ubar ")
                << (j.theta_sh > 0 && j.ubar == 0 ? j.theta_sh : j.ubar) << ": released "
                << j.energy_released << " aJ (viscous work " << j.viscous_work << " aJ, "
                << j.pseudo_steps << " pseudo-time steps); eigenvalue ratio before it "
                << j.eigenvalue_ratio << std::endl;
  }

  template <int dim>
  RunSummary PeelingProblem<dim>::run(const bool resume)
  {
    run_start = std::chrono::steady_clock::now();
    std::filesystem::create_directories(prm.output.directory);
    const std::string checkpoint_file = prm.output.directory + "/checkpoint.bin";
    vtu_writer = std::make_unique<VtuWriter>(prm.output.directory);
    Stepping st;
    // Read before history.csv is started anew.
    if (resume)
      {
        Checkpoint c = Checkpoint::read(checkpoint_file);
        transfer(c, st);
      }
    history_writer = std::make_unique<HistoryWriter>(prm.output.directory + "/history.csv");
    summary.Pi_a0  = Pi_a0;
    if (resume)
      {
        // The rows the stopped run wrote after its checkpoint are dropped.
        for (const auto &r : records)
          history_writer->write(r);
        if (prm.output.verbose)
          std::cout << "resumed from " << checkpoint_file << " after step "
                    << records.size() - 1 << std::endl;
      }
    else
      {
        history_writer->write(records.front());
        current_stored_energy = stored_energy(u);
        level.stage           = load_path.stages().front();
        factorize_tangent(u, level);
        initial_eigenvalue         = smallest_eigenvalue();
        summary.initial_eigenvalue = initial_eigenvalue;
      }
    unsigned int last_checkpoint = records.size() - 1;

    auto      &events = summary.events;
    bool       done   = false;
    const auto stages   = load_path.stages();
    bool       resuming = resume;
    for (; st.stage < stages.size(); ++st.stage)
      {
        const auto stage = stages[st.stage];
        // A resumed stage keeps the predictor of the step it stopped after.
        if (!resuming)
          {
            level.stage = stage;
            factorize_tangent(u, level);
            update_velocity();
          }

        const bool   rotating = stage == LoadPath<dim>::Stage::rotate;
        const double scale =
          rotating ? prm.step_control.rotation_step / prm.step_control.initial_step : 1.;
        const double initial = prm.step_control.initial_step * scale;
        StepControl  control(prm.step_control, initial, scale);
        const double end_of_stage = load_path.end_of(stage);
        const double jump_energy  = prm.step_control.jump_energy * std::abs(Pi_a0);
        recent.clear();
        if (prm.path_following.enabled && !rotating)
          recent.push_back(snapshot());
        if (resuming)
          control.resume(st.control);
        else
          {
            const unsigned int this_stage = st.stage;
            st                            = Stepping();
            st.stage                      = this_stage;
          }
        resuming = false;

        while (!done && level.parameter() < end_of_stage * (1. - 1e-14))
          {
            if (interrupt::requested)
              {
                summary.status  = "interrupted";
                summary.message = std::string("stopped by signal ") +
                                  std::to_string(interrupt::requested) + " after step " +
                                  std::to_string(records.size() - 1);
                if (prm.output.checkpoint_interval > 0)
                  {
                    st.control = control.state();
                    write_checkpoint(st);
                  }
                done = true;
                break;
              }
            if (prm.output.checkpoint_interval > 0 &&
                records.size() - 1 >= last_checkpoint + prm.output.checkpoint_interval)
              {
                st.control = control.state();
                write_checkpoint(st);
                last_checkpoint = records.size() - 1;
              }
            const double ds   = std::min(control.size(), end_of_stage - level.parameter());
            const Level  next = load_path.advanced(level, ds);
            // The active-set fallback is dear; it is kept for steps that may
            // not be cut any further.
            const bool last_resort = st.bracketing_snap ? control.at_minimum() : control.at_jump_size();
            Attempt attempt = solve_from(predict(next, ds), next, 0., nullptr, 0, last_resort);
            if (attempt.newton.converged && refinement &&
                ++steps_since_check >= prm.mesh.refinement_interval)
              {
                steps_since_check = 0;
                // On the mesh that follows the front the same step is solved again.
                if (follow_front(attempt.u, {&attempt.u}))
                  {
                    if (solve_again())
                      {
                        // The snapshots of the old mesh are gone; path
                        // following starts at the latest from here.
                        if (prm.path_following.enabled && !rotating)
                          recent.push_back(snapshot());
                      }
                    else if (prm.output.verbose)
                      std::cout << "      note: the last converged state does not converge "
                                   "again on the new mesh; the step goes on from it"
                                << std::endl;
                    const unsigned int before = attempt.newton.iterations;
                    attempt = solve_from(attempt.u, next, 0., nullptr, 0, last_resort);
                    attempt.newton.iterations += before;
                  }
              }
            Candidate    candidate;
            if (attempt.newton.converged)
              candidate = judge(attempt.u);
            // A converged step may still have leapt over an instability:
            // it then releases energy that a quasi-static step cannot, or,
            // when the pad slides during the snap and friction books that
            // energy, it lands detached; either way d must be bracketed.
            const bool jumped =
              attempt.newton.converged &&
              (std::abs(candidate.released) > jump_energy || candidate.detached ||
               (st.peel_rate >= 0. && std::abs(candidate.Pi_a - converged_Pi_a) >
                                     jump_energy + prm.step_control.jump_peel_rate * st.peel_rate * ds));

            if (attempt.newton.converged && !jumped)
              {
                st.peel_rate = std::abs(candidate.Pi_a - converged_Pi_a) / ds;
                accept(attempt, candidate, next, ds, st.cuts, false);
                st.cuts = 0;
                control.succeeded(attempt.newton.iterations);
                if (prm.path_following.enabled && !rotating)
                  {
                    recent.push_back(snapshot());
                    while (recent.size() > 1 &&
                           recent[1].level.ubar <=
                             level.ubar - prm.path_following.start_before_d)
                      recent.pop_front();
                  }
                continue;
              }

            ++st.cuts;
            ++summary.n_step_cuts;
            summary.n_failed_iterations += attempt.newton.iterations;
            st.failures.emplace_back(ds, records.back().alpha);
            if (st.bracketing_snap ? !control.at_minimum() : !control.at_jump_size())
              {
                control.cut();
                continue;
              }

            // An instability lies between the converged state and `next`.
            Jump jump;
            jump.ubar     = level.ubar;
            jump.theta_sh = level.theta;
            factorize_tangent(u, level);
            jump.eigenvalue_ratio = smallest_eigenvalue(&unstable_mode) / initial_eigenvalue;
            if (debug)
              std::cerr << "  instability after " << level.parameter()
                        << ", eigenvalue ratio " << jump.eigenvalue_ratio << std::endl;
            // A nearly singular tangent is a limit point, which may be d:
            // bracket it with the smallest steps first and run the dear
            // continuation only once, from there. (Run first at the jump
            // size, it took as many pseudo steps as the second run, only to
            // learn that d had to be bracketed.)
            if (!attempt.newton.converged && !st.bracketing_snap && jump.limit_point())
              {
                st.bracketing_snap = true;
                control.cut();
                continue;
              }
            const Snapshot   before         = snapshot();
            const StepRecord at_instability = records.back();
            const Level      from           = level;
            // Continuation runs at a load a jump step past the instability
            // (d itself is bracketed by the failed steps): the larger
            // overshoot drives the strip away from the limit point faster.
            Level target = next;
            if (!attempt.newton.converged)
              {
                target = load_path.advanced(level,
                                            std::min(std::max(ds, prm.step_control.jump_step * scale),
                                                     end_of_stage - level.parameter()));
                // The failed attempt is kept for the diagnosis.
                Attempt passed;
                if (!prm.continuation.enabled ||
                    !pass_instability(target, jump, passed, candidate))
                  {
                    restore(before);
                    if (interrupt::requested)
                      {
                        // Stopped in the continuation: the run ends before
                        // this step, which a resumed run takes again.
                        --st.cuts;
                        --summary.n_step_cuts;
                        st.failures.pop_back();
                        continue;
                      }
                    const std::string why = diagnose(attempt, ds);
                    summary.status  = "failed";
                    summary.message = std::string("Newton failed at the smallest step at ") +
                                      (rotating ? "theta_sh = " : "ubar = ") +
                                      std::to_string(level.parameter()) +
                                      (prm.continuation.enabled ?
                                         " and continuation could not pass it" :
                                         " and Continuation/Enabled = false") +
                                      "; " + why;
                    done = true;
                    break;
                  }
                attempt = std::move(passed);
              }
            if (candidate.detached && !control.at_minimum())
              {
                // The snap-off: go back and bracket d with the smallest steps.
                restore(before);
                st.bracketing_snap = true;
                control.cut();
                continue;
              }

            if (candidate.detached && prm.path_following.enabled)
              {
                if (rotating || recent.empty())
                  std::cout << "note: Path following traces a snap-off in the pull only\n";
                else
                  {
                    const Snapshot passed = snapshot();
                    trace_branch(recent.front(), before.level.ubar);
                    restore(passed);
                    // The tangent Newton left factorised is gone.
                    attempt.newton.jacobian_setups = 0;
                  }
              }

            // The last attached state goes to ParaView too, before it is left.
            if (candidate.detached && prm.output.vtu_interval > 0 &&
                at_instability.step % prm.output.vtu_interval != 0)
              write_vtu(at_instability, before.u, before.history.get());
            accept(attempt, candidate, target, target.parameter() - from.parameter(), st.cuts, true);
            if (candidate.detached && prm.output.vtu_interval > 0 &&
                records.back().step % prm.output.vtu_interval != 0)
              write_vtu(records.back(), u, friction ? &friction->history : nullptr);
            st.cuts                 = 0;
            jump.detached        = candidate.detached;
            jump.energy_released =
              attempt.newton.converged && jump.pseudo_steps == 0 ? candidate.released :
                                                                   W_visc - before.W_visc;
            const StepRecord &after     = records.back();
            jump.adhesion_energy_change = after.Pi_a - at_instability.Pi_a;
            summary.jumps.push_back(jump);
            report(jump);

            if (jump.detached)
              {
                events.d                     = at_instability;
                events.alpha_star            = at_instability.alpha;
                events.eigenvalue_ratio_at_d = jump.eigenvalue_ratio;
                // alpha* as found with the next larger final step
                double coarser = 0.;
                for (const auto &[size, alpha] : st.failures)
                  if (size > ds * (1. + 1e-9) && (coarser == 0. || size <= coarser))
                    {
                      coarser                  = size;
                      events.alpha_star_change = at_instability.alpha - alpha;
                    }
                events.e = after;
                done     = true;
              }
            st.bracketing_snap = false;
            st.failures.clear();
            control.restart(initial);
            st.peel_rate = -1.;
          }
        if (done)
          break;
      }

    if (summary.status.empty())
      summary.status = events.d ? "detached" : "max_displacement_reached";
    if (events.d && !events.e)
      events.e = records.back();
    summary.wall_time =
      earlier_wall_time +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    if (summary.status != "interrupted")
      std::filesystem::remove(checkpoint_file);
    finish();
    return summary;
  }

  template <int dim>
  void PeelingProblem<dim>::transfer(Checkpoint &c, Stepping &s)
  {
    // What the checkpoint was written for, checked before anything is read.
    std::string  scene  = prm.json;
    c.transfer(scene);
    if (c.loading())
      require_same_scene(scene, prm.json);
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
                disc.triangulation.load_refine_flags(std::vector<bool>(flags.begin(), flags.begin() + n));
                disc.triangulation.load_coarsen_flags(std::vector<bool>(flags.begin() + n, flags.end()));
                execute_mesh_change({});
              }
            setup_system();
          }
        c.transfer(W_mesh);
        c.transfer(steps_since_check);
        c.transfer(summary.n_mesh_changes);
        c.transfer(summary.n_dofs);
      }
    unsigned int n_dofs = disc.dof_handler.n_dofs();
    c.transfer(n_dofs);
    if (c.loading())
      {
        if (n_dofs != disc.dof_handler.n_dofs())
          throw InputError("--resume: the checkpoint has " + std::to_string(n_dofs) +
                           " dofs, the scene " + std::to_string(disc.dof_handler.n_dofs()));
      }

    c.transfer(s.stage);
    c.transfer(s.control);
    c.transfer(s.bracketing_snap);
    c.transfer(s.peel_rate);
    c.transfer(s.cuts);
    c.transfer(s.failures);

    c.transfer(u);
    c.transfer(velocity);
    c.transfer(residual_raw);
    c.transfer(level);
    c.transfer(grip_reaction);
    if (friction)
      {
        c.transfer(friction->history.anchor);
        c.transfer(friction->history.traction);
        c.transfer(friction->history.state);
      }
    c.transfer(D_fric);
    c.transfer(W_ext);
    c.transfer(W_visc);
    c.transfer(current_stored_energy);
    c.transfer(converged_Pi_a);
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
  void PeelingProblem<dim>::write_checkpoint(Stepping s)
  {
    TimerOutput::Scope t(timer, "observables and output");
    summary.wall_time = earlier_wall_time + std::chrono::duration<double>(
                                              std::chrono::steady_clock::now() - run_start)
                                              .count();
    Checkpoint c;
    transfer(c, s);
    c.write(prm.output.directory + "/checkpoint.bin");
  }

  template <int dim>
  void PeelingProblem<dim>::finish()
  {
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
    write_summary(prm.output.directory + "/summary.json", summary, prm.json);

    if (!prm.output.verbose)
      return;
    const auto &ev = summary.events;
    std::cout << "\nstatus: " << summary.status;
    if (!summary.message.empty())
      std::cout << " (" << summary.message << ")";
    std::cout << "\n";
    const std::pair<const char *, const std::optional<StepRecord> *> points[] = {
      {"b (peeling starts)", &ev.b},
      {"c (max F_res)", &ev.c},
      {"d (last attached)", &ev.d},
      {"e (detached)", &ev.e}};
    for (const auto &[name, p] : points)
      if (*p)
        std::cout << "  " << std::left << std::setw(20) << name << std::right
                  << "  ubar " << std::setw(10) << (*p)->ubar << " nm  alpha "
                  << std::setw(10) << (*p)->alpha << " deg  F_res " << std::setw(10)
                  << (*p)->F_res << " nN\n";
    if (ev.d)
      std::cout << "  alpha* = " << std::setprecision(8) << ev.alpha_star
                << " deg (change against the previous final step "
                << ev.alpha_star_change << " deg; eigenvalue ratio at d "
                << ev.eigenvalue_ratio_at_d << ")\n"
                << std::setprecision(6);
    std::cout << "  steps " << summary.n_steps << ", Newton iterations "
              << summary.n_newton_iterations << " (+ " << summary.n_failed_iterations
              << " in cut steps, " << summary.n_continuation_iterations
              << " in continuation), step cuts " << summary.n_step_cuts
              << ", jumps " << std::count_if(summary.jumps.begin(), summary.jumps.end(),
                                             [](const Jump &j) { return j.limit_point(); })
              << " (+ " << std::count_if(summary.jumps.begin(), summary.jumps.end(),
                                         [](const Jump &j) { return !j.limit_point(); })
              << " solver failures passed), dofs " << summary.n_dofs << "\n"
              << "  energy balance error " << summary.energy_balance_error << " of W_ext\n";
    if (prm.output.timings)
      {
        std::cout << "  wall time " << summary.wall_time << " s\n";
        const auto calls = timer.get_summary_data(TimerOutput::n_calls);
        for (const auto &[section, seconds] :
             timer.get_summary_data(TimerOutput::total_wall_time))
          std::cout << "    " << std::left << std::setw(28) << section << std::right
                    << std::setw(10) << seconds << " s " << std::setw(8)
                    << calls.at(section) << " calls\n";
      }
    std::cout << "  results in " << prm.output.directory << std::endl;
  }

  template class PeelingProblem<2>;
} // namespace spatula
