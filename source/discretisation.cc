#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <spatula/discretisation.h>

#include <cmath>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  Discretisation<dim>::Discretisation(const AllParameters &prm, const double d_eq)
    : prm(prm)
    , d_eq(d_eq)
    , fe(FE_Q<dim>(prm.mesh.polynomial_degree), dim)
    , dof_handler(triangulation)
    , cell_quadrature(prm.mesh.polynomial_degree + 1)
    , pad_quadrature(prm.mesh.pad_quadrature_points)
  {
    make_mesh();
    setup_dofs();
  }

  template <int dim>
  void Discretisation<dim>::make_mesh()
  {
    static_assert(dim == 2, "the strip geometry is two-dimensional");
    const auto  &g = prm.geometry;
    const double x_Q = g.pad_fraction * g.length;
    GridGenerator::subdivided_hyper_rectangle(
      triangulation,
      {prm.mesh.cells_along_length, prm.mesh.cells_through_height},
      Point<dim>(0., d_eq),
      Point<dim>(g.length, d_eq + g.height));

    const double tol = 1e-6 * g.length / prm.mesh.cells_along_length;
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const Point<dim> c = face->center();
            if (std::abs(c[0]) < tol)
              face->set_boundary_id(BoundaryId::left);
            else if (std::abs(c[0] - g.length) < tol)
              face->set_boundary_id(BoundaryId::grip);
            else if (std::abs(c[1] - d_eq - g.height) < tol)
              face->set_boundary_id(BoundaryId::top);
            else
              face->set_boundary_id(c[0] < x_Q ? BoundaryId::pad : BoundaryId::shaft);
          }
  }

  template <int dim>
  void Discretisation<dim>::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);

    hanging_node_constraints.clear();
    DoFTools::make_hanging_node_constraints(dof_handler, hanging_node_constraints);
    hanging_node_constraints.close();

    // The pattern must hold the couplings of the Dirichlet dofs too: the
    // load-sensitivity vector of the predictor needs the grip columns.
    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, hanging_node_constraints, true);
    sparsity_pattern.copy_from(dsp);

    collect_pad_points();
    collect_grip_dofs();
  }

  template <int dim>
  void Discretisation<dim>::collect_pad_points()
  {
    pad = PadPoints<dim>();
    pad.points_per_face = pad_quadrature.size();
    pad.first_point_of_cell.assign(triangulation.n_active_cells(),
                                   numbers::invalid_unsigned_int);
    FEFaceValues<dim> face_values(fe,
                                  pad_quadrature,
                                  update_quadrature_points | update_JxW_values);
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() &&
            cell->face(f)->boundary_id() == BoundaryId::pad)
          {
            face_values.reinit(cell, f);
            pad.first_point_of_cell[cell->active_cell_index()] = pad.size();
            for (const unsigned int q : face_values.quadrature_point_indices())
              {
                pad.X.push_back(face_values.quadrature_point(q));
                pad.weight.push_back(face_values.JxW(q));
              }
          }
  }

  template <int dim>
  std::pair<Point<dim>, unsigned int>
  Discretisation<dim>::locate(const types::global_dof_index i) const
  {
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(MappingQ1<dim>(), dof_handler, support);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int k = 0; k < dofs.size(); ++k)
          if (dofs[k] == i)
            return {support[i], fe.system_to_component_index(k).first};
      }
    return {support[i], 0};
  }

  template <int dim>
  void Discretisation<dim>::collect_grip_dofs()
  {
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(MappingQ1<dim>(), dof_handler, support);

    const IndexSet on_grip =
      DoFTools::extract_boundary_dofs(dof_handler, ComponentMask(), {BoundaryId::grip});
    grip_dofs.clear();
    grip_dof_component.clear();
    grip_dof_support.clear();
    std::vector<unsigned int> component(dof_handler.n_dofs());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          component[dofs[i]] = fe.system_to_component_index(i).first;
      }
    for (const auto i : on_grip)
      {
        grip_dofs.push_back(i);
        grip_dof_component.push_back(component[i]);
        grip_dof_support.push_back(support[i]);
      }

    corner_P_dof = numbers::invalid_dof_index;
    const Point<dim> P(0., d_eq);
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const auto v : cell->vertex_indices())
        if (cell->vertex(v).distance(P) < 1e-9 * prm.geometry.length)
          corner_P_dof = cell->vertex_dof_index(v, 0);
  }

  template class Discretisation<2>;
} // namespace spatula
