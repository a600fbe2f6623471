#include <spatula/load_path.h>

#include <cmath>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    constexpr double degree = M_PI / 180.;
  }

  template <int dim>
  LoadPath<dim>::LoadPath(const AllParameters &prm, const double d_eq)
    : rotation_angle(prm.loading.rotation_angle())
    , maximum_displacement(prm.loading.maximum_displacement)
    , centre(prm.geometry.length,
             d_eq + (prm.loading.rotation_centre == Parameters::RotationCentre::midpoint ?
                       0.5 * prm.geometry.height :
                       0.))
  {
    const double a    = prm.loading.pull_angle() * degree;
    pull_direction[0] = std::cos(a);
    pull_direction[1] = std::sin(a);
  }

  template <int dim>
  std::vector<typename LoadPath<dim>::Stage> LoadPath<dim>::stages() const
  {
    if (rotation_angle > 0)
      return {Stage::rotate, Stage::pull};
    return {Stage::pull};
  }

  template <int dim>
  double LoadPath<dim>::end_of(const Stage stage) const
  {
    return stage == Stage::rotate ? rotation_angle : maximum_displacement;
  }

  template <int dim>
  typename LoadPath<dim>::Level LoadPath<dim>::advanced(const Level &level,
                                                         const double ds) const
  {
    Level next = level;
    if (level.stage == Stage::rotate)
      next.theta += ds;
    else
      next.ubar += ds;
    return next;
  }

  template <int dim>
  Tensor<1, dim> LoadPath<dim>::displacement(const Point<dim> &X, const Level &level) const
  {
    const double   c = std::cos(level.theta * degree), s = std::sin(level.theta * degree);
    const Tensor<1, dim> r = X - centre;
    Tensor<1, dim> u;
    u[0] = (c - 1.) * r[0] - s * r[1];
    u[1] = s * r[0] + (c - 1.) * r[1];
    return u + level.ubar * pull_direction;
  }

  template <int dim>
  Tensor<1, dim> LoadPath<dim>::rate(const Point<dim> &X, const Level &level) const
  {
    if (level.stage == Stage::pull)
      return pull_direction;
    const double c = std::cos(level.theta * degree), s = std::sin(level.theta * degree);
    const Tensor<1, dim> r = X - centre;
    Tensor<1, dim>       v;
    v[0] = (-s * r[0] - c * r[1]) * degree;
    v[1] = (c * r[0] - s * r[1]) * degree;
    return v;
  }

  template class LoadPath<2>;
} // namespace spatula
