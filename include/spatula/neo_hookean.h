#ifndef spatula_neo_hookean_h
#define spatula_neo_hookean_h

#include <deal.II/base/tensor.h>

#include <cmath>

namespace spatula
{
  /**
   * Compressible neo-Hookean material (model.md §2):
   *   Psi = mu/2 (tr b - 3) - mu ln J + lambda/2 (ln J)^2.
   * For dim = 2 it is plane strain: F_33 = 1, so tr b = tr(F F^T) + 1 and the
   * out-of-plane stretch adds nothing to J. Everything is a pure function of
   * the deformation gradient F, so it is testable without a mesh.
   */
  template <int dim>
  class NeoHookean
  {
  public:
    NeoHookean(const double youngs_modulus, const double poisson_ratio)
      : mu(youngs_modulus / (2. * (1. + poisson_ratio)))
      , lambda(2. * mu * poisson_ratio / (1. - 2. * poisson_ratio))
    {}

    /// Strain energy per reference volume (per reference area in 2D).
    double energy(const dealii::Tensor<2, dim> &F) const
    {
      const double lnJ = std::log(dealii::determinant(F));
      return 0.5 * mu * (dealii::scalar_product(F, F) + (3 - dim) - 3.) -
             mu * lnJ + 0.5 * lambda * lnJ * lnJ;
    }

    /**
     * First Piola-Kirchhoff stress P = mu F + (lambda ln J - mu) F^{-T}, for
     * the residual; false where J <= 0 (as below). The same operations as in
     * stress_and_tangent, so both give P to the last bit.
     */
    bool stress(const dealii::Tensor<2, dim> &F, dealii::Tensor<2, dim> &P) const
    {
      dealii::Tensor<2, dim> Finv;
      double                 c;
      return stress_parts(F, P, Finv, c);
    }

    /// P of an F with J > 0 (zero otherwise), as a value.
    dealii::Tensor<2, dim> first_piola(const dealii::Tensor<2, dim> &F) const
    {
      dealii::Tensor<2, dim> P;
      stress(F, P);
      return P;
    }

    /**
     * Both P and A = dP/dF, A_iJkL = mu d_ik d_JL + lambda F^-T_iJ F^-T_kL
     * - (lambda ln J - mu) F^-1_Li F^-1_Jk. Returns false where J <= 0, so
     * that Newton can reject an inverted iterate instead of producing NaNs.
     */
    bool stress_and_tangent(const dealii::Tensor<2, dim> &F,
                            dealii::Tensor<2, dim>       &P,
                            dealii::Tensor<4, dim>       &A) const
    {
      dealii::Tensor<2, dim> Finv;
      double                 c;
      if (!stress_parts(F, P, Finv, c))
        return false;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int J_ = 0; J_ < dim; ++J_)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int L = 0; L < dim; ++L)
              A[i][J_][k][L] = (i == k && J_ == L ? mu : 0.) +
                               lambda * Finv[J_][i] * Finv[L][k] -
                               c * Finv[L][i] * Finv[J_][k];
      return true;
    }

    /**
     * Cauchy stress sigma = tau / J with tau = mu (b - I) + lambda ln J I;
     * in plane strain the out-of-plane component is sigma_33 = lambda ln J / J.
     */
    dealii::Tensor<2, dim> cauchy(const dealii::Tensor<2, dim> &F) const
    {
      const double           J   = dealii::determinant(F);
      dealii::Tensor<2, dim> tau = mu * (F * dealii::transpose(F));
      for (unsigned int i = 0; i < dim; ++i)
        tau[i][i] += lambda * std::log(J) - mu;
      return tau / J;
    }

    double out_of_plane_cauchy(const dealii::Tensor<2, dim> &F) const
    {
      const double J = dealii::determinant(F);
      return dim == 2 ? lambda * std::log(J) / J : 0.;
    }

    const double mu;
    const double lambda;

  private:
    /// P, with F^-1 and c = lambda ln J - mu for the tangent.
    bool stress_parts(const dealii::Tensor<2, dim> &F,
                      dealii::Tensor<2, dim>       &P,
                      dealii::Tensor<2, dim>       &Finv,
                      double                       &c) const
    {
      const double J = dealii::determinant(F);
      if (!(J > 0.))
        return false;
      c    = lambda * std::log(J) - mu;
      Finv = dealii::invert(F);
      P    = mu * F + c * dealii::transpose(Finv);
      return true;
    }
  };
} // namespace spatula

#endif
