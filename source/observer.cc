#include <spatula/observer.h>

#include <cmath>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  Observer<dim>::Observer(const AllParameters       &prm,
                          const Discretisation<dim> &disc,
                          const Assembler<dim>      &assembly,
                          const PadEffects<dim>     &effects)
    : prm(prm)
    , disc(disc)
    , assembly(assembly)
    , effects(effects)
    , contact_gap(effects.contact_gap())
  {}

  template <int dim>
  StepRecord Observer<dim>::observe(const ConvergedState<dim> &s, const Vector<double> &R) const
  {
    const double w = prm.geometry.width;
    StepRecord   r;
    r.ubar     = s.level.ubar;
    r.theta_sh = s.level.theta;

    Tensor<1, dim> F;
    for (unsigned int k = 0; k < disc.grip_dofs.size(); ++k)
      F[disc.grip_dof_component[k]] += R(disc.grip_dofs[k]);
    F *= w;
    r.F_T   = F[0];
    r.F_N   = F[dim - 1];
    r.F_res = F.norm();
    r.alpha = std::atan2(r.F_N, r.F_T) * 180. / M_PI;

    r.Pi_int          = w * assembly.internal_energy(s.u);
    const auto  x     = assembly.pad_positions(s.u);
    const auto &list  = effects.all();
    Tensor<1, dim> F_pad;
    double         slipping = 0.;
    for (unsigned int q = 0; q < x.size(); ++q)
      {
        const double   wq = disc.pad.weight[q];
        Tensor<1, dim> T;
        bool           slips = false;
        for (unsigned int e = 0; e < list.size(); ++e)
          {
            const EffectHistory *h = s.history.of_effect[e].get();
            (list[e]->book() == EnergyBook::adhesion ? r.Pi_a : r.Pi_t) +=
              w * wq * list[e]->energy(q, x[q], h);
            list[e]->observe(q, x[q], h, T, slips);
          }
        F_pad -= w * wq * T;
        if (x[q][dim - 1] < contact_gap)
          {
            r.contact_length += wq;
            if (slips)
              slipping += wq;
          }
      }
    r.F_pad_T       = F_pad[0];
    r.F_pad_N       = F_pad[dim - 1];
    r.slip_fraction = r.contact_length > 0 ? slipping / r.contact_length : 0.;
    r.uPx = disc.corner_P_dof == numbers::invalid_dof_index ? 0. : s.u(disc.corner_P_dof);
    r.D_fric = s.energy.D_fric;
    r.W_ext  = s.energy.W_ext;
    r.W_visc = s.energy.W_visc;
    r.W_mesh = s.energy.W_mesh;
    r.n_dofs = disc.dof_handler.n_dofs();
    return r;
  }

  template <int dim>
  PadField Observer<dim>::pad_field(const ConvergedState<dim> &s) const
  {
    PadField pad;
    pad.x           = assembly.pad_positions(s.u);
    const auto &list = effects.all();
    for (unsigned int e = 0; e < list.size(); ++e)
      list[e]->output(s.history.of_effect[e].get(), pad.x, pad.fields);
    return pad;
  }

  template class Observer<2>;
} // namespace spatula
