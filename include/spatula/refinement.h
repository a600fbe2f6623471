#ifndef spatula_refinement_h
#define spatula_refinement_h

#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <spatula/adhesion_law.h>
#include <spatula/parameters.h>

#include <vector>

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
     * The level a cell should have for this zone, with the bands measured
     * from `lead` nm beyond it.
     */
    unsigned int target_level(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                              const std::vector<double> &zone,
                              const double               lead) const;

    /// Some cell is coarser than its target: the front has come within a
    /// band of where the mesh was last made fine for it.
    bool needs_change(const dealii::Triangulation<dim> &tria,
                      const std::vector<double>        &zone) const;

    /**
     * Flag the active cells for one round of refinement and coarsening
     * towards their target levels with a lead of half a band, so that the
     * front can move that far before the mesh must change again.
     * One level per round; returns false if no flag is left after deal.II's
     * smoothing.
     */
    bool flag(dealii::Triangulation<dim> &tria, const std::vector<double> &zone) const;

    const unsigned int levels;

  private:
    const double band;
    const double threshold; ///< |T_n| that bounds the cohesive zone
    const double d_eq;
    const AdhesionLaw law;
  };
} // namespace spatula

#endif
