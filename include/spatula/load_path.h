#ifndef spatula_load_path_h
#define spatula_load_path_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <spatula/parameters.h>

#include <vector>

namespace spatula
{
  /**
   * What the grip RS does (model.md §5): an optional rigid rotation by the
   * shaft angle about the midpoint of RS (or R), then a rigid pull by ubar
   * at the pull angle. A load level is the pair (theta, ubar); each stage
   * advances one of them.
   */
  template <int dim>
  class LoadPath
  {
  public:
    enum class Stage
    {
      rotate,
      pull
    };

    struct Level
    {
      Stage  stage = Stage::pull;
      double theta = 0.; ///< shaft rotation so far, degrees
      double ubar  = 0.; ///< pull displacement so far, nm

      /// The parameter that the current stage advances.
      double parameter() const
      {
        return stage == Stage::rotate ? theta : ubar;
      }
    };

    LoadPath(const AllParameters &prm, const double d_eq);

    /// The stages of this scene, in order.
    std::vector<Stage> stages() const;

    /// Where the stage ends (the shaft angle, or the maximum displacement).
    double end_of(const Stage stage) const;

    /// The level after advancing the current stage's parameter by ds.
    Level advanced(const Level &level, const double ds) const;

    /// Prescribed displacement of the grip point X at the given level.
    dealii::Tensor<1, dim> displacement(const dealii::Point<dim> &X,
                                        const Level              &level) const;

    /// Its derivative with respect to the current stage's parameter.
    dealii::Tensor<1, dim> rate(const dealii::Point<dim> &X, const Level &level) const;

  private:
    const double           rotation_angle;
    const double           maximum_displacement;
    const dealii::Point<dim> centre;
    dealii::Tensor<1, dim> pull_direction;
  };
} // namespace spatula

#endif
