#ifndef spatula_newton_solver_h
#define spatula_newton_solver_h

#include <deal.II/lac/vector.h>

#include <spatula/parameters.h>

#include <functional>
#include <string>
#include <vector>

namespace spatula
{
  /**
   * One nonlinear solve F(u) = 0 by SUNDIALS KINSOL with a user Jacobian.
   * KINSOL in deal.II 9.4 returns the last iterate silently when it fails
   * (Release builds), so this class judges convergence itself: the residual
   * is recomputed after KINSOL returns and compared with the tolerance.
   */
  class NewtonSolver
  {
  public:
    /// The system, as callbacks. Each returns false where F is undefined
    /// (an inverted element, a point below the substrate).
    struct System
    {
      /// F(u), with zero rows at constrained dofs. Must have no side effects.
      std::function<bool(const dealii::Vector<double> &u, dealii::Vector<double> &F)>
        residual;
      /// Assemble and factorise the Jacobian at u.
      std::function<bool(const dealii::Vector<double> &u)> setup_jacobian;
      /// Overwrite rhs with J^{-1} rhs (constraints distributed).
      std::function<void(dealii::Vector<double> &rhs)> solve_jacobian;
    };

    struct Result
    {
      bool                converged = false;
      unsigned int        iterations = 0;
      unsigned int        jacobian_setups = 0;
      double              residual_norm = 0.;
      /// max-norm of F at the start of each Newton iteration, then at the end
      std::vector<double> residual_history;
      std::string         message;
    };

    explicit NewtonSolver(const Parameters::Solver &prm);

    /// Solve from the initial guess u; max_iterations = 0 takes the
    /// parameter's limit. With `stagnation`, a solve whose residual is
    /// still above its first one after Solver/Stagnation iterations ends.
    Result solve(const System           &system,
                 dealii::Vector<double> &u,
                 const unsigned int      max_iterations = 0,
                 const bool              stagnation     = true) const;

  private:
    const Parameters::Solver prm;
  };
} // namespace spatula

#endif
