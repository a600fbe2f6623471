// The floor of a Newton iteration with a direct solver, for a scene: run the
// scene for a few steps (Loading/Maximum displacement, set by the caller), then
// time at the state reached, each repeated, one bulk-only Jacobian, one
// Jacobian with the pad effects and one residual; then for each direct solver
// (UMFPACK, KLU, MUMPS) one numeric factorisation of that Jacobian and one
// back-substitution, without and with iterative refinement, and how far its
// solution lies from UMFPACK's relative to the largest entry. Prints one
// "name value" line each (seconds: medians of the repeats); "factorisation"
// and "back_substitution" are those of the scene's Solver/Direct solver.
//
//   spatula-floor [--set "Subsection/Entry=value"]... [--threads N] [--repeat K] SCENE.prm

#include <deal.II/base/multithread_info.h>

#include <spatula/assembly.h>
#include <spatula/linear_solver.h>
#include <spatula/parameters.h>
#include <spatula/peeling_problem.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  double median_time(const unsigned int repeats, const std::function<void()> &work)
  {
    std::vector<double> t;
    for (unsigned int k = 0; k < repeats; ++k)
      {
        const auto start = std::chrono::steady_clock::now();
        work();
        t.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  }
} // namespace

int main(int argc, char **argv)
{
  std::vector<std::string> overrides;
  std::string              scene;
  unsigned int             repeats = 9;
  for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--set" && i + 1 < argc)
        overrides.emplace_back(argv[++i]);
      else if (arg == "--threads" && i + 1 < argc)
        dealii::MultithreadInfo::set_thread_limit(std::stoul(argv[++i]));
      else if (arg == "--repeat" && i + 1 < argc)
        repeats = std::max(1ul, std::stoul(argv[++i]));
      else
        scene = arg;
    }
  try
    {
      overrides.emplace_back("Output/Verbose=false");
      overrides.emplace_back("Output/Checkpoint interval=0");
      const auto prm = spatula::AllParameters::read(scene, overrides);

      spatula::PeelingProblem<2> problem(prm);
      problem.run();
      const auto &disc = problem.discretisation();
      const auto &u    = problem.solution();

      const spatula::NeoHookean<2>  material(prm.material.youngs_modulus,
                                            prm.material.poisson_ratio);
      const spatula::PadEffects<2>  none({});
      const spatula::PadHistory     no_history;
      const spatula::Assembler<2>   bulk(disc, material, none);
      const auto                   &system = problem.system();
      dealii::SparseMatrix<double>  K(disc.sparsity_pattern);
      dealii::Vector<double>        R(u.size()), x(u.size());
      const auto &constraints = system.constraints();

      const double t_bulk =
        median_time(repeats, [&] { bulk.jacobian(u, {no_history}, constraints, K); });
      const double t_jacobian = median_time(repeats, [&] { system.jacobian(u, K); });
      const double t_residual = median_time(repeats, [&] { system.residual(u, R); });
      constraints.condense(R);
      std::cout << "dofs " << u.size() << "\n"
                << "jacobian_bulk " << t_bulk << "\n"
                << "jacobian_full " << t_jacobian << "\n"
                << "residual " << t_residual << "\n";

      // Each direct solver on the same matrix: one numeric factorisation
      // (the analysis is done once per pattern, before the timing), one
      // back-substitution, one with two steps of iterative refinement, and
      // how far their solutions lie from UMFPACK's. The scene's own solver
      // is the floor.
      using Kind = spatula::Parameters::DirectSolverKind;
      dealii::Vector<double> reference;
      for (const auto &[kind, key] : {std::pair{Kind::umfpack, "umfpack"},
                                      std::pair{Kind::klu, "klu"},
                                      std::pair{Kind::mumps, "mumps"}})
        {
          const auto solver = spatula::DirectSolver::create(kind, u.size());
          solver->factorize(K);
          const double t_factor = median_time(repeats, [&] { solver->factorize(K); });
          const double t_solve  = median_time(repeats, [&] {
            x = R;
            solver->solve(x);
          });
          dealii::Vector<double> refined(u.size());
          const double           t_refined = median_time(repeats, [&] {
            refined = R;
            solver->solve(refined, true);
          });
          refined -= x;
          if (reference.size() == 0)
            reference = x;
          dealii::Vector<double> difference = x;
          difference -= reference;
          std::cout << key << "_factorisation " << t_factor << "\n"
                    << key << "_solve " << t_solve << "\n"
                    << key << "_solve_refined " << t_refined << "\n"
                    << key << "_refinement_change " << refined.linfty_norm() / x.linfty_norm()
                    << "\n"
                    << key << "_difference " << difference.linfty_norm() / reference.linfty_norm()
                    << "\n";
          if (kind == spatula::DirectSolver::chosen(prm.solver.direct_solver, u.size()))
            std::cout << "factorisation " << t_factor << "\n"
                      << "back_substitution " << t_solve << "\n";
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "spatula-floor: error: " << e.what() << std::endl;
      return 2;
    }
}
