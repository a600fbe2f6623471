#ifndef spatula_discretisation_h
#define spatula_discretisation_h

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>

#include <deal.II/grid/tria.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <spatula/parameters.h>

#include <vector>

namespace spatula
{
  /// Boundary ids of the strip (model.md §1).
  namespace BoundaryId
  {
    constexpr dealii::types::boundary_id left  = 0; ///< PS' (free)
    constexpr dealii::types::boundary_id grip  = 1; ///< RS, loaded
    constexpr dealii::types::boundary_id top   = 2; ///< free
    constexpr dealii::types::boundary_id pad   = 3; ///< PQ, on the substrate
    constexpr dealii::types::boundary_id shaft = 4; ///< QR, free
  } // namespace BoundaryId

  /**
   * The contact points: the Gauss points of all pad faces, numbered
   * face by face. Everything that lives on the pad (traction, friction
   * anchors, output) is indexed by these numbers. The pad is straight, so a
   * point is identified by its reference position X.
   */
  template <int dim>
  struct PadPoints
  {
    std::vector<dealii::Point<dim>> X;
    /// Reference face measure of each point (no surface stretch, model.md §3).
    std::vector<double> weight;
    /// First point of the pad face of an active cell, or invalid.
    std::vector<unsigned int> first_point_of_cell;
    unsigned int              points_per_face = 0;

    unsigned int size() const
    {
      return X.size();
    }
  };

  /**
   * The mesh of the strip at d_eq <= Y <= d_eq + h, the FESystem of FE_Q(p)
   * displacements, the hanging-node constraints and the sparsity pattern.
   */
  template <int dim>
  class Discretisation
  {
  public:
    Discretisation(const AllParameters &prm, const double d_eq);

    /// Distribute dofs and rebuild everything that depends on them.
    void setup_dofs();

    const AllParameters &prm;
    const double         d_eq;

    dealii::Triangulation<dim>        triangulation;
    const dealii::FESystem<dim>       fe;
    dealii::DoFHandler<dim>           dof_handler;
    const dealii::QGauss<dim>         cell_quadrature;
    const dealii::QGauss<dim - 1>     pad_quadrature;
    dealii::AffineConstraints<double> hanging_node_constraints;
    dealii::SparsityPattern           sparsity_pattern;

    PadPoints<dim> pad;
    /// Dofs on RS, with the reference position of their support point.
    std::vector<dealii::types::global_dof_index> grip_dofs;
    std::vector<unsigned int>                    grip_dof_component;
    std::vector<dealii::Point<dim>>              grip_dof_support;
    /// The x-dof of the corner P (left end of the pad).
    dealii::types::global_dof_index corner_P_dof;

    /// Reference position of a dof's support point and its component, for
    /// diagnostics (rebuilt on every call: failures are rare).
    std::pair<dealii::Point<dim>, unsigned int>
    locate(const dealii::types::global_dof_index i) const;

  private:
    void make_mesh();
    void collect_pad_points();
    void collect_grip_dofs();
  };
} // namespace spatula

#endif
