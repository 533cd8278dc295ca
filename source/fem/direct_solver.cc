#include <pfem/fem/direct_solver.h>

#include "epetra_rows.h"

#include <Epetra_CrsMatrix.h>
#include <Epetra_Import.h>
#include <Epetra_Map.h>
#include <Epetra_MultiVector.h>
#include <suitesparse/cholmod.h>
#include <suitesparse/umfpack.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// OpenMP's runtime (libgomp, which CHOLMOD uses); pfem itself is not
// compiled with OpenMP.
extern "C" void
  omp_set_dynamic(int);

namespace pfem
{
  struct SparseDirectSolver::Impl
  {
    explicit Impl(const MPI_Comm comm)
        : comm(comm)
    {
      cholmod_start(&common);
      // failures are reported by status, not printed
      common.print = 0;
      // always the supernodal LL' form, which stops at a negative pivot
      // (an indefinite tangent then goes to LU, which pivots); CHOLMOD's
      // simplicial LDL' for small matrices would factor it without
      // pivoting
      common.supernodal = CHOLMOD_SUPERNODAL;
      // CHOLMOD's supernodal factorization asks OpenMP for 4 threads
      // whatever the machine: on 2 cores they spin against each other and
      // the rest of pfem (measured: the 2D 16k solve 30 % slower). With
      // dynamic teams OpenMP gives no more threads than there are idle
      // cores.
      omp_set_dynamic(1);
      umfpack_dl_defaults(umfpack_control);
    }

    ~Impl()
    {
      forget_pattern();
      cholmod_finish(&common);
    }

    void
      forget_pattern()
    {
      if (factor != nullptr)
        cholmod_free_factor(&factor, &common);
      if (numeric != nullptr)
        umfpack_dl_free_numeric(&numeric);
      if (symbolic != nullptr)
        umfpack_dl_free_symbolic(&symbolic);
      not_positive_definite = false;
      current               = Factor::none;
    }

    /// The rows of M (all of the matrix, on this rank) in compressed form
    /// with sorted global column indices. Returns whether the pattern is
    /// the one of the last call.
    bool
      extract(const Epetra_CrsMatrix &M)
    {
      const int n = M.NumMyRows();
      new_ptr.assign(n + 1, 0);
      new_idx.clear();
      values.clear();
      new_idx.reserve(M.NumMyNonzeros());
      values.reserve(M.NumMyNonzeros());
      std::vector<std::pair<int, double>> row;
      std::vector<int>                    columns;
      for (int i = 0; i < n; ++i)
        {
          if (M.RowMap().GID(i) != i)
            throw std::logic_error("direct solver: the rows are not in the "
                                   "order of the global DoFs");
          const double *entries = fem_internal::global_row(M, i, columns);
          row.resize(columns.size());
          for (std::size_t k = 0; k < columns.size(); ++k)
            row[k] = {columns[k], entries[k]};
          std::sort(row.begin(), row.end(), [](const auto &a, const auto &b) {
            return a.first < b.first;
          });
          for (const auto &[j, v] : row)
            {
              new_idx.push_back(j);
              values.push_back(v);
            }
          new_ptr[i + 1] = new_idx.size();
        }
      const bool same = (new_ptr == ptr && new_idx == idx);
      if (!same)
        {
          std::swap(ptr, new_ptr);
          std::swap(idx, new_idx);
        }
      return same;
    }

    /// Whether the extracted matrix is symmetric to round-off: the entry
    /// (j, i) for every (i, j), equal to 1e-12 of the geometric mean of the
    /// two diagonal entries. (An element matrix of a stiff material sums
    /// terms of the size of the diagonal that cancel: its off-diagonal
    /// entries are symmetric to eps of the diagonal, not of themselves.)
    bool
      symmetric() const
    {
      // the position of entry (i, j) in the compressed rows, or -1
      const auto position = [&](const int i, const int j) {
        const auto begin = idx.begin() + ptr[i];
        const auto end   = idx.begin() + ptr[i + 1];
        const auto it    = std::lower_bound(begin, end, j);
        return (it != end && *it == j) ? static_cast<int>(it - idx.begin()) :
                                         -1;
      };
      const int           n = static_cast<int>(ptr.size()) - 1;
      std::vector<double> diagonal(n, 0.);
      for (int i = 0; i < n; ++i)
        if (const int k = position(i, i); k >= 0)
          diagonal[i] = std::abs(values[k]);
      for (int i = 0; i < n; ++i)
        for (int k = ptr[i]; k < ptr[i + 1]; ++k)
          {
            const int j = idx[k];
            if (j <= i)
              continue;
            const int t = position(j, i);
            if (t < 0 || std::abs(values[k] - values[t]) >
                           1e-12 * std::sqrt(diagonal[i] * diagonal[j]))
              return false;
          }
      return true;
    }

    /// Cholesky of the extracted matrix (CHOLMOD reads the upper triangle of
    /// the symmetric matrix: row i of the compressed rows is column i).
    /// False when it is not positive definite.
    bool
      cholesky(const bool new_pattern)
    {
      cholmod_sparse A{};
      A.nrow   = ptr.size() - 1;
      A.ncol   = ptr.size() - 1;
      A.nzmax  = idx.size();
      A.p      = ptr.data();
      A.i      = idx.data();
      A.x      = values.data();
      A.stype  = 1;
      A.itype  = CHOLMOD_INT;
      A.xtype  = CHOLMOD_REAL;
      A.dtype  = CHOLMOD_DOUBLE;
      A.sorted = 1;
      A.packed = 1;
      if (new_pattern || factor == nullptr)
        {
          if (factor != nullptr)
            cholmod_free_factor(&factor, &common);
          factor = cholmod_analyze(&A, &common);
          if (factor == nullptr)
            throw std::runtime_error("CHOLMOD could not order the matrix "
                                     "(status " +
                                     std::to_string(common.status) + ")");
        }
      cholmod_factorize(&A, factor, &common);
      ++counters.cholesky;
      if (common.status == CHOLMOD_NOT_POSDEF)
        return false;
      if (common.status < CHOLMOD_OK)
        throw std::runtime_error("CHOLMOD failed (status " +
                                 std::to_string(common.status) + ")");
      return true;
    }

    void
      cholesky_solve(const double *b, double *x)
    {
      cholmod_dense B{};
      B.nrow           = ptr.size() - 1;
      B.ncol           = 1;
      B.nzmax          = B.nrow;
      B.d              = B.nrow;
      B.x              = const_cast<double *>(b);
      B.xtype          = CHOLMOD_REAL;
      B.dtype          = CHOLMOD_DOUBLE;
      cholmod_dense *X = cholmod_solve(CHOLMOD_A, factor, &B, &common);
      if (X == nullptr)
        throw std::runtime_error("the CHOLMOD solve failed");
      std::copy_n(static_cast<const double *>(X->x), B.nrow, x);
      cholmod_free_dense(&X, &common);
    }

    /// LU of the extracted matrix. The compressed rows of A are the
    /// compressed columns of A^T: UMFPACK factors A^T and solves with its
    /// transpose.
    ///
    /// The 64-bit interface (umfpack_dl): the 32-bit one refuses a
    /// factorization whose estimated memory exceeds 2^31 of its units
    /// (status -1, "out of memory", with gigabytes free): the 3D
    /// roadheader's tangent with contact at 129 k DoFs.
    void
      lu(const bool new_pattern)
    {
      const SuiteSparse_long n = static_cast<SuiteSparse_long>(ptr.size()) - 1;
      double                 info[UMFPACK_INFO];
      if (new_pattern || symbolic == nullptr)
        {
          lptr.assign(ptr.begin(), ptr.end());
          lidx.assign(idx.begin(), idx.end());
          if (symbolic != nullptr)
            umfpack_dl_free_symbolic(&symbolic);
          const int status = umfpack_dl_symbolic(n,
                                                 n,
                                                 lptr.data(),
                                                 lidx.data(),
                                                 values.data(),
                                                 &symbolic,
                                                 umfpack_control,
                                                 info);
          if (status != UMFPACK_OK)
            throw std::runtime_error("UMFPACK could not order the matrix "
                                     "(status " +
                                     std::to_string(status) + ")");
        }
      if (numeric != nullptr)
        umfpack_dl_free_numeric(&numeric);
      const int status = umfpack_dl_numeric(lptr.data(),
                                            lidx.data(),
                                            values.data(),
                                            symbolic,
                                            &numeric,
                                            umfpack_control,
                                            info);
      ++counters.lu;
      if (status == UMFPACK_WARNING_singular_matrix)
        throw std::runtime_error("the matrix is singular");
      if (status != UMFPACK_OK)
        throw std::runtime_error("UMFPACK failed (status " +
                                 std::to_string(status) + ")");
    }

    void
      lu_solve(const double *b, double *x)
    {
      double    info[UMFPACK_INFO];
      const int status = umfpack_dl_solve(UMFPACK_At,
                                          lptr.data(),
                                          lidx.data(),
                                          values.data(),
                                          x,
                                          b,
                                          numeric,
                                          umfpack_control,
                                          info);
      if (status != UMFPACK_OK)
        throw std::runtime_error("the UMFPACK solve failed (status " +
                                 std::to_string(status) + ")");
    }

    /// x = F^-1 b with the factorization at hand.
    void
      factor_solve(const double *b, double *x)
    {
      if (current == Factor::cholesky)
        cholesky_solve(b, x);
      else
        lu_solve(b, x);
    }

    /// r = b - A x with the extracted matrix; returns |r|.
    double
      residual(const double *b, const double *x, std::vector<double> &r) const
    {
      const int n     = static_cast<int>(ptr.size()) - 1;
      double    norm2 = 0.;
      for (int i = 0; i < n; ++i)
        {
          double ri = b[i];
          for (int k = ptr[i]; k < ptr[i + 1]; ++k)
            ri -= values[k] * x[idx[k]];
          r[i] = ri;
          norm2 += ri * ri;
        }
      return std::sqrt(norm2);
    }

    /// Iterative refinement of A x = b preconditioned by the factorization
    /// of an earlier matrix of the same pattern: x <- x + F^-1 (b - A x).
    /// True when the true residual reaches reuse_tolerance |b|, each
    /// refinement reducing it at least tenfold (else the caller factors
    /// A).
    bool
      refine_with_last(const double *b, double *x)
    {
      const int           n = static_cast<int>(ptr.size()) - 1;
      std::vector<double> r(n), dx(n);
      double              b_norm = 0.;
      for (int i = 0; i < n; ++i)
        b_norm += b[i] * b[i];
      b_norm = std::sqrt(b_norm);
      factor_solve(b, x);
      double last = std::numeric_limits<double>::infinity();
      for (unsigned int it = 0; it <= max_refinements; ++it)
        {
          const double r_norm = residual(b, x, r);
          if (r_norm <= reuse_tolerance * b_norm)
            return true;
          if (!(r_norm < 0.1 * last) || it == max_refinements)
            return false;
          last = r_norm;
          factor_solve(r.data(), dx.data());
          for (int i = 0; i < n; ++i)
            x[i] += dx[i];
        }
      return false;
    }

    /// Factor and solve on this rank (all of the matrix is here).
    void
      solve_here(const Epetra_CrsMatrix &M, const double *b, double *x)
    {
      const bool new_pattern = !extract(M);
      if (new_pattern)
        {
          forget_pattern();
          ++counters.analyses;
        }
      else if (current != Factor::none && refine_with_last(b, x))
        {
          ++counters.reused;
          return;
        }
      // a pattern once found indefinite (a softening tangent) goes to LU
      // directly for the rest of its life
      const bool try_cholesky = !not_positive_definite && symmetric();
      if (try_cholesky && cholesky(new_pattern))
        {
          current = Factor::cholesky;
          cholesky_solve(b, x);
          return;
        }
      if (try_cholesky)
        not_positive_definite = true;
      current = Factor::none; // until the LU exists (it may throw)
      lu(new_pattern);
      current = Factor::lu;
      lu_solve(b, x);
    }

    /// The reuse of a factorization: the relative residual it must reach
    /// (that of a direct solve of a well-conditioned system, far below
    /// Newton's tolerances) and the refinements it may take.
    static constexpr double       reuse_tolerance = 1e-12;
    static constexpr unsigned int max_refinements = 6;
    enum class Factor
    {
      none,
      cholesky,
      lu
    };
    Factor current = Factor::none;

    MPI_Comm        comm;
    cholmod_common  common;
    cholmod_factor *factor   = nullptr;
    void           *symbolic = nullptr, *numeric = nullptr;
    double          umfpack_control[UMFPACK_CONTROL];
    bool            not_positive_definite = false;
    // the compressed rows of the last matrix, and the next one's pattern
    std::vector<int> ptr, idx, new_ptr, new_idx;
    /// ptr and idx for UMFPACK's 64-bit interface (lu)
    std::vector<SuiteSparse_long> lptr, lidx;
    std::vector<double>           values;
    Counters                      counters;
  };

  SparseDirectSolver::SparseDirectSolver(const MPI_Comm comm)
      : impl(std::make_unique<Impl>(comm))
  {
  }

  SparseDirectSolver::~SparseDirectSolver() = default;

  void
    SparseDirectSolver::new_step()
  {
    impl->current = Impl::Factor::none;
  }

  const SparseDirectSolver::Counters &
    SparseDirectSolver::counters() const
  {
    return impl->counters;
  }

  void
    SparseDirectSolver::solve(const TrilinosWrappers::SparseMatrix &A,
                              TrilinosWrappers::MPI::Vector        &x,
                              const TrilinosWrappers::MPI::Vector  &b)
  {
    const Epetra_CrsMatrix &M = A.trilinos_matrix();
    if (Utilities::MPI::n_mpi_processes(impl->comm) == 1)
      {
        impl->solve_here(M, b.trilinos_vector()[0], x.trilinos_vector()[0]);
        return;
      }
    // gather the matrix and the right-hand side on rank 0
    const bool       root = Utilities::MPI::this_mpi_process(impl->comm) == 0;
    const int        n    = M.RowMap().NumGlobalElements();
    std::vector<int> gids;
    if (root)
      {
        gids.resize(n);
        std::iota(gids.begin(), gids.end(), 0);
      }
    const Epetra_Map    root_map(n, root ? n : 0, gids.data(), 0, M.Comm());
    const Epetra_Import importer(root_map, M.RowMap());
    Epetra_CrsMatrix    gathered(Copy, root_map, 0);
    gathered.Import(M, importer, Insert);
    gathered.FillComplete();
    Epetra_MultiVector rhs(root_map, 1), solution(root_map, 1);
    rhs.Import(b.trilinos_vector(), importer, Insert);
    std::string failure;
    if (root)
      try
        {
          impl->solve_here(gathered, rhs[0], solution[0]);
        }
      catch (const std::exception &e)
        {
          failure = e.what();
        }
    failure = Utilities::MPI::broadcast(impl->comm, failure, 0);
    if (!failure.empty())
      throw std::runtime_error(failure);
    x.trilinos_vector().Export(solution, importer, Insert);
  }
} // namespace pfem
