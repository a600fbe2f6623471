#include <spatula/energy_balance.h>

#include <cmath>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  EnergyBalance<dim>::EnergyBalance(const AllParameters       &prm,
                                    const Discretisation<dim> &disc,
                                    const Assembler<dim>      &assembly,
                                    const PadEffects<dim>     &effects,
                                    const ConvergedState<dim> &state,
                                    TimerOutput               &timer)
    : prm(prm)
    , disc(disc)
    , assembly(assembly)
    , effects(effects)
    , state(state)
    , timer(timer)
    , has_adhesion(prm.adhesion.enabled)
    , Pi_a0(adhesion_energy(assembly.pad_positions(Vector<double>(disc.dof_handler.n_dofs()))))
  {}

  template <int dim>
  double EnergyBalance<dim>::stored_energy(const Vector<double> &v) const
  {
    const double w    = prm.geometry.width;
    double       E    = assembly.internal_energy(v);
    const auto  &list = effects.all();
    if (!list.empty())
      {
        const auto x = assembly.pad_positions(v);
        for (unsigned int q = 0; q < x.size(); ++q)
          for (unsigned int e = 0; e < list.size(); ++e)
            E += disc.pad.weight[q] * list[e]->energy(q, x[q], state.history.of_effect[e].get());
      }
    return w * E;
  }

  template <int dim>
  double EnergyBalance<dim>::adhesion_energy(const std::vector<Point<dim>> &x) const
  {
    double      Pa   = 0.;
    const auto &list = effects.all();
    for (unsigned int e = 0; e < list.size(); ++e)
      if (list[e]->book() == EnergyBook::adhesion)
        for (unsigned int q = 0; q < x.size(); ++q)
          Pa += prm.geometry.width * disc.pad.weight[q] *
                list[e]->energy(q, x[q], state.history.of_effect[e].get());
    return Pa;
  }

  template <int dim>
  bool EnergyBalance<dim>::detached(const double Pi_a) const
  {
    return has_adhesion && std::abs(Pi_a) < prm.continuation.detached_fraction * std::abs(Pi_a0);
  }

  template <int dim>
  typename EnergyBalance<dim>::Candidate EnergyBalance<dim>::judge(const Vector<double> &v) const
  {
    TimerOutput::Scope t(timer, "observables and output");
    Candidate          c;
    assembly.residual(v, context(), c.residual_raw);
    c.stored_energy = stored_energy(v);

    const double w = prm.geometry.width;
    double       W = 0.;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      {
        const auto i = disc.grip_dofs[k];
        W += w * 0.5 * (state.grip_reaction[k] + c.residual_raw(i)) * (v(i) - state.u(i));
      }
    const auto   x  = assembly.pad_positions(v);
    const double D  = w * effects.dissipation(state.history, x, disc.pad.weight);
    const double Pa = adhesion_energy(x);
    c.released      = state.energy.released(W, c.stored_energy, D);
    c.Pi_a          = Pa;
    c.detached      = detached(Pa);

    Tensor<1, dim> F;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      F[disc.grip_dof_component[k]] += c.residual_raw(disc.grip_dofs[k]);
    c.F_res             = w * F.norm();
    const double gap    = effects.contact_gap();
    for (unsigned int q = 0; q < x.size(); ++q)
      if (x[q][dim - 1] < gap)
        c.contact_length += disc.pad.weight[q];
    return c;
  }

  template <int dim>
  void EnergyBalance<dim>::advance(ConvergedState<dim>  &s,
                                   const Vector<double> &v,
                                   const Level          &next,
                                   const Candidate      &c,
                                   const bool            jump,
                                   const bool            commit) const
  {
    const double        w = prm.geometry.width;
    std::vector<double> work(disc.grip_dofs.size());
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      {
        const auto   i = disc.grip_dofs[k];
        const double r = c.residual_raw(i);
        work[k]        = w * 0.5 * (s.grip_reaction[k] + r) * (v(i) - s.u(i));
        s.grip_reaction[k] = r;
      }
    const double D =
      commit ? w * effects.commit(s.history, assembly.pad_positions(v), disc.pad.weight) : 0.;
    s.energy.book_step(work, D, c.stored_energy, c.Pi_a, jump);
    s.residual_raw = c.residual_raw;
    s.u            = v;
    s.level        = next;
  }

  template class EnergyBalance<2>;
} // namespace spatula
