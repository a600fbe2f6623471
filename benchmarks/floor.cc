// The floor of a Newton iteration with a direct solver, for a scene: run the
// scene for a few steps (Loading/Maximum displacement, set by the caller), then
// time at the state reached, each repeated, one bulk-only Jacobian, one
// Jacobian with the pad effects, one residual, one UMFPACK numeric
// factorisation and one back-substitution of that Jacobian. Prints one
// "name seconds" line each (median of the repeats). Then the same for the
// Trilinos Amesos KLU solver that deal.II wraps: the copy of
// the matrix into Epetra, one factorisation (symbolic and numeric: the
// wrapper redoes both each time) and one solve, and the largest difference
// of their solution from UMFPACK's relative to its largest entry.
//
//   spatula-floor [--set "Subsection/Entry=value"]... [--threads N] [--repeat K] SCENE.prm

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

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
  // Epetra needs MPI, even on one process.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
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
      const spatula::Assembler<2>   bulk(disc, material, {});
      const spatula::Assembler<2>  &full = problem.assembler();
      dealii::SparseMatrix<double>  K(disc.sparsity_pattern);
      dealii::Vector<double>        R(u.size()), x(u.size());
      spatula::DirectSolver         solver;
      const auto &constraints = problem.newton_constraints();

      const double t_bulk =
        median_time(repeats, [&] { bulk.jacobian(u, constraints, K); });
      const double t_jacobian =
        median_time(repeats, [&] { full.jacobian(u, constraints, K); });
      const double t_residual = median_time(repeats, [&] { full.residual(u, R); });
      solver.factorize(K); // the symbolic analysis, done once per pattern
      const double t_factor = median_time(repeats, [&] { solver.factorize(K); });
      constraints.condense(R);
      const double t_solve = median_time(repeats, [&] {
        x = R;
        solver.solve(x);
      });
      // With UMFPACK's default two steps of iterative refinement: their time
      // and how far the solution moves.
      dealii::Vector<double> x2(u.size());
      const double           t_refined = median_time(repeats, [&] {
        x2 = R;
        solver.solve(x2, true);
      });
      x2 -= x;
      std::cout << "dofs " << u.size() << "\n"
                << "jacobian_bulk " << t_bulk << "\n"
                << "jacobian_full " << t_jacobian << "\n"
                << "residual " << t_residual << "\n"
                << "factorisation " << t_factor << "\n"
                << "back_substitution " << t_solve << "\n"
                << "back_substitution_refined " << t_refined << "\n"
                << "refined_difference " << x2.linfty_norm() / x.linfty_norm() << "\n";

      const dealii::IndexSet all = dealii::complete_index_set(u.size());
      dealii::LinearAlgebra::distributed::Vector<double> b(all, MPI_COMM_WORLD),
        y(all, MPI_COMM_WORLD);
      for (unsigned int i = 0; i < u.size(); ++i)
        b(i) = R(i);
      // Amesos_Mumps is left out: in Debian's Trilinos 13.2 it crashes in its
      // destructor (Amesos_Mumps::Destroy) once it has factorised.
      for (const std::string name : {"Amesos_Klu"})
        {
          dealii::TrilinosWrappers::SparseMatrix Kt;
          const double t_copy = median_time(repeats, [&] { Kt.reinit(K); });
          dealii::SolverControl                  control;
          dealii::TrilinosWrappers::SolverDirect solver(
            control, dealii::TrilinosWrappers::SolverDirect::AdditionalData(false, name));
          const double t_init  = median_time(repeats, [&] { solver.initialize(Kt); });
          const double t_apply = median_time(repeats, [&] { solver.solve(y, b); });
          double       difference = 0.;
          for (unsigned int i = 0; i < u.size(); ++i)
            difference = std::max(difference, std::abs(y(i) - x(i)));
          std::string key = name.substr(7);
          std::transform(key.begin(), key.end(), key.begin(), ::tolower);
          std::cout << key << "_copy " << t_copy << "\n"
                    << key << "_factorisation " << t_init << "\n"
                    << key << "_solve " << t_apply << "\n"
                    << key << "_difference " << difference / x.linfty_norm() << "\n";
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "spatula-floor: error: " << e.what() << std::endl;
      return 2;
    }
}
