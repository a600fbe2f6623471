#include <spatula/linear_solver.h>

#include <dmumps_c.h>
#include <klu.h>
#include <mpi.h>
#include <umfpack.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace spatula
{
  bool DirectSolver::adopt(const dealii::SparsityPattern &sp)
  {
    if (&sp == pattern && sp.n_nonzero_elements() == pattern_entries)
      return false;
    const long n = sp.n_rows();
    Ap.assign(n + 1, 0);
    Ai.clear();
    Ai.reserve(sp.n_nonzero_elements());
    destination.resize(sp.n_nonzero_elements());
    std::vector<std::pair<long, std::size_t>> row;
    std::size_t                               position = 0;
    for (long r = 0; r < n; ++r)
      {
        row.clear();
        for (auto it = sp.begin(r); it != sp.end(r); ++it, ++position)
          row.emplace_back(it->column(), position);
        std::sort(row.begin(), row.end());
        for (const auto &[column, p] : row)
          {
            destination[p] = Ai.size();
            Ai.push_back(column);
          }
        Ap[r + 1] = Ai.size();
      }
    Ax.resize(Ai.size());
    free_factors();
    return true;
  }

  void DirectSolver::analyse_pattern(const dealii::SparsityPattern &sp)
  {
    analyse();
    pattern         = &sp;
    pattern_entries = sp.n_nonzero_elements();
  }

  void DirectSolver::factorize(const dealii::SparseMatrix<double> &K)
  {
    const auto &sp    = K.get_sparsity_pattern();
    const bool  fresh = adopt(sp);
    std::size_t p     = 0;
    for (auto it = K.begin(); it != K.end(); ++it, ++p)
      Ax[destination[p]] = it->value();
    // Some analyses (MUMPS's scaling and pivot order) read the values too.
    if (fresh)
      analyse_pattern(sp);
    factorize_numeric();
  }

  namespace
  {
    /// A singular Jacobian still gets a "solution", all NaN, so that Newton
    /// fails on it and the step is cut: that verdict is what counts.
    void poison(dealii::Vector<double> &rhs)
    {
      rhs = std::numeric_limits<double>::quiet_NaN();
    }

    /// UMFPACK (SuiteSparse), multifrontal with BLAS-3 kernels.
    class Umfpack : public DirectSolver
    {
    public:
      Umfpack()
        : control(UMFPACK_CONTROL)
      {
        umfpack_dl_defaults(control.data());
      }
      ~Umfpack() override
      {
        free_factors();
      }

      void solve(dealii::Vector<double> &rhs, const bool refine) const override
      {
        x.resize(rhs.size());
        control[UMFPACK_IRSTEP] = refine ? 2 : 0;
        // The arrays are K^T in compressed columns: K x = b is A^T x = b.
        const int status = umfpack_dl_solve(UMFPACK_At,
                                            Ap.data(),
                                            Ai.data(),
                                            Ax.data(),
                                            x.data(),
                                            rhs.begin(),
                                            numeric,
                                            control.data(),
                                            nullptr);
        if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix)
          throw std::runtime_error("UMFPACK solve failed with status " + std::to_string(status));
        std::copy(x.begin(), x.end(), rhs.begin());
      }

    private:
      void analyse() override
      {
        const long n = Ap.size() - 1;
        const int  status =
          umfpack_dl_symbolic(n, n, Ap.data(), Ai.data(), nullptr, &symbolic, nullptr, nullptr);
        if (status != UMFPACK_OK)
          throw std::runtime_error("UMFPACK symbolic analysis failed with status " +
                                   std::to_string(status));
      }

      void factorize_numeric() override
      {
        if (numeric)
          umfpack_dl_free_numeric(&numeric);
        const int status =
          umfpack_dl_numeric(Ap.data(), Ai.data(), Ax.data(), symbolic, &numeric, nullptr, nullptr);
        if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix)
          throw std::runtime_error("UMFPACK numeric factorisation failed with status " +
                                   std::to_string(status));
      }

      void free_factors() override
      {
        if (numeric)
          umfpack_dl_free_numeric(&numeric);
        if (symbolic)
          umfpack_dl_free_symbolic(&symbolic);
        numeric = symbolic = nullptr;
      }

      void                       *symbolic = nullptr, *numeric = nullptr;
      mutable std::vector<double> control, x;
    };

    /// KLU (SuiteSparse): left-looking sparse LU after a block triangular
    /// form, no dense kernels.
    class Klu : public DirectSolver
    {
    public:
      Klu()
      {
        klu_l_defaults(&common);
        common.halt_if_singular = 0;
      }
      ~Klu() override
      {
        free_factors();
      }

      void solve(dealii::Vector<double> &rhs, const bool refine) const override
      {
        if (singular)
          return poison(rhs);
        if (!refine)
          return back_substitute(rhs);
        const dealii::Vector<double> b = rhs;
        back_substitute(rhs);
        // KLU has no iterative refinement of its own: two steps of it,
        // r = b - K x, x += K^{-1} r.
        for (unsigned int k = 0; k < 2; ++k)
          {
            dealii::Vector<double> r = b;
            for (std::size_t i = 0; i + 1 < Ap.size(); ++i)
              for (long e = Ap[i]; e < Ap[i + 1]; ++e)
                r(i) -= Ax[e] * rhs(Ai[e]);
            back_substitute(r);
            rhs += r;
          }
      }

    private:
      void back_substitute(dealii::Vector<double> &v) const
      {
        // The arrays are K^T in compressed columns: K x = b is A^T x = b.
        if (!klu_l_tsolve(symbolic, numeric, v.size(), 1, v.begin(), &common))
          throw std::runtime_error("KLU solve failed with status " + std::to_string(common.status));
      }

      void analyse() override
      {
        symbolic = klu_l_analyze(Ap.size() - 1, Ap.data(), Ai.data(), &common);
        if (!symbolic)
          throw std::runtime_error("KLU analysis failed with status " +
                                   std::to_string(common.status));
      }

      void factorize_numeric() override
      {
        // The Jacobians of one pattern differ little from one to the next:
        // the pivot order of the last full factorisation serves again
        // (klu_refactor), through load steps too, while the pivots keep
        // their size; once the smallest has fallen a thousandfold against
        // the largest since then, or one is zero, KLU pivots afresh.
        if (numeric && !singular &&
            klu_l_refactor(Ap.data(), Ai.data(), Ax.data(), symbolic, numeric, &common) &&
            common.status == KLU_OK &&
            klu_l_rcond(symbolic, numeric, &common) && common.rcond > 1e-3 * full_rcond)
          return;
        factorize_afresh();
      }

      std::shared_ptr<const std::vector<double>> pivoted_values() const override
      {
        return pivoted;
      }

      void restore_pivots(const dealii::SparseMatrix<double> &K,
                          const std::vector<double>          &values) override
      {
        const auto &sp    = K.get_sparsity_pattern();
        const bool  fresh = adopt(sp);
        if (values.size() != Ax.size())
          throw std::runtime_error("KLU: " + std::to_string(values.size()) +
                                   " pivoted values for a pattern of " +
                                   std::to_string(Ax.size()) + " entries");
        Ax = values;
        if (fresh)
          analyse_pattern(sp);
        factorize_afresh();
      }

      void factorize_afresh()
      {
        if (numeric)
          klu_l_free_numeric(&numeric, &common);
        numeric  = klu_l_factor(Ap.data(), Ai.data(), Ax.data(), symbolic, &common);
        singular = common.status == KLU_SINGULAR;
        full_rcond = numeric && klu_l_rcond(symbolic, numeric, &common) ? common.rcond : 0.;
        pivoted    = std::make_shared<const std::vector<double>>(Ax);
        if (!numeric && !singular)
          throw std::runtime_error("KLU factorisation failed with status " +
                                   std::to_string(common.status));
      }

      void free_factors() override
      {
        if (numeric)
          klu_l_free_numeric(&numeric, &common);
        if (symbolic)
          klu_l_free_symbolic(&symbolic, &common);
        numeric  = nullptr;
        symbolic = nullptr;
        pivoted.reset();
      }

      mutable klu_l_common common;
      klu_l_symbolic      *symbolic = nullptr;
      klu_l_numeric       *numeric  = nullptr;
      bool                 singular   = false;
      double               full_rcond = 0.;
      /// Ax at the last full factorisation, whose pivots are in use (shared:
      /// a load step keeps those it started with at no cost).
      std::shared_ptr<const std::vector<double>> pivoted;
    };

    /// MUMPS, multifrontal with BLAS-3 kernels, on one MPI rank. MPI is
    /// started only when MUMPS is chosen (a program run without mpirun is a
    /// rank of its own) and ended at exit.
    class Mumps : public DirectSolver
    {
    public:
      Mumps()
      {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised)
          {
            int provided;
            MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
            std::atexit([] {
              int finalised = 0;
              MPI_Finalized(&finalised);
              if (!finalised)
                MPI_Finalize();
            });
          }
        id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(MPI_COMM_SELF));
        id.par          = 1;
        id.sym          = 0;
        call(-1, "initialisation");
        // Silent: no messages, statistics or warnings on any stream.
        id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;
        id.icntl[3]                             = 0;
        // ICNTL(8) = 0, no scaling: MUMPS would compute one at every
        // factorisation, a fifth of its time here (perf), and the pivots of
        // these Jacobians need none (solutions agree with UMFPACK's to
        // 1e-13, tests/direct_solvers).
        id.icntl[7] = 0;
      }
      ~Mumps() override
      {
        id.job = -2;
        dmumps_c(&id);
      }

      void solve(dealii::Vector<double> &rhs, const bool refine) const override
      {
        if (singular)
          return poison(rhs);
        // ICNTL(10) < 0: that many steps of iterative refinement, unconditionally.
        id.icntl[9] = refine ? -2 : 0;
        id.rhs      = rhs.begin();
        id.nrhs     = 1;
        id.lrhs     = rhs.size();
        call(3, "solve");
      }

    private:
      void call(const int job, const char *what) const
      {
        id.job = job;
        dmumps_c(&id);
        if (id.infog[0] < 0)
          throw std::runtime_error(std::string("MUMPS ") + what + " failed with INFOG(1) = " +
                                   std::to_string(id.infog[0]) + ", INFOG(2) = " +
                                   std::to_string(id.infog[1]));
      }

      void analyse() override
      {
        // Coordinates of K, 1-based; the values are Ax itself.
        const long n = Ap.size() - 1;
        irn.resize(Ai.size());
        jcn.resize(Ai.size());
        for (long r = 0; r < n; ++r)
          for (long e = Ap[r]; e < Ap[r + 1]; ++e)
            {
              irn[e] = r + 1;
              jcn[e] = Ai[e] + 1;
            }
        id.n   = n;
        id.nnz = Ai.size();
        id.irn = irn.data();
        id.jcn = jcn.data();
        id.a   = Ax.data();
        call(1, "analysis");
      }

      void factorize_numeric() override
      {
        id.a = Ax.data();
        id.job = 2;
        dmumps_c(&id);
        // Too little workspace for the pivots it met (-8, -9): more, again.
        for (int k = 0; k < 4 && (id.infog[0] == -8 || id.infog[0] == -9); ++k)
          {
            id.icntl[13] = 2 * std::max(id.icntl[13], 20);
            dmumps_c(&id);
          }
        // -10: numerically singular.
        singular = id.infog[0] == -10;
        if (id.infog[0] < 0 && !singular)
          throw std::runtime_error("MUMPS factorisation failed with INFOG(1) = " +
                                   std::to_string(id.infog[0]));
      }

      // The instance keeps its analysis until the next one replaces it.
      void free_factors() override
      {}

      mutable DMUMPS_STRUC_C id{};
      std::vector<MUMPS_INT> irn, jcn;
      bool                   singular = false;
    };
  } // namespace

  Parameters::DirectSolverKind DirectSolver::chosen(const Parameters::DirectSolverKind kind,
                                                    const std::size_t                  n_dofs)
  {
    if (kind != Parameters::DirectSolverKind::automatic)
      return kind;
    return n_dofs < automatic_threshold ? Parameters::DirectSolverKind::klu :
                                          Parameters::DirectSolverKind::mumps;
  }

  std::unique_ptr<DirectSolver> DirectSolver::create(const Parameters::DirectSolverKind kind,
                                                     const std::size_t                  n_dofs)
  {
    switch (chosen(kind, n_dofs))
      {
        case Parameters::DirectSolverKind::klu:
          return std::make_unique<Klu>();
        case Parameters::DirectSolverKind::mumps:
          return std::make_unique<Mumps>();
        default:
          return std::make_unique<Umfpack>();
      }
  }
} // namespace spatula
