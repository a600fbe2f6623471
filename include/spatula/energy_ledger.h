#ifndef spatula_energy_ledger_h
#define spatula_energy_ledger_h

#include <vector>

namespace spatula
{
  /**
   * The energy books of a run, in aJ for the full width (model.md §6): the
   * work of the grip W_ext, the friction dissipation D_fric, the work of the
   * continuation's viscosity across instabilities W_visc, the stored energy
   * that mesh changes added W_mesh, and the stored energy (Pi_int + Pi_a +
   * Pi_t) and Pi_a of the converged state. They close as
   *   W_ext + W_mesh = stored - stored_0 + D_fric + W_visc.
   * Every change of the books goes through one of the functions below.
   */
  struct EnergyLedger
  {
    double W_ext  = 0.;
    double D_fric = 0.;
    double W_visc = 0.;
    double W_mesh = 0.;
    double stored = 0.;
    double Pi_a   = 0.;

    /// What a step to a state of stored energy E releases, given the work
    /// W the grip does on the way and the dissipation D: W - (E - stored) - D.
    /// A quasi-static step releases nothing but discretisation error.
    double released(const double W, const double E, const double D) const
    {
      return W - (E - stored) - D;
    }

    /**
     * Book a converged step: the grip's work, term by term over the grip
     * dofs (trapezoidal in the step), the friction dissipation D, and the
     * new state's stored energy E and Pi_a. Across an instability (jump)
     * the energy the step releases is the viscosity's work.
     */
    void book_step(const std::vector<double> &work, const double D, const double E,
                   const double Pi_a_new, const bool jump)
    {
      const double W_before = W_ext, D_before = D_fric;
      for (const double w : work)
        W_ext += w;
      D_fric += D;
      if (jump)
        W_visc += (W_ext - W_before) - (E - stored) - (D_fric - D_before);
      stored = E;
      Pi_a   = Pi_a_new;
    }

    /// The converged state carried to a new mesh has stored energy E there.
    void remeshed(const double E, const double Pi_a_new)
    {
      const double before = stored;
      stored              = E;
      Pi_a                = Pi_a_new;
      W_mesh += stored - before;
    }

    /// What the state gave off since `before` while it settled on a new
    /// mesh belongs to the mesh change, not to a step.
    void settled_since(const EnergyLedger &before)
    {
      W_mesh += (stored - before.stored) + (D_fric - before.D_fric);
    }
  };
} // namespace spatula

#endif
