#include <spatula/continuation.h>
#include <spatula/interrupt.h>

#include <algorithm>
#include <iostream>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    /// u moved by `length` (max norm) along `mode`, against the residual;
    /// u is left as it is where a residual cannot be evaluated.
    template <int dim>
    void push_downhill(NonlinearProblem<dim>               &system,
                       const typename LoadPath<dim>::Level &next,
                       const Vector<double>                &mode,
                       const double                         length,
                       Vector<double>                      &u)
    {
      Vector<double> R;
      if (!system.constrained_residual(u, R))
        return;
      Vector<double> pushed = u;
      pushed.add(((R * mode) > 0 ? -1. : 1.) * length / mode.linfty_norm(), mode);
      system.constraints().distribute(pushed);
      system.set_grip_values(pushed, next);
      if (system.residual(pushed, R))
        u = pushed;
    }

    /// One pseudo step at viscosity c: Newton from `reference` moved by
    /// `aim`, unheld, if there is one; should that fail, or without one,
    /// from `reference` itself, held as asked.
    template <int dim>
    typename NonlinearProblem<dim>::Attempt
    pseudo_step(NonlinearProblem<dim>               &system,
                const typename LoadPath<dim>::Level &next,
                const Vector<double>                &reference,
                const Vector<double>                *aim,
                const double                         c,
                const bool                           held,
                unsigned int                        &iterations)
    {
      if (aim)
        {
          Vector<double> start = reference;
          start += *aim;
          const auto a = system.solve_from(start, next, c, &reference, 10);
          iterations += a.newton.iterations;
          if (a.newton.converged)
            return a;
        }
      const auto a = system.solve_from(reference, next, c, &reference, 10, held);
      iterations += a.newton.iterations;
      return a;
    }
  } // namespace

  template <int dim>
  PseudoTransientContinuation<dim>::PseudoTransientContinuation(const AllParameters      &prm,
                                                                NonlinearProblem<dim>    &system,
                                                                const EnergyBalance<dim> &balance,
                                                                ConvergedState<dim>      &state)
    : prm(prm)
    , system(system)
    , balance(balance)
    , state(state)
  {}

  // A pseudo step that fails is solved again with the pad points held
  // on their branches. Without that, a larger viscosity alone did not
  // pass the limit points at which Types II and III re-attach (60-75
  // deg on the accurate mesh): stick/slip switching made every
  // viscosity fail. The first pseudo step is the exception once it
  // has failed at the initial viscosity: from there on it only looks
  // for a viscosity large enough to start the flow, and the held
  // retries of that search failed as well, at 60-130 iterations each
  // (Type I, 30 deg, 2 nm refinement band: at eight viscosities before
  // the one that converged). Should plain Newton find none, the search
  // runs again held, from four times the initial viscosity, where the
  // held solve had failed. A viscosity below the last one that
  // converged is a probe, solved plain when that one converged plain:
  // its failure only sends the viscosity back up, to where a held
  // solve runs. Failed pseudo steps took half of a pass's iterations
  // (Type I, 30 deg, 2 nm band: 474 of 927), most of them held probes
  // at 15-47 each. Where the last pseudo step converged only held, points are
  // switching, and plain probes failed at every viscosity below it
  // (Type II at 60 deg, accurate preset: the flow stalled).
  // After a pseudo step that converged plain, Newton starts the next from
  // that state moved as far again as the viscosity aims to move it
  // (overdamped, the move goes as 1/c), unheld; should that fail, from the
  // last state as above, which is what a pseudo step converged from
  // before. With no such fall-back, four suite runs failed or changed
  // (doc/performance.md).
  template <int dim>
  bool PseudoTransientContinuation<dim>::pass(const Level          &next,
                                              const Vector<double> &unstable_mode,
                                              Jump                 &jump,
                                              Attempt              &end,
                                              Candidate            &c_end,
                                              unsigned int         &iterations)
  {
    system.set_damping();
    const auto    &cp = prm.continuation;
    double         c  = cp.initial_viscosity;
    const double   w  = prm.geometry.width;
    Vector<double> reference = state.u;
    system.set_grip_values(reference, next);
    const double pseudo_length =
      cp.pseudo_step_length * prm.geometry.length / prm.mesh.cells_along_length;

    // Past a limit point the strip sits near a saddle, from which pseudo time
    // escapes only slowly; start it off along the softest mode, downhill.
    if (jump.limit_point())
      push_downhill(system, next, unstable_mode, cp.initial_push * pseudo_length, reference);
    const unsigned int n = state.u.size();
    Vector<double>     f_previous(n), f_now(n), du(n), move(n);
    unsigned int       since_try = 0;
    double             farthest = 0., failed_at = 0., stride = pseudo_length;
    double             converged_at = 0.;
    bool               started = false, searched = false, switching = false, aimed = false;

    for (jump.pseudo_steps = 0; jump.pseudo_steps < cp.max_pseudo_steps; ++jump.pseudo_steps)
      {
        // A signal must not wait for hundreds of pseudo steps.
        if (interrupt::requested)
          return false;
        // Which solves are held, and why: above the function.
        const bool probe = c < converged_at && !switching;
        const bool held  = !probe && (started || searched || c == cp.initial_viscosity);
        const Attempt a =
          pseudo_step(system, next, reference, aimed ? &move : nullptr, c, held, iterations);
        if (!a.newton.converged)
          {
            aimed     = false;
            failed_at = c;
            c *= 4.;
            if (c > 1e6 * cp.initial_viscosity)
              {
                if (started || searched)
                  return false;
                searched  = true;
                c         = 4. * cp.initial_viscosity;
                failed_at = cp.initial_viscosity;
              }
            continue;
          }
        started = true;
        converged_at = c;
        switching    = a.settled;
        const auto &D = system.viscous_diagonal();
        for (unsigned int i = 0; i < n; ++i)
          f_now(i) = c * D(i) * (a.u(i) - reference(i));
        du = a.u;
        du -= state.u;
        jump.viscous_work += w * 0.5 * ((f_previous * du) + (f_now * du));
        move = a.u;
        move -= reference;
        const Candidate now = balance.judge(a.u);
        balance.advance(state, a.u, next, now, true);
        f_previous         = f_now;
        reference          = a.u;
        const double moved = du.linfty_norm();

        // The viscosity sets how far a pseudo step moves: aim at a fixed
        // stride, so that slow creep speeds up and the snap itself is
        // resolved; its share of the tangent keeps the viscous problem
        // well posed where the strip is unstable. Once no pad point is in
        // contact, what is left is the spring-back of the strip; a soft one (E / 100,
        // stretched threefold) springs back hundreds of nm, so the stride
        // doubles each pseudo step from then on. Below a viscosity that
        // just failed it would fail again; that memory fades as the strip
        // moves on.
        farthest = std::max(farthest, moved);
        const bool free = now.contact_length == 0.;
        stride          = free ? std::min(2. * stride, 64. * pseudo_length) : pseudo_length;
        const double c_before = c;
        c        = std::max(c * std::clamp(moved / stride, 0.1, 4.), 2. * failed_at);
        failed_at *= 0.5;
        move *= c_before / c;
        aimed = !switching;
        // A line after the first pseudo step says that a continuation runs
        // (and lets a test signal one in the middle), then one every 25.
        if (prm.output.verbose && (jump.pseudo_steps == 0 || (jump.pseudo_steps + 1) % 25 == 0))
          std::cout << "      continuation towards ubar " << next.ubar << ": pseudo step "
                    << jump.pseudo_steps + 1 << ", viscosity " << c << ", moved " << moved
                    << " nm" << (free ? ", no contact left" : "") << std::endl;

        // Plain Newton once the strip has come to rest, or now and then, or
        // at every pseudo step once nothing touches the substrate (what is
        // left is the spring-back of a free strip). Its solution is the
        // landing only within a stride of the flow: from a state in flight
        // Newton can reach another equilibrium than the one the flow would.
        // Past a limit point the strip leaves the saddle slowly, so there it
        // is at rest only once it has gone somewhere; past any other
        // instability (a pad point leaving the contact) it may land within
        // a fraction of a stride.
        const bool at_rest = moved < 1e-2 * pseudo_length &&
                             (farthest > 0.5 * pseudo_length || !jump.limit_point());
        if (at_rest || free || ++since_try >= 20)
          {
            since_try = 0;
            end       = system.solve_from(reference, next, 0., nullptr, 10);
            iterations += end.newton.iterations;
            du = end.u;
            du -= reference;
            if (end.newton.converged && du.linfty_norm() <= stride)
              {
                du = end.u;
                du -= state.u;
                jump.viscous_work += w * 0.5 * (f_previous * du);
                c_end = balance.judge(end.u);
                return true;
              }
          }
      }
    return false;
  }

  template class PseudoTransientContinuation<2>;
} // namespace spatula
