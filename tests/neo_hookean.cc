// The plane-strain neo-Hookean law: stress and tangent against finite
// differences of the energy and the stress, and a homogeneous plane-strain
// stretch against its closed form and its small-strain limit.

#include <spatula/neo_hookean.h>

#include "tests.h"

#include <cmath>
#include <random>

using namespace dealii;
using spatula::NeoHookean;

int main()
{
  const NeoHookean<2> material(2., 0.2);
  testing::check(std::abs(material.mu - 2. / 2.4) < 1e-14 &&
                   std::abs(material.lambda - 2. * material.mu * 0.2 / 0.6) < 1e-14,
                 "Lame constants from E = 2 GPa, nu = 0.2");

  std::mt19937                           random(1);
  std::uniform_real_distribution<double> uniform(-0.4, 0.4);
  double                                 error_P = 0, error_A = 0;
  bool                                   same_P = true;
  for (unsigned int sample = 0; sample < 20; ++sample)
    {
      Tensor<2, 2> F;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          F[i][j] = (i == j ? 1. : 0.) + uniform(random);
      if (determinant(F) < 0.2)
        continue;
      Tensor<2, 2> P;
      Tensor<4, 2> A;
      material.stress_and_tangent(F, P, A);
      Tensor<2, 2> P_alone;
      same_P = same_P && material.stress(F, P_alone) && P_alone == P;
      const double h = 1e-6;
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int L = 0; L < 2; ++L)
          {
            Tensor<2, 2> Fp = F, Fm = F;
            Fp[k][L] += h;
            Fm[k][L] -= h;
            const double dPsi = (material.energy(Fp) - material.energy(Fm)) / (2 * h);
            error_P = std::max(error_P, std::abs(dPsi - P[k][L]) / P.norm());
            const Tensor<2, 2> dP =
              (material.first_piola(Fp) - material.first_piola(Fm)) / (2 * h);
            for (unsigned int i = 0; i < 2; ++i)
              for (unsigned int J = 0; J < 2; ++J)
                error_A = std::max(error_A, std::abs(dP[i][J] - A[i][J][k][L]) / A.norm());
          }
    }
  testing::check(error_P < 1e-8, "P = dPsi/dF to 1e-8 (central differences)", testing::values(error_P));
  testing::check(error_A < 1e-8, "A = dP/dF to 1e-8 (central differences)", testing::values(error_A));
  // The residual takes P alone: it must be the Jacobian's P to the last bit,
  // and refuse an inverted F as the Jacobian does.
  Tensor<2, 2> inverted, P_inverted;
  Tensor<4, 2> A_inverted;
  inverted[0][0] = -1.;
  inverted[1][1] = 1.;
  testing::check(same_P && !material.stress(inverted, P_inverted) &&
                   !material.stress_and_tangent(inverted, P_inverted, A_inverted),
                 "P alone is the P of the tangent bit for bit; J <= 0 refused by both");

  // Uniaxial plane-strain stretch, lateral face free: F = diag(l1, l2) with
  // P_22 = 0, i.e. mu l2^2 + lambda ln(l1 l2) - mu = 0, solved by bisection.
  const auto lateral = [&](const double l1) {
    double a = 0.5, b = 1.5;
    for (unsigned int k = 0; k < 200; ++k)
      {
        const double m = 0.5 * (a + b);
        (material.mu * m * m + material.lambda * std::log(l1 * m) - material.mu > 0 ? b : a) = m;
      }
    return 0.5 * (a + b);
  };
  const double l1 = 1.2, l2 = lateral(l1), J = l1 * l2;
  Tensor<2, 2> F;
  F[0][0] = l1;
  F[1][1] = l2;
  const Tensor<2, 2> P = material.first_piola(F);
  const double       P11 = material.mu * (l1 - 1. / l1) + material.lambda * std::log(J) / l1;
  testing::check(std::abs(P[1][1]) < 1e-12 && std::abs(P[0][0] - P11) < 1e-12,
                 "stretch 1.2: P_11 = mu (l1 - 1/l1) + lambda ln J / l1, P_22 = 0",
                 testing::values(P[0][0], P11, P[1][1]));
  const Tensor<2, 2> sigma = material.cauchy(F);
  testing::check(std::abs(sigma[0][0] - P11 * l1 / J) < 1e-12 &&
                   std::abs(material.out_of_plane_cauchy(F) -
                            material.lambda * std::log(J) / J) < 1e-14,
                 "Cauchy stress sigma = P F^T / J; sigma_33 = lambda ln J / J");

  // Small strain: the plane-strain modulus E/(1-nu^2) and the lateral
  // contraction -nu/(1-nu).
  const double eps = 1e-7, m2 = lateral(1. + eps);
  Tensor<2, 2> Fs;
  Fs[0][0] = 1. + eps;
  Fs[1][1] = m2;
  const double modulus = material.first_piola(Fs)[0][0] / eps;
  testing::check(std::abs(modulus - 2. / (1. - 0.04)) < 1e-5 &&
                   std::abs((m2 - 1.) / eps + 0.2 / 0.8) < 1e-5,
                 "small strain: modulus E/(1-nu^2), lateral strain -nu/(1-nu)",
                 testing::values(modulus, (m2 - 1.) / eps));
}
