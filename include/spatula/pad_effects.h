#ifndef spatula_pad_effects_h
#define spatula_pad_effects_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <spatula/adhesion_law.h>
#include <spatula/contact_history.h>
#include <spatula/friction_law.h>

#include <vector>

namespace spatula
{
  /**
   * A physical effect acting on the pad points: a traction per unit reference
   * area on the strip as a function of the current position x of the point
   * (the substrate is the plane x_{dim-1} = 0). Each effect a scene switches
   * on is one object; an effect that is off does not exist.
   */
  template <int dim>
  class PadEffect
  {
  public:
    virtual ~PadEffect() = default;

    /// Add the traction T and its derivative dT/dx at pad point q. Returns
    /// false where the position is inadmissible.
    virtual bool add_traction(const unsigned int        q,
                              const dealii::Point<dim> &x,
                              dealii::Tensor<1, dim>   &T,
                              dealii::Tensor<2, dim>   &dT_dx) const = 0;

    /// Energy per unit reference area stored in the effect at point q.
    virtual double energy(const unsigned int q, const dealii::Point<dim> &x) const = 0;
  };

  /// Van der Waals adhesion, conservative: T = T_n(d) e_n, energy phi(d).
  template <int dim>
  class AdhesionEffect : public PadEffect<dim>
  {
  public:
    explicit AdhesionEffect(const AdhesionLaw &law)
      : law(law)
    {}

    bool add_traction(const unsigned int,
                      const dealii::Point<dim> &x,
                      dealii::Tensor<1, dim>   &T,
                      dealii::Tensor<2, dim>   &dT_dx) const override
    {
      const double d = x[dim - 1];
      if (!(d > 0.))
        return false;
      T[dim - 1] += law.traction(d);
      dT_dx[dim - 1][dim - 1] += law.stiffness(d);
      return true;
    }

    double energy(const unsigned int, const dealii::Point<dim> &x) const override
    {
      return law.potential(x[dim - 1]);
    }

    const AdhesionLaw law;
  };

  /**
   * Adhesive friction, Model EA: the tangential traction of the return map
   * against the committed anchors. Its energy is that of the penalty spring,
   * T_t^2 / (2 k), k = eps_t unless the minimum stick width lowers it; it is
   * the same before and after the commit.
   */
  template <int dim>
  class FrictionEffect : public PadEffect<dim>
  {
  public:
    FrictionEffect(const FrictionLaw &law, const std::vector<double> &reference_x)
      : law(law)
      , history(reference_x)
    {}

    bool add_traction(const unsigned int        q,
                      const dealii::Point<dim> &x,
                      dealii::Tensor<1, dim>   &T,
                      dealii::Tensor<2, dim>   &dT_dx) const override
    {
      const double g = x[0] - history.anchor[q];
      const auto   r = held.empty() ?
                         law.evaluate(g, x[dim - 1]) :
                         law.evaluate_on_branch(g, x[dim - 1], held[q].state, held[q].direction);
      T[0] += r.traction;
      dT_dx[0][0] += r.d_dxi;
      dT_dx[0][dim - 1] += r.d_dd;
      return true;
    }

    double energy(const unsigned int q, const dealii::Point<dim> &x) const override
    {
      return FrictionLaw::spring_energy(law.evaluate(x[0] - history.anchor[q], x[dim - 1]));
    }

    /// The state of the return map at every pad point.
    struct Branch
    {
      ContactState state;
      double       direction; ///< sign of g when slipping
    };

    std::vector<Branch> branches(const std::vector<dealii::Point<dim>> &x) const
    {
      std::vector<Branch> b(x.size());
      for (unsigned int q = 0; q < x.size(); ++q)
        {
          const double g = x[q][0] - history.anchor[q];
          b[q]           = {law.evaluate(g, x[q][dim - 1]).state, g > 0 ? 1. : -1.};
        }
      return b;
    }

    /// Hold every point on the given branch (empty: the return map decides).
    void hold(const std::vector<Branch> &b)
    {
      held = b;
    }

    const FrictionLaw law;
    ContactHistory    history;

  private:
    std::vector<Branch> held;
  };
} // namespace spatula

#endif
