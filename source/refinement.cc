#include <spatula/refinement.h>

#include <algorithm>
#include <cmath>

namespace spatula
{
  using namespace dealii;

  template <int dim>
  FrontRefinement<dim>::FrontRefinement(const Parameters::Mesh &mesh, const AdhesionLaw &law)
    : levels(mesh.refinement_levels)
    , band(mesh.refinement_band)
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
                                     const double lead) const
  {
    if (zone.empty())
      return 0;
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
    const double distance = std::max(0., std::hypot(dx, y0 - d_eq) - lead);
    const double bands    = std::floor(distance / band);
    return bands >= levels ? 0 : levels - static_cast<unsigned int>(bands);
  }

  template <int dim>
  bool FrontRefinement<dim>::needs_change(const Triangulation<dim> &tria,
                                          const std::vector<double> &zone) const
  {
    for (const auto &cell : tria.active_cell_iterators())
      if (static_cast<unsigned int>(cell->level()) < target_level(cell, zone, 0.))
        return true;
    return false;
  }

  template <int dim>
  bool FrontRefinement<dim>::flag(Triangulation<dim> &tria, const std::vector<double> &zone) const
  {
    if (zone.empty())
      return false;
    for (const auto &cell : tria.active_cell_iterators())
      {
        cell->clear_refine_flag();
        cell->clear_coarsen_flag();
        const unsigned int target = target_level(cell, zone, 0.5 * band);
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
