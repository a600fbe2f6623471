#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/numerics/error_estimator.h>

#include <spatula/refinement.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  FrontRefinement<dim>::FrontRefinement(const Parameters::Mesh &mesh, const AdhesionLaw &law)
    : levels(mesh.refinement_levels)
    , band(mesh.refinement_band)
    , theta(mesh.bulk_refinement_threshold)
    , threshold(0.01 * std::abs(law.traction(law.maximum_attraction_gap())))
    , d_eq(law.equilibrium_gap())
    , law(law)
  {}

  template <int dim>
  std::vector<double>
  FrontRefinement<dim>::cohesive_zone(const std::vector<Point<dim>> &X,
                                      const std::vector<Point<dim>> &x) const
  {
    std::vector<double> zone;
    for (unsigned int q = 0; q < X.size(); ++q)
      if (law.traction(x[q][dim - 1]) < -threshold)
        zone.push_back(X[q][0]);
    std::sort(zone.begin(), zone.end());
    return zone;
  }

  template <int dim>
  unsigned int
  FrontRefinement<dim>::target_level(const typename Triangulation<dim>::cell_iterator &cell,
                                     const std::vector<double>                        &zone,
                                     const std::vector<double>                        &bulk,
                                     const bool ahead) const
  {
    const double       l = bulk.empty() ? 0. : bulk[cell->active_cell_index()] + (ahead ? 0.5 : 0.);
    const unsigned int from_bulk = l <= 0. ? 0 : std::min<unsigned int>(levels, std::ceil(l));
    if (zone.empty())
      return from_bulk;
    // The cells are axis-parallel rectangles of the reference strip.
    double x0 = cell->vertex(0)[0], x1 = x0, y0 = cell->vertex(0)[dim - 1];
    for (const auto v : cell->vertex_indices())
      {
        x0 = std::min(x0, cell->vertex(v)[0]);
        x1 = std::max(x1, cell->vertex(v)[0]);
        y0 = std::min(y0, cell->vertex(v)[dim - 1]);
      }
    // Distance from the rectangle to the nearest zone point on the pad.
    double     dx    = 0.;
    const auto after = std::lower_bound(zone.begin(), zone.end(), x0);
    if (after == zone.end())
      dx = x0 - zone.back();
    else if (*after > x1)
      dx = after == zone.begin() ? *after - x1 : std::min(*after - x1, x0 - *(after - 1));
    const double distance = std::max(0., std::hypot(dx, y0 - d_eq) - (ahead ? 0.5 * band : 0.));
    const double bands    = std::floor(distance / band);
    return std::max(from_bulk,
                    bands >= levels ? 0 : levels - static_cast<unsigned int>(bands));
  }

  template <int dim>
  std::vector<double>
  FrontRefinement<dim>::bulk_levels(const DoFHandler<dim, dim> &dof_handler,
                                    const Vector<double>       &u) const
  {
    if (theta == 0.)
      return {};
    const auto    &tria = dof_handler.get_triangulation();
    Vector<float>  eta(tria.n_active_cells());
    const unsigned p = dof_handler.get_fe().degree;
    KellyErrorEstimator<dim>::estimate(dof_handler, QGauss<dim - 1>(p + 1), {}, u, eta);
    // log2 of eta on the coarse mesh, and the largest among the cells at
    // the top level (or anywhere, before any is).
    std::vector<double> e0(eta.size(), -std::numeric_limits<double>::infinity());
    double              top = e0[0], any = e0[0];
    for (const auto &cell : tria.active_cell_iterators())
      {
        const unsigned int i = cell->active_cell_index();
        if (eta[i] > 0.f)
          e0[i] = std::log2(eta[i]) + (p + 1.) * cell->level();
        any = std::max(any, e0[i]);
        if (static_cast<unsigned int>(cell->level()) == levels)
          top = std::max(top, e0[i]);
      }
    const double worst = std::isfinite(top) ? top : any;
    // At level l a cell's error is e0 - (p+1) l; the worst's is worst - (p+1) levels.
    std::vector<double> target(eta.size(), 0.);
    if (std::isfinite(worst))
      for (unsigned int i = 0; i < e0.size(); ++i)
        target[i] = levels + (e0[i] - worst - std::log2(theta)) / (p + 1.);
    return target;
  }

  template <int dim>
  bool FrontRefinement<dim>::needs_change(const Triangulation<dim> &tria,
                                          const std::vector<double> &zone,
                                          const std::vector<double> &bulk) const
  {
    for (const auto &cell : tria.active_cell_iterators())
      if (static_cast<unsigned int>(cell->level()) < target_level(cell, zone, bulk, false))
        return true;
    return false;
  }

  template <int dim>
  bool FrontRefinement<dim>::flag(Triangulation<dim>              &tria,
                                  const std::vector<double>       &zone,
                                  const std::vector<double>       &bulk) const
  {
    if (zone.empty())
      return false;
    for (const auto &cell : tria.active_cell_iterators())
      {
        cell->clear_refine_flag();
        cell->clear_coarsen_flag();
        const unsigned int target = target_level(cell, zone, bulk, true);
        if (static_cast<unsigned int>(cell->level()) < target)
          cell->set_refine_flag();
        else if (static_cast<unsigned int>(cell->level()) > target)
          cell->set_coarsen_flag();
      }
    tria.prepare_coarsening_and_refinement();
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->refine_flag_set() || cell->coarsen_flag_set())
        return true;
    return false;
  }

  template class FrontRefinement<2>;
} // namespace spatula
