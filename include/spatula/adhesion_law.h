#ifndef spatula_adhesion_law_h
#define spatula_adhesion_law_h

#include <cmath>

namespace spatula
{
  /**
   * Coarse-grained Lennard-Jones adhesion of Sauer & Li (model.md §3): the
   * normal traction per unit reference area as a function of the gap d,
   *   T_n(d) = A_H / (2 pi d0^3) [ (1/45)(d0/d)^9 - (1/3)(d0/d)^3 ],
   * positive when it repels. It derives from the potential phi with
   * T_n = -phi'(d). Units: nm, aJ (nN nm), GPa.
   */
  class AdhesionLaw
  {
  public:
    AdhesionLaw(const double hamaker, const double d0)
      : d0(d0)
      , prefactor(hamaker / (2. * M_PI * d0 * d0 * d0))
    {}

    double traction(const double d) const
    {
      const double r3 = std::pow(d0 / d, 3);
      return prefactor * (r3 * r3 * r3 / 45. - r3 / 3.);
    }

    /// dT_n/dd = prefactor / d [ (d0/d)^3 - (1/5)(d0/d)^9 ].
    double stiffness(const double d) const
    {
      const double r3 = std::pow(d0 / d, 3);
      return prefactor / d * (r3 - r3 * r3 * r3 / 5.);
    }

    /// phi(d) = A_H/(2 pi d0^2) [ (1/360)(d0/d)^8 - (1/6)(d0/d)^2 ].
    double potential(const double d) const
    {
      const double r2 = (d0 / d) * (d0 / d);
      const double r8 = r2 * r2 * r2 * r2;
      return prefactor * d0 * (r8 / 360. - r2 / 6.);
    }

    /// Gap at which T_n = 0.
    double equilibrium_gap() const
    {
      return std::pow(15., -1. / 6.) * d0;
    }

    /// Gap of the largest attraction (T_n' = 0).
    double maximum_attraction_gap() const
    {
      return std::pow(5., -1. / 6.) * d0;
    }

    /// w_a = -phi(d_eq), energy per unit area to separate from d_eq.
    double work_of_adhesion() const
    {
      return -potential(equilibrium_gap());
    }

    const double d0;
    const double prefactor;
  };
} // namespace spatula

#endif
