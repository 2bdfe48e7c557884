// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_PETSC_SOLVER_TRAITS_H
#define PME_PETSC_SOLVER_TRAITS_H

/// \file Petsc_solver_traits.h
/// A model of `PoissonFactorizationTraits` backed by PETSc: conjugate
/// gradients with algebraic multigrid, the matrix's rows distributed over
/// the processes of an MPI run. Needs PETSc (Debian's `petsc-dev`); the
/// build defines `PME_HAS_PETSC` when it finds it.

#include <Poisson_mesh_editing/Solver_registry.h>
#include <Poisson_mesh_editing/exceptions.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <petscksp.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// PETSc (and with it MPI) started once per process, by the first solver
// that needs it unless the program started it itself, and then finished at
// the process's exit. Errors are returned to us, not printed by PETSc.
class Petsc_session
{
public:
  static bool ensure()
  {
    static Petsc_session session;
    return session.ready_;
  }
  Petsc_session(const Petsc_session&) = delete;
  Petsc_session& operator=(const Petsc_session&) = delete;
  ~Petsc_session()
  {
    if(started_) PetscFinalize();
  }

private:
  Petsc_session()
  {
    PetscBool up = PETSC_FALSE;
    if(PetscInitialized(&up) != 0) return;
    if(!up)
    {
      if(PetscInitializeNoArguments() != 0) return;
      started_ = true;
    }
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    ready_ = true;
  }
  bool started_ = false, ready_ = false;
};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// PETSc's Krylov solvers as a model of `PoissonFactorizationTraits`:
/// `factor()` copies the matrix into a PETSc `MATAIJ` whose rows are split
/// evenly over the processes of `PETSC_COMM_WORLD` (one process: all rows)
/// and sets up conjugate gradients with an algebraic multigrid
/// preconditioner (`gamg`, PETSc's own, or `hypre`, BoomerAMG); `solve()`
/// solves each column from the values `X` holds (warm start, when its size
/// matches) until the true residual is below `tolerance` times the right
/// side's norm, and gives every process the whole solution.
///
/// Under MPI (`mpirun -np P`), every process runs the same program on the
/// same input and builds the same system; each keeps and solves only its
/// share of the rows, so the solve's memory and work are divided by P,
/// the rest of the algorithm is not. PETSc's options (the `PETSC_OPTIONS`
/// environment variable, for example `-ksp_type gmres -pc_type jacobi`)
/// override these settings. PETSc is started by the first `factor()` unless
/// the program started it, and then finished when the process exits.
class Petsc_solver_traits
{
public:
  /// `tolerance`: relative true residual per column, in `(0, 1)`;
  /// `max_iterations` at least 1; `preconditioner`: `"gamg"` or `"hypre"`.
  /// Throws `Invalid_input` naming a setting out of range.
  explicit Petsc_solver_traits(double tolerance = 1e-10, int max_iterations = 10000, std::string preconditioner = "gamg")
    : tolerance_(tolerance), max_iterations_(max_iterations), preconditioner_(std::move(preconditioner))
  {
    if(!(tolerance > 0.0 && tolerance < 1.0))
      throw Invalid_input("PETSc solver: tolerance must be in (0, 1), got " + internal::number_text(tolerance));
    if(max_iterations < 1)
      throw Invalid_input("PETSc solver: max_iterations must be at least 1, got " + std::to_string(max_iterations));
    if(preconditioner_ != "gamg" && preconditioner_ != "hypre")
      throw Invalid_input("PETSc solver: preconditioner must be 'gamg' or 'hypre', got '" + preconditioner_ + "'");
  }

  /// Copies `A` (symmetric positive definite, both triangles stored) and
  /// sets up the solver; false if PETSc cannot start or refuses the matrix.
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    state_.reset();
    if(!internal::Petsc_session::ensure() || A.rows() != A.cols()) return false;
    auto s = std::make_shared<State>();
    const PetscInt n = PetscInt(A.rows());
    const int p = processes(), r = process_rank();
    s->lo = PetscInt(r) * (n / p) + std::min<PetscInt>(r, n % p);
    s->hi = s->lo + n / p + (r < n % p ? 1 : 0);
    const PetscInt local = s->hi - s->lo;
    std::vector<PetscInt> diagonal_block(std::size_t(local), 0), off_block(std::size_t(local), 0);
    for(PetscInt i = s->lo; i < s->hi; ++i)
      for(Eigen::SparseMatrix<double>::InnerIterator it(A, Eigen::Index(i)); it; ++it) // column i is row i
        ++(PetscInt(it.row()) >= s->lo && PetscInt(it.row()) < s->hi ? diagonal_block : off_block)[std::size_t(i - s->lo)];
    if(MatCreate(PETSC_COMM_WORLD, &s->A) || MatSetSizes(s->A, local, local, n, n) || MatSetType(s->A, MATAIJ) ||
       MatSeqAIJSetPreallocation(s->A, 0, diagonal_block.data()) ||
       MatMPIAIJSetPreallocation(s->A, 0, diagonal_block.data(), 0, off_block.data()))
      return false;
    std::vector<PetscInt> columns;
    std::vector<PetscScalar> values;
    for(PetscInt i = s->lo; i < s->hi; ++i)
    {
      columns.clear();
      values.clear();
      for(Eigen::SparseMatrix<double>::InnerIterator it(A, Eigen::Index(i)); it; ++it)
      {
        columns.push_back(PetscInt(it.row()));
        values.push_back(it.value());
      }
      if(MatSetValues(s->A, 1, &i, PetscInt(columns.size()), columns.data(), values.data(), INSERT_VALUES)) return false;
    }
    if(MatAssemblyBegin(s->A, MAT_FINAL_ASSEMBLY) || MatAssemblyEnd(s->A, MAT_FINAL_ASSEMBLY) ||
       MatSetOption(s->A, MAT_SPD, PETSC_TRUE))
      return false;
    PC pc;
    if(KSPCreate(PETSC_COMM_WORLD, &s->ksp) || KSPSetOperators(s->ksp, s->A, s->A) || KSPSetType(s->ksp, KSPCG) ||
       KSPSetNormType(s->ksp, KSP_NORM_UNPRECONDITIONED) ||
       KSPSetTolerances(s->ksp, tolerance_, 0.0, PETSC_DEFAULT, PetscInt(max_iterations_)) ||
       KSPSetInitialGuessNonzero(s->ksp, PETSC_TRUE) || KSPGetPC(s->ksp, &pc) ||
       PCSetType(pc, preconditioner_ == "hypre" ? PCHYPRE : PCGAMG))
      return false;
    if(preconditioner_ == "hypre" && PCHYPRESetType(pc, "boomeramg")) return false;
    if(KSPSetFromOptions(s->ksp) || KSPSetUp(s->ksp) || MatCreateVecs(s->A, &s->x, &s->b) ||
       VecScatterCreateToAll(s->x, &s->to_all, &s->all))
      return false;
    state_ = s;
    return true;
  }

  /// Solves `A X = B`, column by column, from the values of `X` if it is
  /// `B.rows() x B.cols()`, from zero otherwise; false if a column does not converge.
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!state_) return false;
    State& s = *state_;
    const Eigen::Index n = B.rows();
    PetscInt size = 0;
    if(VecGetSize(s.x, &size) || PetscInt(n) != size) return false;
    if(X.rows() != n || X.cols() != B.cols()) X = Eigen::MatrixXd::Zero(n, B.cols());
    s.iterations = 0;
    for(Eigen::Index c = 0; c < B.cols(); ++c)
    {
      PetscScalar *b = nullptr, *x = nullptr;
      if(VecGetArray(s.b, &b) || VecGetArray(s.x, &x)) return false;
      for(PetscInt i = s.lo; i < s.hi; ++i)
      {
        b[i - s.lo] = B(Eigen::Index(i), c);
        x[i - s.lo] = X(Eigen::Index(i), c);
      }
      if(VecRestoreArray(s.b, &b) || VecRestoreArray(s.x, &x) || KSPSolve(s.ksp, s.b, s.x)) return false;
      KSPConvergedReason reason;
      PetscInt its = 0;
      if(KSPGetConvergedReason(s.ksp, &reason) || KSPGetIterationNumber(s.ksp, &its) || reason < 0) return false;
      s.iterations = std::max(s.iterations, int(its));
      if(VecScatterBegin(s.to_all, s.x, s.all, INSERT_VALUES, SCATTER_FORWARD) ||
         VecScatterEnd(s.to_all, s.x, s.all, INSERT_VALUES, SCATTER_FORWARD))
        return false;
      const PetscScalar* all = nullptr;
      if(VecGetArrayRead(s.all, &all)) return false;
      for(Eigen::Index i = 0; i < n; ++i) X(i, c) = all[i];
      if(VecRestoreArrayRead(s.all, &all)) return false;
    }
    return true;
  }

  /// The largest number of iterations a column took in the last `solve()`.
  int last_iterations() const { return state_ ? state_->iterations : 0; }

  /// The name in messages, with the preconditioner and the processes.
  std::string name() const
  {
    const int p = internal::Petsc_session::ensure() ? processes() : 1;
    return "PETSc conjugate gradients (" + std::string(preconditioner_ == "hypre" ? "hypre BoomerAMG" : "GAMG") + ", " +
           std::to_string(p) + (p == 1 ? " process)" : " processes)");
  }

  /// This process's rank in `PETSC_COMM_WORLD` (0 before PETSc is started
  /// or when it cannot start); tools write their output on rank 0 only.
  static int process_rank()
  {
    PetscBool up = PETSC_FALSE;
    int r = 0;
    if(PetscInitialized(&up) == 0 && up) MPI_Comm_rank(PETSC_COMM_WORLD, &r);
    return r;
  }

  /// The processes of `PETSC_COMM_WORLD` (1 before PETSc is started).
  static int processes()
  {
    PetscBool up = PETSC_FALSE;
    int p = 1;
    if(PetscInitialized(&up) == 0 && up) MPI_Comm_size(PETSC_COMM_WORLD, &p);
    return p;
  }

private:
  struct State
  {
    Mat A = nullptr;
    KSP ksp = nullptr;
    Vec x = nullptr, b = nullptr, all = nullptr;
    VecScatter to_all = nullptr;
    PetscInt lo = 0, hi = 0;
    int iterations = 0;
    State() = default;
    State(const State&) = delete;
    State& operator=(const State&) = delete;
    ~State()
    {
      PetscBool up = PETSC_FALSE;
      if(PetscInitialized(&up) != 0 || !up) return; // not started, or finished already: PETSc freed everything
      if(to_all) VecScatterDestroy(&to_all);
      if(all) VecDestroy(&all);
      if(x) VecDestroy(&x);
      if(b) VecDestroy(&b);
      if(ksp) KSPDestroy(&ksp);
      if(A) MatDestroy(&A);
    }
  };

  double tolerance_;
  int max_iterations_;
  std::string preconditioner_;
  std::shared_ptr<State> state_;
};

namespace internal {
// `petsc`, with its own defaults (the tolerance and iterations of PETSc's
// runs are its own: PETSC_OPTIONS overrides them).
inline const bool petsc_registered = Solver_registry::add(
  {"petsc", 0, [](const Conjugate_gradient_traits&) -> std::unique_ptr<Runtime_factorization> {
     return std::make_unique<Runtime_model<Petsc_solver_traits>>();
   }});
} // namespace internal

} // namespace Poisson_mesh_editing

#endif // PME_PETSC_SOLVER_TRAITS_H
