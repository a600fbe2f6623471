#ifndef spatula_assembly_h
#define spatula_assembly_h

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <spatula/discretisation.h>
#include <spatula/neo_hookean.h>
#include <spatula/pad_effects.h>

#include <vector>

namespace spatula
{
  /**
   * The discrete equilibrium R(u) = f_int(u) - f_pad(u) = 0 per unit depth
   * (total Lagrangian), its Jacobian, and the energies. The bulk is
   * integrated over the cells, the effects only over the pad faces, with
   * their committed histories; cells are processed in parallel by
   * WorkStream.
   */
  template <int dim>
  class Assembler
  {
  public:
    Assembler(const Discretisation<dim> &discretisation,
              const NeoHookean<dim>     &material,
              const PadEffects<dim>     &effects);

    /// R(u) with the shares of hanging nodes moved to the nodes they hang
    /// on, and no other constraints (reactions sit in the grip rows). Returns
    /// false where u is inadmissible (J <= 0, a pad point at d <= 0).
    bool residual(const dealii::Vector<double> &u,
                  const PadContext             &pad,
                  dealii::Vector<double>       &R) const;

    /**
     * The Jacobian dR/du at u, condensed with the given homogeneous
     * constraints. If g is given (a vector that is nonzero only on
     * constrained dofs, the rate of the prescribed displacements), also
     * b = -C^T K g: the load term of the linearised equilibrium K du = b dt.
     */
    bool jacobian(const dealii::Vector<double>            &u,
                  const PadContext                        &pad,
                  const dealii::AffineConstraints<double> &constraints,
                  dealii::SparseMatrix<double>            &K,
                  const dealii::Vector<double>            *g = nullptr,
                  dealii::Vector<double>                  *b = nullptr) const;

    /// Strain energy per unit depth.
    double internal_energy(const dealii::Vector<double> &u) const;

    /// Current positions x = X + u(X) of the pad points.
    std::vector<dealii::Point<dim>> pad_positions(const dealii::Vector<double> &u) const;

  private:
    const Discretisation<dim> &discretisation;
    const NeoHookean<dim>     &material;
    const PadEffects<dim>     &effects;
  };
} // namespace spatula

#endif
