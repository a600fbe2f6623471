// The Lennard-Jones adhesion law of model.md §3: its zero, extremum,
// potential and tangent, and the derived constants.

#include <spatula/adhesion_law.h>

#include "tests.h"

#include <cmath>

int main()
{
  const spatula::AdhesionLaw law(0.1, 0.4);
  const double               d_eq = law.equilibrium_gap(), d_max = law.maximum_attraction_gap();

  testing::check(std::abs(d_eq - 0.254709) < 1e-6 && std::abs(d_max - 0.305890) < 1e-6,
                 "d_eq = 0.254709 nm, d_max = 0.305890 nm",
                 testing::values(d_eq, d_max));
  testing::check(std::abs(law.traction(d_eq)) < 1e-14, "T_n(d_eq) = 0",
                 testing::values(law.traction(d_eq)));
  testing::check(std::abs(law.stiffness(d_max)) < 1e-12 &&
                   law.traction(d_max - 1e-3) > law.traction(d_max) &&
                   law.traction(d_max + 1e-3) > law.traction(d_max),
                 "T_n has its minimum (largest attraction) at d_max");
  testing::check(std::abs(law.traction(d_max) + 0.12357) < 1e-5,
                 "T_n(d_max) = -123.57 MPa", testing::values(law.traction(d_max)));
  testing::check(std::abs(law.prefactor - 0.248680) < 1e-6, "A_H / (2 pi d0^3) = 0.248680 GPa",
                 testing::values(law.prefactor));
  testing::check(std::abs(law.work_of_adhesion() - 0.0306648) < 1e-7 &&
                   std::abs(law.work_of_adhesion() -
                            std::pow(15., 1. / 3.) * 0.1 / (16. * M_PI * 0.16)) < 1e-14,
                 "w_a = -phi(d_eq) = 15^(1/3) A_H / (16 pi d0^2) = 0.0306648 nN/nm",
                 testing::values(law.work_of_adhesion()));

  double error_T = 0, error_K = 0;
  for (double d = 0.2; d < 3.; d *= 1.07)
    {
      const double h = 1e-6 * d;
      const double dphi = (law.potential(d + h) - law.potential(d - h)) / (2 * h);
      const double dT   = (law.traction(d + h) - law.traction(d - h)) / (2 * h);
      error_T = std::max(error_T, std::abs(law.traction(d) + dphi) / law.prefactor);
      error_K = std::max(error_K, std::abs(law.stiffness(d) - dT) / (law.prefactor / d));
    }
  testing::check(error_T < 1e-8, "T_n = -phi'(d) for 0.2 < d < 3 nm", testing::values(error_T));
  testing::check(error_K < 1e-8, "stiffness = T_n'(d) for 0.2 < d < 3 nm",
                 testing::values(error_K));
}
