// The energy books (energy_ledger.h): every way a converged state can move
// (a quasi-static step, a jump across an instability, a mesh change and the
// settling after it) keeps W_ext + W_mesh - (stored - stored_0) - D_fric -
// W_visc equal to what the quasi-static steps released, so the balance of
// history.csv closes exactly when each step releases nothing.

#include <spatula/energy_ledger.h>

#include "tests.h"

#include <cmath>

namespace
{
  double imbalance(const spatula::EnergyLedger &l, const double stored_0)
  {
    return l.W_ext + l.W_mesh - (l.stored - stored_0) - l.D_fric - l.W_visc;
  }
} // namespace

int main()
{
  spatula::EnergyLedger l;
  l.stored           = -1500.;
  l.Pi_a             = -1500.;
  const double E0    = l.stored;
  double       leaked = 0.;

  // A quasi-static step: the grip does 3 aJ in two terms, friction takes
  // 0.5, 2 are stored; it releases 0.5.
  const double released = l.released(3., E0 + 2., 0.5);
  l.book_step({1., 2.}, 0.5, E0 + 2., -1490., false);
  leaked += released;
  testing::check(released == 0.5 && l.W_ext == 3. && l.D_fric == 0.5 && l.W_visc == 0. &&
                   l.stored == E0 + 2. && l.Pi_a == -1490.,
                 "a step books the grip's work term by term, the dissipation and the new "
                 "stored energy and Pi_a",
                 testing::values(released, l.W_ext, l.D_fric, l.W_visc, l.stored, l.Pi_a));
  testing::check(std::abs(imbalance(l, E0) - leaked) < 1e-12,
                 "after it the balance is off by what the step released",
                 testing::values(imbalance(l, E0), leaked));

  // A jump releases 2 aJ more than it stores and dissipates: that is the
  // viscosity's work, and the balance is unchanged by it.
  const double before_jump = imbalance(l, E0);
  l.book_step({4.}, 1., l.stored + 1., -700., true);
  testing::check(l.W_visc == 2. && std::abs(imbalance(l, E0) - before_jump) < 1e-12,
                 "a jump books what it releases as viscous work, the balance unchanged",
                 testing::values(l.W_visc, imbalance(l, E0), before_jump));

  // A mesh change: the carried state stores 0.3 aJ more; then it settles,
  // giving off 0.2 aJ of stored energy into 0.1 of friction.
  l.remeshed(l.stored + 0.3, -699.);
  const double after_change = imbalance(l, E0);
  testing::check(std::abs(l.W_mesh - 0.3) < 1e-12 && std::abs(after_change - before_jump) < 1e-12 &&
                   l.Pi_a == -699.,
                 "a mesh change books the change of stored energy as W_mesh",
                 testing::values(l.W_mesh, after_change, before_jump));
  const spatula::EnergyLedger settling = l;
  l.book_step({0.}, 0.1, l.stored - 0.2, -699.5, false);
  l.settled_since(settling);
  testing::check(std::abs(l.W_mesh - 0.2) < 1e-12 && std::abs(imbalance(l, E0) - before_jump) < 1e-12,
                 "settling on the new mesh is booked to W_mesh too, the balance unchanged",
                 testing::values(l.W_mesh, imbalance(l, E0)));
}
