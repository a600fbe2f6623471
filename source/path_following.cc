#include <spatula/interrupt.h>
#include <spatula/path_following.h>

#include <cmath>
#include <iostream>
#include <limits>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  ArcLengthTracer<dim>::ArcLengthTracer(const AllParameters      &prm,
                                        NonlinearProblem<dim>    &system,
                                        const EnergyBalance<dim> &balance,
                                        const Observer<dim>      &observer,
                                        ConvergedState<dim>      &state)
    : prm(prm)
    , system(system)
    , balance(balance)
    , observer(observer)
    , state(state)
  {}

  template <int dim>
  bool ArcLengthTracer<dim>::arc_newton(Vector<double> &v,
                                        Level          &at,
                                        const double    ds,
                                        unsigned int   &it)
  {
    // The Newton correction of the bordered system comes from two solves
    // with the displacement-controlled tangent (du = a + dl w), which is
    // singular only at the turning point itself, not on the steps around it.
    Vector<double> R, a, w, du;
    for (it = 0; it <= prm.solver.max_newton_iterations; ++it)
      {
        if (!system.constrained_residual(v, R))
          return false;
        du = v;
        du -= state.u;
        const double f = (du * du) / (ds * ds) - 1.;
        if (R.linfty_norm() <= prm.solver.residual_tolerance && std::abs(f) < 1e-8)
          return true;
        system.factorize_tangent(v, at);
        a = R;
        a *= -1.;
        system.solve_tangent(a, true);
        w = system.load_term();
        system.solve_tangent(w, true);
        w += system.grip_rate();
        const double dl = -(f * ds * ds + 2. * (du * a)) / (2. * (du * w));
        if (!std::isfinite(dl))
          return false;
        v.add(1., a, dl, w);
        at.ubar += dl;
        system.set_grip_values(v, at);
      }
    return false;
  }

  template <int dim>
  bool ArcLengthTracer<dim>::arc_step(const double    ds,
                                      Vector<double> &v,
                                      Level          &at,
                                      unsigned int   &it,
                                      double         &departure)
  {
    double sign;
    if (frozen)
      // One smooth problem: its tangent turns continuously, also where the
      // branch turns back towards more contact, so forward is the side of
      // the last step (in the pull and the displacement together).
      sign = last_move.size() == 0 || (state.velocity * last_move) + last_pull >= 0. ? 1. : -1.;
    else
      {
        // Forward is where the peel front advances: along the tangent,
        // the way in which the adhesion energy rises. (Which way the last
        // step went is no guide: at the turning point the friction states
        // change, and with them the tangent, which can then point back
        // onto the unloading path with its reversed friction.)
        const auto adhesion_energy_along = [&](const double along) {
          Vector<double> x = state.u;
          x.add(along, state.velocity);
          return balance.adhesion_energy(system.pad_positions(x));
        };
        const double eps = 1e-3 * ds / state.velocity.l2_norm();
        sign = adhesion_energy_along(eps) < adhesion_energy_along(-eps) ? -1. : 1.;
      }
    const double scale = sign * ds / state.velocity.l2_norm();
    at                 = state.level;
    at.ubar += scale;
    v = state.u;
    v.add(scale, state.velocity);
    system.set_grip_values(v, at);
    const Vector<double> predicted    = v;
    const Level          predicted_at = at;

    it             = 0;
    bool converged = arc_newton(v, at, ds, it);
    // As in displacement control: stick/slip switching can make Newton
    // cycle (not with the branches frozen).
    if (!converged && !frozen)
      {
        v                  = predicted;
        at                 = predicted_at;
        unsigned int spent = 0;
        converged          = system.settle_branches(v,
                                           [&](Vector<double> &x) {
                                             const bool ok = arc_newton(x, at, ds, spent);
                                             it += spent;
                                             return ok;
                                           }) &&
                    arc_newton(v, at, ds, spent);
        it += spent;
      }
    // The arc |u - u_n| = ds meets the branch behind the state too;
    // Newton from a predictor that stick/slip switching has made poor
    // can end there, on the way back (Type I at 60 deg: 28 steps in
    // which the pull rose again and Pi_a fell, 14 iterations each).
    // Only a point ahead, on the predictor's side, is the next one.
    if (!converged)
      return false;
    Vector<double> off = v, along = predicted;
    off -= predicted;
    along -= state.u;
    // How far Newton went from the predictor, against how far the
    // predictor went (as in displacement control).
    departure = off.l2_norm() / along.l2_norm();
    // off + along is the move from the state.
    return (off * along) + (along * along) > 0.;
  }

  template <int dim>
  void ArcLengthTracer<dim>::trace(const ConvergedState<dim> &from,
                                   const double               ubar_d,
                                   HistoryWriter             &out)
  {
    const auto &pf = prm.path_following;
    state          = from;
    StepRecord r   = observer.observe(state);
    r.step         = 0;
    out.write(r);
    frozen = pf.friction == Parameters::PathFollowing::Friction::frozen &&
             system.freeze_branches(state.u);
    // However the trace ends, the run goes on with the friction law free.
    struct Release
    {
      NonlinearProblem<dim> &system;
      ~Release()
      {
        system.release_branches();
      }
    } release{system};
    last_move.reinit(0);
    last_pull = 0.;
    system.factorize_tangent(state.u, state.level);
    system.tangent_velocity(state.velocity);

    double         ds     = pf.arc_step * state.velocity.l2_norm();
    const double   ds_max = 20. * ds, ds_min = 1e-4 * ds;
    Vector<double> v;
    unsigned int   steps = 0, iterations = 0;
    double         last_departure = std::numeric_limits<double>::infinity();
    StepRecord     turning = r;
    std::string    end     = "the step limit";
    while (steps < pf.max_steps)
      {
        if (interrupt::requested)
          {
            end = "a signal";
            break;
          }
        Level        at;
        unsigned int it        = 0;
        double       departure = 0.;
        const bool   converged = arc_step(ds, v, at, it, departure);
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
        const auto c = balance.judge(v);
        last_move    = v;
        last_move -= state.u;
        last_pull = at.ubar - state.level.ubar;
        // Frozen, the anchors stay those of the start too: committing them
        // would let held sticking points slip.
        balance.advance(state, v, at, c, false, !frozen);
        system.factorize_tangent(state.u, state.level);
        system.tangent_velocity(state.velocity);

        r                   = observer.observe(state);
        r.step              = ++steps;
        r.newton_iterations = it;
        r.step_size         = ds;
        out.write(r);
        if (r.ubar > turning.ubar)
          turning = r;
        if (prm.output.verbose && steps % 100 == 0)
          std::cout << "      path following: arc step " << steps << ", ubar " << r.ubar
                    << " nm, alpha " << r.alpha << " deg, F_res " << r.F_res << " nN, contact "
                    << r.contact_length << " nm" << std::endl;
        // The step grows after an easy one, unless Newton had to go farther
        // from the predictor than the step before: the branch bends ahead
        // (the turn, a pad point about to let go), and a longer step could
        // converge onto another branch.
        if (it <= prm.step_control.easy_iterations && departure <= last_departure)
          ds = std::min(ds * prm.step_control.growth_factor, ds_max);
        last_departure = departure;
        // Through the first limit point the branch may come back to more
        // contact after |Pi_a| has been small (a re-attachment), so only a
        // strip with no contact left ends it there.
        if ((c.detached && pf.through != Parameters::PathFollowing::Through::first_limit_point) ||
            c.contact_length == 0.)
          {
            end = "detachment";
            break;
          }
      }
    if (prm.output.verbose)
      std::cout << "      path following from ubar " << from.level.ubar << ": " << steps
                << " arc-length steps (" << iterations << " Newton iterations) to " << end
                << " at ubar " << state.level.ubar << "; turning point at ubar " << turning.ubar
                << " (d at " << ubar_d << "), alpha " << turning.alpha << " deg; branch.csv"
                << std::endl;
  }

  template class ArcLengthTracer<2>;
} // namespace spatula
