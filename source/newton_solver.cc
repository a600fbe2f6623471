#include <deal.II/sundials/kinsol.h>

#include <spatula/newton_solver.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fcntl.h>
#include <unistd.h>
#include <exception>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    /// Points file descriptor 2 at /dev/null for its lifetime.
    class QuietStderr
    {
    public:
      QuietStderr()
      {
        std::fflush(stderr);
        saved = dup(2);
        const int null = open("/dev/null", O_WRONLY);
        if (saved >= 0 && null >= 0)
          dup2(null, 2);
        if (null >= 0)
          close(null);
      }
      ~QuietStderr()
      {
        std::fflush(stderr);
        if (saved >= 0)
          {
            dup2(saved, 2);
            close(saved);
          }
      }

    private:
      int saved = -1;
    };
    /// After each linear solve KINSOL evaluates the residual once more, at
    /// u + sigma p, to form J p by a difference quotient: deal.II 9.4 gives
    /// its linear solver the type of an iterative one, so KINSOL wants J p
    /// for the forcing term of an inexact solve (the tolerance our direct
    /// solve ignores) and for its line search. The linear model answers
    /// that probe exactly, F(u) + sigma J p with J p the solve's right-hand
    /// side, without an assembly (nearly half the residuals of a run).
    class KinsolProbe
    {
    public:
      void jacobian_at(const Vector<double> &u_now, const Vector<double> &F_now)
      {
        u = u_now;
        F = F_now;
      }

      void solved(const Vector<double> &p_now, const Vector<double> &Jp_now)
      {
        p    = p_now;
        Jp   = Jp_now;
        next = true;
      }

      /// F(u), the residual the probe stands for.
      const Vector<double> &residual() const
      {
        return F;
      }

      /// Whether src is the probe (then dst is its answer).
      bool answer(const Vector<double> &src, Vector<double> &dst)
      {
        if (!next || p.size() != src.size() || u.size() != src.size())
          return false;
        next            = false;
        const double pp = p * p;
        if (!(pp > 0.))
          return false;
        Vector<double> off = src;
        off -= u;
        const double sigma = (off * p) / pp;
        // Only a probe, a perturbation of u near round-off (about 1e-8 of
        // it), never the Newton step itself (sigma = 1, or cut to a length).
        if (!std::isfinite(sigma) || std::abs(sigma - 1.) < 1e-6 ||
            std::abs(sigma) * p.linfty_norm() > 1e-5 * std::max(1., u.linfty_norm()))
          return false;
        // Along p up to the rounding of u + sigma p.
        off.add(-sigma, p);
        if (off.linfty_norm() > 1e-4 * std::abs(sigma) * p.linfty_norm())
          return false;
        dst = F;
        dst.add(sigma, Jp);
        return true;
      }

    private:
      Vector<double> u, F, p, Jp;
      bool           next = false;
    };

    SUNDIALS::KINSOL<Vector<double>>::AdditionalData
    kinsol_data(const Parameters::Solver &prm, const unsigned int max_iterations)
    {
      using Data = SUNDIALS::KINSOL<Vector<double>>::AdditionalData;
      Data data(prm.strategy == Parameters::Strategy::linesearch ? Data::linesearch :
                                                                   Data::newton,
                max_iterations > 0 ? max_iterations : prm.max_newton_iterations,
                prm.residual_tolerance,
                prm.step_tolerance);
      // Full Newton: a fresh Jacobian every iteration.
      data.maximum_setup_calls = 1;
      return data;
    }
  } // namespace

  NewtonSolver::NewtonSolver(const Parameters::Solver &prm)
    : prm(prm)
  {}

  NewtonSolver::Result NewtonSolver::solve(const System &system,
                                           Vector<double> &u,
                                           const unsigned int max_iterations,
                                           const bool stagnation) const
  {
    SUNDIALS::KINSOL<Vector<double>> kinsol(kinsol_data(prm, max_iterations));

    Result result;
    double first_norm = -1.;
    bool   diverged   = false;
    // The residual KINSOL evaluated last; the verdict below is most often
    // at that very state and need not assemble it again.
    Vector<double> last_u, last_F;
    KinsolProbe probe;

    kinsol.reinit_vector = [&](Vector<double> &v) { v.reinit(u.size()); };

    // Exceptions must not unwind through KINSOL's C code.
    kinsol.residual = [&](const Vector<double> &src, Vector<double> &dst) -> int {
      try
        {
          if (diverged)
            return -1;
          // The probe is judged by the residual it stands for, that of u
          // (as close to it as the difference quotient's own state).
          const bool   probed = probe.answer(src, dst);
          if (!probed && !system.residual(src, dst))
            return 1;
          const double norm = (probed ? probe.residual() : dst).linfty_norm();
          if (!std::isfinite(norm))
            return 1;
          if (!probed)
            {
              last_u = src;
              last_F = dst;
            }
          if (first_norm < 0)
            first_norm = norm;
          else if (norm > prm.divergence_factor * std::max(first_norm, prm.residual_tolerance) ||
                   (stagnation && result.jacobian_setups >= prm.stagnation_iterations &&
                    norm > first_norm))
            {
              diverged = true;
              return -1;
            }
          return 0;
        }
      catch (...)
        {
          return -1;
        }
    };

    kinsol.setup_jacobian = [&](const Vector<double> &current_u,
                                const Vector<double> &current_f) -> int {
      try
        {
          result.residual_history.push_back(current_f.linfty_norm());
          ++result.jacobian_setups;
          probe.jacobian_at(current_u, current_f);
          return system.setup_jacobian(current_u) ? 0 : 1;
        }
      catch (...)
        {
          return -1;
        }
    };

    kinsol.solve_with_jacobian =
      [&](const Vector<double> &rhs, Vector<double> &dst, const double) -> int {
      try
        {
          dst = rhs;
          system.solve_jacobian(dst);
          probe.solved(dst, rhs);
          return std::isfinite(dst.linfty_norm()) ? 0 : 1;
        }
      catch (...)
        {
          return -1;
        }
    };

    // KINSOL reports every failed solve on stderr; failures are expected
    // here (the step is cut and retried), so its own report is silenced and
    // the verdict below is what counts.
    {
      const QuietStderr quiet;
      try
        {
          result.iterations = kinsol.solve(u);
        }
      catch (const std::exception &e)
        {
          result.message = e.what();
        }
    }

    // The verdict is ours, not KINSOL's.
    Vector<double> F(u.size());
    const bool     known = last_u.size() == u.size() &&
                       std::equal(u.begin(), u.end(), last_u.begin());
    if (known)
      F = last_F;
    else if (!system.residual(u, F))
      {
        result.converged = false;
        result.residual_norm = std::numeric_limits<double>::infinity();
        if (result.message.empty())
          result.message = "the last iterate is inadmissible";
        return result;
      }
    result.residual_norm = F.linfty_norm();
    result.residual_history.push_back(result.residual_norm);
    result.converged =
      std::isfinite(result.residual_norm) && result.residual_norm <= prm.residual_tolerance;
    if (!result.converged && result.message.empty())
      result.message = diverged ? "diverged" : "no convergence";
    return result;
  }
} // namespace spatula
