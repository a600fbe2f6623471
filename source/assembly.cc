#include <deal.II/base/work_stream.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/full_matrix.h>

#include <spatula/assembly.h>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    struct Scratch
    {
      Scratch(const FiniteElement<dim> &fe,
              const Quadrature<dim>     &cell_quadrature,
              const Quadrature<dim - 1> &face_quadrature,
              const UpdateFlags          cell_flags)
        : fe_values(fe, cell_quadrature, cell_flags)
        , face_values(fe,
                      face_quadrature,
                      update_values | update_quadrature_points | update_JxW_values)
        , grad_u(cell_quadrature.size())
        , u_face(face_quadrature.size())
        , G(fe.n_dofs_per_cell() * cell_quadrature.size())
        , AG(fe.n_dofs_per_cell() * cell_quadrature.size())
      {}

      Scratch(const Scratch &s)
        : Scratch(s.fe_values.get_fe(),
                  s.fe_values.get_quadrature(),
                  s.face_values.get_quadrature(),
                  s.fe_values.get_update_flags())
      {}

      FEValues<dim>               fe_values;
      FEFaceValues<dim>           face_values;
      std::vector<Tensor<2, dim>> grad_u;
      std::vector<Tensor<1, dim>> u_face;
      /// grad N_j and A : grad N_j JxW of every shape function j (row) at
      /// every quadrature point q (column), G[j * n_q + q].
      std::vector<Tensor<1, dim>> G;
      std::vector<Tensor<2, dim>> AG;
    };

    struct Copy
    {
      explicit Copy(const unsigned int n)
        : K(n, n)
        , R(n)
        , b(n)
        , g(n)
        , dofs(n)
      {}

      FullMatrix<double>                   K;
      Vector<double>                       R;
      Vector<double>                       b;
      Vector<double>                       g;
      std::vector<types::global_dof_index> dofs;
      bool                                 ok    = true;
      bool                                 has_g = false;
    };
  } // namespace

  template <int dim>
  Assembler<dim>::Assembler(const Discretisation<dim> &discretisation,
                            const NeoHookean<dim>     &material,
                            const PadEffects<dim>     &effects)
    : discretisation(discretisation)
    , material(material)
    , effects(effects)
  {}

  /**
   * Bulk and pad contributions of one cell: the local residual, or with
   * want_matrix the local tangent instead.
   */
  template <int dim>
  static void assemble_cell(const typename DoFHandler<dim>::active_cell_iterator &cell,
                            const Discretisation<dim>                 &disc,
                            const NeoHookean<dim>                     &material,
                            const PadEffects<dim>                     &effects,
                            const PadContext                          &pad,
                            const Vector<double>                      &u,
                            const bool                                 want_matrix,
                            Scratch<dim>                              &scratch,
                            Copy                                      &copy)
  {
    const FiniteElement<dim> &fe = disc.fe;
    const unsigned int        n  = fe.n_dofs_per_cell();
    const FEValuesExtractors::Vector displacement(0);

    copy.ok = true;
    if (!want_matrix)
      copy.R = 0;
    cell->get_dof_indices(copy.dofs);

    auto &fv = scratch.fe_values;
    fv.reinit(cell);
    fv[displacement].get_function_gradients(u, scratch.grad_u);

    Tensor<2, dim>     P;
    Tensor<4, dim>     A;
    auto              &G   = scratch.G;
    auto              &AG  = scratch.AG;
    const unsigned int n_q = fv.n_quadrature_points;
    for (const unsigned int q : fv.quadrature_point_indices())
      {
        const Tensor<2, dim> F = unit_symmetric_tensor<dim>() + scratch.grad_u[q];
        if (!(want_matrix ? material.stress_and_tangent(F, P, A) : material.stress(F, P)))
          {
            copy.ok = false;
            return;
          }
        const double JxW = fv.JxW(q);
        if (!want_matrix)
          {
            for (unsigned int i = 0; i < n; ++i)
              {
                const unsigned int ci = fe.system_to_component_index(i).first;
                copy.R(i) += (P[ci] * fv.shape_grad(i, q)) * JxW;
              }
            continue;
          }
        for (unsigned int j = 0; j < n; ++j)
          {
            const unsigned int    cj = fe.system_to_component_index(j).first;
            const Tensor<1, dim> &Gj = fv.shape_grad(j, q);
            G[j * n_q + q]           = Gj;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int J = 0; J < dim; ++J)
                {
                  double s = 0;
                  for (unsigned int L = 0; L < dim; ++L)
                    s += A[i][J][cj][L] * Gj[L];
                  AG[j * n_q + q][i][J] = s * JxW;
                }
          }
      }
    // Each entry summed over the points in a register and written once (the
    // entry-by-point updates were most of an assembly), in the same order
    // as point by point, so to the same bits.
    if (want_matrix)
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int    ci = fe.system_to_component_index(i).first;
          const Tensor<1, dim> *Gi = &G[i * n_q];
          for (unsigned int j = 0; j < n; ++j)
            {
              const Tensor<2, dim> *AGj = &AG[j * n_q];
              double                s   = 0;
              for (unsigned int q = 0; q < n_q; ++q)
                s += Gi[q] * AGj[q][ci];
              copy.K(i, j) = s;
            }
        }

    const unsigned int first = disc.pad.first_point_of_cell[cell->active_cell_index()];
    const auto &list = effects.all();
    if (list.empty() || first == numbers::invalid_unsigned_int)
      return;
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::pad)
        {
          auto &fa = scratch.face_values;
          fa.reinit(cell, f);
          fa[displacement].get_function_values(u, scratch.u_face);
          for (const unsigned int q : fa.quadrature_point_indices())
            {
              const Point<dim> x = fa.quadrature_point(q) + scratch.u_face[q];
              Tensor<1, dim>   T;
              Tensor<2, dim>   dT;
              for (unsigned int e = 0; e < list.size(); ++e)
                {
                  const Branch *held =
                    pad.held && !(*pad.held)[e].empty() ? &(*pad.held)[e][first + q] : nullptr;
                  if (!list[e]->add_traction(
                        first + q, x, pad.history.of_effect[e].get(), held, T, dT))
                    {
                      copy.ok = false;
                      return;
                    }
                }
              const double w = disc.pad.weight[first + q];
              for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  const double       Ni = fa.shape_value(i, q) * w;
                  if (Ni == 0.)
                    continue;
                  if (!want_matrix)
                    copy.R(i) -= Ni * T[ci];
                  else
                    for (unsigned int j = 0; j < n; ++j)
                      {
                        const unsigned int cj = fe.system_to_component_index(j).first;
                        copy.K(i, j) -= Ni * dT[ci][cj] * fa.shape_value(j, q);
                      }
                }
            }
        }
  }

  template <int dim>
  bool Assembler<dim>::residual(const Vector<double> &u,
                                const PadContext     &pad,
                                Vector<double>       &R) const
  {
    R.reinit(discretisation.dof_handler.n_dofs());
    bool ok = true;
    WorkStream::run(
      discretisation.dof_handler.begin_active(),
      discretisation.dof_handler.end(),
      [&](const auto &cell, Scratch<dim> &scratch, Copy &copy) {
        assemble_cell(cell, discretisation, material, effects, pad, u, false, scratch, copy);
      },
      [&](const Copy &copy) {
        ok = ok && copy.ok;
        for (unsigned int i = 0; i < copy.dofs.size(); ++i)
          R(copy.dofs[i]) += copy.R(i);
      },
      Scratch<dim>(discretisation.fe,
                   discretisation.cell_quadrature,
                   discretisation.pad_quadrature,
                   update_gradients | update_JxW_values),
      Copy(discretisation.fe.n_dofs_per_cell()));
    // A hanging node's share goes to the nodes it hangs on, so that the
    // entries of the grip dofs are their reactions even where a refined cell
    // borders the grip.
    discretisation.hanging_node_constraints.condense(R);
    return ok;
  }

  template <int dim>
  bool Assembler<dim>::jacobian(const Vector<double>            &u,
                                const PadContext                &pad,
                                const AffineConstraints<double> &constraints,
                                SparseMatrix<double>            &K,
                                const Vector<double>            *g,
                                Vector<double>                  *b) const
  {
    K = 0;
    if (b)
      b->reinit(discretisation.dof_handler.n_dofs());
    bool ok = true;
    WorkStream::run(
      discretisation.dof_handler.begin_active(),
      discretisation.dof_handler.end(),
      [&](const auto &cell, Scratch<dim> &scratch, Copy &copy) {
        assemble_cell(cell, discretisation, material, effects, pad, u, true, scratch, copy);
        copy.has_g = false;
        if (g && b)
          {
            cell->get_dof_values(*g, copy.g);
            copy.has_g = copy.g.linfty_norm() > 0;
            if (copy.has_g)
              {
                copy.K.vmult(copy.b, copy.g);
                copy.b *= -1.;
              }
          }
      },
      [&](const Copy &copy) {
        ok = ok && copy.ok;
        constraints.distribute_local_to_global(copy.K, copy.dofs, K);
        if (copy.has_g)
          constraints.distribute_local_to_global(copy.b, copy.dofs, *b);
      },
      Scratch<dim>(discretisation.fe,
                   discretisation.cell_quadrature,
                   discretisation.pad_quadrature,
                   update_gradients | update_JxW_values),
      Copy(discretisation.fe.n_dofs_per_cell()));
    return ok;
  }

  template <int dim>
  double Assembler<dim>::internal_energy(const Vector<double> &u) const
  {
    FEValues<dim> fv(discretisation.fe,
                     discretisation.cell_quadrature,
                     update_gradients | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<2, dim>>      grad_u(discretisation.cell_quadrature.size());
    double                           energy = 0;
    for (const auto &cell : discretisation.dof_handler.active_cell_iterators())
      {
        fv.reinit(cell);
        fv[displacement].get_function_gradients(u, grad_u);
        for (const unsigned int q : fv.quadrature_point_indices())
          energy += material.energy(unit_symmetric_tensor<dim>() + grad_u[q]) * fv.JxW(q);
      }
    return energy;
  }

  template <int dim>
  std::vector<Point<dim>> Assembler<dim>::pad_positions(const Vector<double> &u) const
  {
    const auto             &pad = discretisation.pad;
    std::vector<Point<dim>> x(pad.size());
    FEFaceValues<dim>       fa(discretisation.fe, discretisation.pad_quadrature, update_values);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<1, dim>>      u_face(discretisation.pad_quadrature.size());
    for (const auto &cell : discretisation.dof_handler.active_cell_iterators())
      {
        const unsigned int first = pad.first_point_of_cell[cell->active_cell_index()];
        if (first == numbers::invalid_unsigned_int)
          continue;
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::pad)
            {
              fa.reinit(cell, f);
              fa[displacement].get_function_values(u, u_face);
              for (const unsigned int q : fa.quadrature_point_indices())
                x[first + q] = pad.X[first + q] + u_face[q];
            }
      }
    return x;
  }

  template class Assembler<2>;
} // namespace spatula
