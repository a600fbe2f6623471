#ifndef spatula_parameters_h
#define spatula_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <stdexcept>
#include <string>
#include <vector>

/**
 * The scene: one struct per subsection of the .prm file (step-44 style).
 * Every default is the reference study's value (Gouravaraju, Sauer & Gautam,
 * J. Adhesion 2021) in the program's units nm, nN, GPa, aJ and degrees.
 */
namespace spatula
{
  /**
   * Bad input: carries one line that names the entry and its allowed values.
   * main() prints it and exits with status 2.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  namespace Parameters
  {
    struct Geometry
    {
      double length       = 200.;
      double height       = 10.;
      double pad_fraction = 0.75;
      double width        = 330.16;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    struct Material
    {
      double youngs_modulus = 2.;
      double poisson_ratio  = 0.2;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    struct Adhesion
    {
      bool   enabled  = true;
      double hamaker  = 0.1;
      double d0       = 0.4;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    struct Friction
    {
      bool   enabled     = true;
      double coefficient = 0.3;
      double s_cut       = 1.0;
      double penalty     = 200.;
      /// Width in nm below d_cut over which the threshold is blended to 0.
      double cut_off_smoothing = 0.;
      /// Smallest width g_min in nm of the stick region (0: Model EA).
      double minimum_stick_width = 0.;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    enum class LoadingType
    {
      I,
      II,
      III
    };

    enum class RotationCentre
    {
      midpoint,
      corner_R
    };

    struct Loading
    {
      LoadingType    type                 = LoadingType::I;
      double         peeling_angle        = 90.;
      double         shaft_angle          = 0.;
      RotationCentre rotation_centre      = RotationCentre::midpoint;
      double         maximum_displacement = 1000.;

      /// The angle of the pull after the shaft rotation (Type III pulls
      /// along the rotated shaft, Type II vertically).
      double pull_angle() const;
      /// The shaft rotation applied before the pull (zero for Type I).
      double rotation_angle() const;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    struct StepControl
    {
      double       initial_step      = 0.25;
      double       minimum_step      = 1e-4;
      double       maximum_step      = 2.;
      double       growth_factor     = 1.5;
      double       cut_factor        = 0.5;
      unsigned int easy_iterations   = 4;
      double       rotation_step     = 1.;
      double       jump_step         = 1e-2;
      double       jump_energy       = 1e-3;
      double       jump_peel_rate    = 10.;
      /// A converged step whose solution is farther than this from the
      /// predictor, relative to the predictor's move, leapt off the path.
      double       leap_departure    = 3.;
      /// ... or whose tangent velocity is this factor smaller than before.
      double       leap_velocity_drop = 2.;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    struct Mesh
    {
      unsigned int cells_along_length      = 240;
      unsigned int cells_through_height    = 12;
      unsigned int polynomial_degree       = 2;
      unsigned int pad_quadrature_points   = 6;
      bool         adaptive_refinement     = false;
      /// Levels of refinement at the peel front above the coarse mesh.
      unsigned int refinement_levels       = 2;
      /// Reference distance from the cohesive zone refined to the top
      /// level; each further band of this width is one level coarser.
      double       refinement_band         = 4.;
      /// theta of the bulk error estimate; 0 leaves it out.
      double       bulk_refinement_threshold = 0.;
      /// Converged steps between two checks of where the front is.
      unsigned int refinement_interval     = 1;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    enum class Strategy
    {
      newton,
      linesearch
    };

    enum class DirectSolverKind
    {
      automatic,
      umfpack,
      klu,
      mumps
    };

    struct Solver
    {
      Strategy         strategy      = Strategy::newton;
      DirectSolverKind direct_solver = DirectSolverKind::automatic;
      unsigned int max_newton_iterations    = 25;
      double       residual_tolerance       = 1e-9;
      double       step_tolerance           = 1e-12;
      double       divergence_factor        = 1e6;
      unsigned int stagnation_iterations    = 6;
      unsigned int active_set_iterations    = 25;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    /// The operator M of the pseudo-time flow M du/dt = -R(u).
    enum class Damping
    {
      lumped_mass,
      uniform
    };

    struct Continuation
    {
      bool         enabled            = true;
      Damping      damping            = Damping::lumped_mass;
      double       initial_viscosity  = 1e-2;
      double       pseudo_step_length = 0.5;
      double       initial_push       = 0.01;
      unsigned int max_pseudo_steps   = 2000;
      /// An instability ends the load-bearing contact when the force after
      /// it is below this fraction of the force before it.
      double       contact_loss_fraction = 0.5;
      double       detached_fraction  = 0.05;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    /// Arc-length tracing of the equilibrium branch through the snap-off.
    struct PathFollowing
    {
      /// Which instability the branch is traced through.
      enum class Through
      {
        snap_off,
        first_limit_point
      };
      /// What the friction does along the traced branch.
      enum class Friction
      {
        return_map,
        frozen
      };
      bool         enabled        = false;
      Through      through        = Through::snap_off;
      Friction     friction       = Friction::return_map;
      double       start_before_d = 2.;
      double       arc_step       = 0.05;
      unsigned int max_steps      = 3000;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };

    struct Output
    {
      std::string  directory    = "output";
      unsigned int vtu_interval = 10;
      unsigned int checkpoint_interval = 25;
      bool         verbose      = true;
      bool         timings      = true;

      static void declare(dealii::ParameterHandler &prm);
      void        parse(dealii::ParameterHandler &prm);
    };
  } // namespace Parameters

  struct AllParameters
  {
    Parameters::Geometry     geometry;
    Parameters::Material     material;
    Parameters::Adhesion     adhesion;
    Parameters::Friction     friction;
    Parameters::Loading      loading;
    Parameters::StepControl  step_control;
    Parameters::Mesh         mesh;
    Parameters::Solver       solver;
    Parameters::Continuation continuation;
    Parameters::PathFollowing path_following;
    Parameters::Output       output;

    /// The full parameter set as JSON, for summary.json, and in .prm format
    /// without documentation, for the output directory's parameters.prm.
    std::string json, prm_text;
    /// How the program was called (summary.json); not a parameter.
    std::string command_line;

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);

    /// The reference study: every entry at its default.
    static AllParameters defaults();

    /**
     * Read a scene file (may be empty for the defaults), then apply the
     * overrides "Subsection/Entry=value" in order. Throws InputError.
     */
    static AllParameters read(const std::string              &filename,
                              const std::vector<std::string> &overrides = {});
  };

  /**
   * Write every entry with its value and documentation, in .prm format or
   * as JSON ("prm", "json"): the defaults, or those of a scene file (may be
   * empty) with the overrides applied. Throws InputError as read() does.
   */
  void print_parameters(std::ostream                   &out,
                        const std::string              &filename  = "",
                        const std::vector<std::string> &overrides = {},
                        const std::string              &format    = "prm");
} // namespace spatula

#endif
