#ifndef spatula_refinement_h
#define spatula_refinement_h

#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <deal.II/lac/vector.h>

#include <spatula/adhesion_law.h>
#include <spatula/parameters.h>

#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class DoFHandler;
}

namespace spatula
{
  /**
   * Where the mesh must be fine: at the peel front, whose process zone is a
   * few nm long (model.md §3). The cohesive zone is the set of pad points
   * where the adhesion attracts with at least 1 % of its largest traction;
   * a cell within Refinement band of it (reference configuration) gets the
   * top level, and each further band one level less, down to the coarse
   * mesh. The mesh changes once a cell is coarser than that, and is then
   * made fine half a band further out, so that the front moves about half a
   * band between two changes (a compromise between the cost of the re-solves
   * after a change and that of more fine cells).
   *
   * With Bulk refinement threshold theta > 0, the Kelly estimate of the
   * displacement refines the rest of the strip as well: its per-cell error
   * eta, scaled to the coarse mesh as h^(p+1), is compared with that of the
   * worst cell refined to the top level (the worst cell anywhere while
   * none is), and a cell gets the lowest level at which it is at most theta
   * times that. The estimate is made once per check, on the converged
   * state, and its levels are carried through the rounds of a change. A cell
   * it finds too coarse changes the mesh, which then makes it half a level
   * finer than needed (as the front gets half a band of lead), so that the
   * estimate, which varies a little with the mesh, does not change it back.
   * Like the front's, it acts only while there is a cohesive zone.
   */
  template <int dim>
  class FrontRefinement
  {
  public:
    FrontRefinement(const Parameters::Mesh &mesh, const AdhesionLaw &law);

    /// Reference x of the pad points in the cohesive zone, sorted; empty
    /// before the strip is loaded and after it has let go.
    std::vector<double> cohesive_zone(const std::vector<dealii::Point<dim>> &X,
                                      const std::vector<dealii::Point<dim>> &x) const;

    /**
     * The level a cell should have for this zone and the bulk estimate;
     * `ahead` adds the leads of a mesh change (half a band, half a level).
     */
    unsigned int target_level(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                              const std::vector<double> &zone,
                              const std::vector<double> &bulk,
                              const bool                 ahead) const;

    /// Some cell is coarser than its target: the front has come within a
    /// band of where the mesh was last made fine for it, or the bulk
    /// estimate finds a cell too coarse.
    bool needs_change(const dealii::Triangulation<dim> &tria,
                      const std::vector<double>        &zone,
                      const std::vector<double>        &bulk) const;

    /// The (fractional) levels the bulk estimate asks for by active cell
    /// index, or an empty vector when it is left out.
    std::vector<double> bulk_levels(const dealii::DoFHandler<dim, dim> &dof_handler,
                                    const dealii::Vector<double>       &u) const;

    /**
     * Flag the active cells for one round of refinement and coarsening
     * towards their target levels with a lead of half a band, so that the
     * front can move that far before the mesh must change again.
     * One level per round; returns false if no flag is left after deal.II's
     * smoothing.
     */
    bool flag(dealii::Triangulation<dim>      &tria,
              const std::vector<double>       &zone,
              const std::vector<double>       &bulk) const;

    const unsigned int levels;

  private:
    const double band;
    const double theta;
    const double threshold; ///< |T_n| that bounds the cohesive zone
    const double d_eq;
    const AdhesionLaw law;
  };
} // namespace spatula

#endif
