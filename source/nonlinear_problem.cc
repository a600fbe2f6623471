#include <deal.II/fe/fe_values.h>

#include <spatula/nonlinear_problem.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <random>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  NonlinearProblem<dim>::NonlinearProblem(const AllParameters       &prm,
                                          const Discretisation<dim> &disc,
                                          const Assembler<dim>      &assembly,
                                          const PadEffects<dim>     &effects,
                                          const LoadPath<dim>       &load_path,
                                          const ConvergedState<dim> &state,
                                          TimerOutput               &timer)
    : prm(prm)
    , disc(disc)
    , assembly(assembly)
    , effects(effects)
    , load_path(load_path)
    , state(state)
    , newton(prm.solver)
    , timer(timer)
    , debug(std::getenv("SPATULA_DEBUG") != nullptr)
  {
    setup();
  }

  template <int dim>
  void NonlinearProblem<dim>::setup()
  {
    newton_constraints.clear();
    newton_constraints.merge(disc.hanging_node_constraints);
    for (const auto i : disc.grip_dofs)
      if (!newton_constraints.is_constrained(i))
        newton_constraints.add_line(i);
    newton_constraints.close();
    matrix.reinit(disc.sparsity_pattern);
    // A new solver for a new mesh: its analysis belongs to the old pattern,
    // and the number of unknowns may call for another one.
    direct_solver = DirectSolver::create(prm.solver.direct_solver, disc.dof_handler.n_dofs());

    const unsigned int n = disc.dof_handler.n_dofs();
    g_rate.reinit(n);
    load.reinit(n);
    damping.reinit(n);
  }

  template <int dim>
  void NonlinearProblem<dim>::release_matrix()
  {
    matrix.clear();
  }

  template <int dim>
  void NonlinearProblem<dim>::set_grip_values(Vector<double> &v, const Level &l) const
  {
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      v(disc.grip_dofs[k]) =
        load_path.displacement(disc.grip_dof_support[k], l)[disc.grip_dof_component[k]];
    disc.hanging_node_constraints.distribute(v);
  }

  template <int dim>
  void NonlinearProblem<dim>::compute_grip_rate(const Level &l)
  {
    g_rate = 0;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      g_rate(disc.grip_dofs[k]) =
        load_path.rate(disc.grip_dof_support[k], l)[disc.grip_dof_component[k]];
  }

  template <int dim>
  bool NonlinearProblem<dim>::residual(const Vector<double> &v, Vector<double> &R) const
  {
    TimerOutput::Scope t(timer, "assembly (residual)");
    return assembly.residual(v, context(), R);
  }

  template <int dim>
  bool NonlinearProblem<dim>::constrained_residual(const Vector<double> &v,
                                                   Vector<double>       &R) const
  {
    if (!residual(v, R))
      return false;
    newton_constraints.condense(R);
    return true;
  }

  template <int dim>
  bool NonlinearProblem<dim>::jacobian(const Vector<double> &v, SparseMatrix<double> &K) const
  {
    return assembly.jacobian(v, context(), newton_constraints, K);
  }

  template <int dim>
  void NonlinearProblem<dim>::factorize_tangent(const Vector<double> &at, const Level &l)
  {
    compute_grip_rate(l);
    {
      TimerOutput::Scope t(timer, "assembly (Jacobian)");
      assembly.jacobian(at, context(), newton_constraints, matrix, &g_rate, &load);
    }
    TimerOutput::Scope t(timer, "factorisation");
    direct_solver->factorize(matrix);
  }

  template <int dim>
  void NonlinearProblem<dim>::tangent_velocity(Vector<double> &velocity) const
  {
    TimerOutput::Scope t(timer, "back-substitution");
    velocity = load;
    direct_solver->solve(velocity);
    newton_constraints.distribute(velocity);
    velocity += g_rate;
    disc.hanging_node_constraints.distribute(velocity);
  }

  template <int dim>
  void NonlinearProblem<dim>::solve_tangent(Vector<double> &rhs, const bool refine) const
  {
    TimerOutput::Scope t(timer, "back-substitution");
    direct_solver->solve(rhs, refine);
    newton_constraints.distribute(rhs);
  }

  template <int dim>
  double NonlinearProblem<dim>::smallest_eigenvalue(Vector<double>    *mode,
                                                     const unsigned int iterations,
                                                     const double       tolerance) const
  {
    // Inverse iteration with the factorised tangent; the constrained rows are
    // decoupled, so a start vector without them never sees them.
    TimerOutput::Scope t(timer, "back-substitution");
    const unsigned int n = disc.dof_handler.n_dofs();
    Vector<double>     x(n), y(n);
    if (mode && mode->size() == n && mode->l2_norm() > 0.)
      x = *mode;
    else
      {
        std::mt19937                           random(42);
        std::uniform_real_distribution<double> uniform(-1., 1.);
        for (unsigned int i = 0; i < x.size(); ++i)
          x(i) = newton_constraints.is_constrained(i) ? 0. : uniform(random);
      }
    x /= x.l2_norm();
    double lambda = 0.;
    for (unsigned int k = 0; k < iterations; ++k)
      {
        y = x;
        direct_solver->solve(y);
        for (unsigned int i = 0; i < y.size(); ++i)
          if (newton_constraints.is_constrained(i))
            y(i) = 0.;
        const double next = 1. / (x * y);
        x                 = y;
        x /= y.l2_norm();
        const bool done = k > 3 && std::abs(next - lambda) < tolerance * std::abs(next);
        lambda          = next;
        if (done)
          break;
      }
    if (mode)
      *mode = x;
    return lambda;
  }

  template <int dim>
  Vector<double> NonlinearProblem<dim>::predict(const Level &next, const double ds) const
  {
    Vector<double> start = state.u;
    start.add(ds, state.velocity);
    set_grip_values(start, next);
    return start;
  }

  template <int dim>
  void NonlinearProblem<dim>::set_damping()
  {
    double scale = prm.material.youngs_modulus;
    if (prm.continuation.damping == Parameters::Damping::uniform)
      damping = 1.;
    else
      {
        // Row sums of the mass matrix; hanging nodes pass theirs on to the
        // nodes they hang on.
        damping = 0.;
        FEValues<dim> fv(disc.fe, disc.cell_quadrature, update_values | update_JxW_values);
        std::vector<types::global_dof_index> dofs(disc.fe.n_dofs_per_cell());
        for (const auto &cell : disc.dof_handler.active_cell_iterators())
          {
            fv.reinit(cell);
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              for (const unsigned int q : fv.quadrature_point_indices())
                damping(dofs[i]) += fv.shape_value(i, q) * fv.JxW(q);
          }
        disc.hanging_node_constraints.condense(damping);
        const double h = prm.geometry.length / prm.mesh.cells_along_length;
        scale *= disc.fe.degree * disc.fe.degree / (h * h);
      }
    for (unsigned int i = 0; i < damping.size(); ++i)
      damping(i) = newton_constraints.is_constrained(i) ? 0. : scale * damping(i);
  }

  template <int dim>
  bool NonlinearProblem<dim>::settle_branches(
    Vector<double>                              &v,
    const std::function<bool(Vector<double> &)> &solve_held)
  {
    // Semi-smooth Newton can cycle when pad points switch between stick and
    // slip from one iteration to the next. Then hold every point on its
    // branch, solve that smooth problem, and update the branches from the
    // solution until they no longer change (an active-set iteration).
    const auto same = [](const HeldBranches &a, const HeldBranches &b) {
      for (unsigned int e = 0; e < a.size(); ++e)
        for (unsigned int q = 0; q < a[e].size(); ++q)
          if (a[e][q].state != b[e][q].state ||
              (a[e][q].state == ContactState::slip && a[e][q].direction != b[e][q].direction))
            return false;
      return true;
    };
    HeldBranches branches = effects.branches(state.history, assembly.pad_positions(v));
    if (branches.empty())
      return false;
    std::vector<HeldBranches> tried;
    for (unsigned int k = 0; k < prm.solver.active_set_iterations; ++k)
      {
        held                 = &branches;
        const bool converged = solve_held(v);
        held                 = nullptr;
        if (!converged)
          return false;
        auto now = effects.branches(state.history, assembly.pad_positions(v));
        if (same(now, branches))
          {
            if (debug)
              std::cerr << "  held branches settle after " << k + 1 << " solves" << std::endl;
            return true;
          }
        // Branches held before give the solution they gave then, and the
        // iteration goes round the same cycle again.
        tried.push_back(std::move(branches));
        if (std::any_of(tried.begin(), tried.end(), [&](const auto &b) { return same(now, b); }))
          {
            if (debug)
              std::cerr << "  held branches cycle after " << k + 1 << " solves" << std::endl;
            return false;
          }
        branches = std::move(now);
      }
    return false;
  }

  template <int dim>
  typename NonlinearProblem<dim>::Attempt
  NonlinearProblem<dim>::solve_from(Vector<double>        start,
                                    const Level          &next,
                                    const double          c,
                                    const Vector<double> *reference,
                                    const unsigned int    max_iterations,
                                    const bool            active_set)
  {
    compute_grip_rate(next);
    NewtonSolver::System system;
    system.residual = [&](const Vector<double> &v, Vector<double> &F) {
      if (!constrained_residual(v, F))
        return false;
      if (c > 0)
        for (unsigned int i = 0; i < F.size(); ++i)
          F(i) += c * damping(i) * (v(i) - (*reference)(i));
      return true;
    };
    system.setup_jacobian = [&](const Vector<double> &v) {
      bool ok;
      {
        TimerOutput::Scope t(timer, "assembly (Jacobian)");
        ok = assembly.jacobian(v, context(), newton_constraints, matrix, &g_rate, &load);
        if (c > 0)
          for (unsigned int i = 0; i < v.size(); ++i)
            if (damping(i) != 0.)
              matrix.diag_element(i) += c * damping(i);
      }
      TimerOutput::Scope t(timer, "factorisation");
      direct_solver->factorize(matrix);
      return ok;
    };
    system.solve_jacobian = [&](Vector<double> &rhs) { solve_tangent(rhs, false); };

    Attempt attempt;
    attempt.u      = start;
    attempt.newton = newton.solve(system, attempt.u, max_iterations, c == 0.);

    if (!attempt.newton.converged && active_set)
      {
        Vector<double>       v     = start;
        unsigned int         spent = attempt.newton.iterations;
        NewtonSolver::Result r;
        Vector<double>       F;
        if (settle_branches(v,
                            [&](Vector<double> &x) {
                              r = newton.solve(system, x, max_iterations, c == 0.);
                              spent += r.iterations;
                              return r.converged;
                            }) &&
            system.residual(v, F) && F.linfty_norm() <= prm.solver.residual_tolerance)
          {
            attempt.u                    = v;
            attempt.newton               = r;
            attempt.newton.converged     = true;
            attempt.newton.residual_norm = F.linfty_norm();
            attempt.settled              = true;
          }
        attempt.newton.iterations = spent;
      }
    if (debug)
      {
        std::cerr << "  solve to " << next.parameter() << " viscosity " << c
                  << (attempt.newton.converged ? " converged" : " failed") << " ("
                  << attempt.newton.message << ", " << attempt.newton.iterations
                  << " iterations):";
        for (const double r : attempt.newton.residual_history)
          std::cerr << ' ' << r;
        std::cerr << std::endl;
      }
    return attempt;
  }

  template class NonlinearProblem<2>;
} // namespace spatula
