// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SOLVER_REGISTRY_H
#define PME_SOLVER_REGISTRY_H

/// \file Solver_registry.h
/// The solvers a program can name at run time besides the automatic model's own: each backend's header registers itself.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

class Conjugate_gradient_traits;

/// \ingroup PkgPoissonMeshEditingSolvers
/// A model of `PoissonFactorizationTraits` behind a virtual interface, as
/// `Automatic_solver_traits` runs one chosen at run time. The factorization
/// is split in two so that the automatic choice can read the memory
/// estimate between the symbolic analysis and the numeric factorization.
class Runtime_factorization
{
public:
  virtual ~Runtime_factorization() = default;
  /// The symbolic analysis of `A` (symmetric positive definite, both triangles stored).
  virtual bool analyze(const Eigen::SparseMatrix<double>& A) = 0;
  /// The bytes the numeric factorization will take, after `analyze()`;
  /// negative where the model makes no estimate (an iterative solver).
  virtual double factor_bytes() const = 0;
  /// The numeric factorization (after `analyze()`); `A` is kept alive,
  /// unmoved, as long as this object.
  virtual bool factorize(const Eigen::SparseMatrix<double>& A) = 0;
  /// `A X = B` for every column of `B`.
  virtual bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const = 0;
  /// The name in messages.
  virtual std::string name() const = 0;
  /// Iterations of the last solve (0 for a factorization).
  virtual int last_iterations() const = 0;
};

namespace internal {

template <class T, class = void>
struct Has_split_factorization : std::false_type
{};
template <class T>
struct Has_split_factorization<
  T, std::void_t<decltype(bool(std::declval<T&>().analyze(std::declval<const Eigen::SparseMatrix<double>&>()))),
                 decltype(bool(std::declval<T&>().factorize(std::declval<const Eigen::SparseMatrix<double>&>()))),
                 decltype(double(std::declval<const T&>().factor_bytes()))>> : std::true_type
{};

template <class T, class = void>
struct Has_iteration_count : std::false_type
{};
template <class T>
struct Has_iteration_count<T, std::void_t<decltype(int(std::declval<const T&>().last_iterations()))>> : std::true_type
{};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// A `PoissonFactorizationTraits` model `T` as a `Runtime_factorization`.
/// Where `T` has `analyze(A)`, `factorize(A)` and `factor_bytes()` (the
/// factorizations of this library), they are used; otherwise `analyze()`
/// does nothing, `factor_bytes()` is -1 (no estimate) and `factorize()`
/// calls `factor()`.
template <class T>
class Runtime_model : public Runtime_factorization
{
public:
  /// Runs a copy of `traits`.
  explicit Runtime_model(T traits = T()) : traits_(std::move(traits)) {}
  bool analyze(const Eigen::SparseMatrix<double>& A) override
  {
    if constexpr(internal::Has_split_factorization<T>::value) return traits_.analyze(A);
    else return (void)A, true;
  }
  double factor_bytes() const override
  {
    if constexpr(internal::Has_split_factorization<T>::value) return traits_.factor_bytes();
    else return -1.0;
  }
  bool factorize(const Eigen::SparseMatrix<double>& A) override
  {
    if constexpr(internal::Has_split_factorization<T>::value) return traits_.factorize(A);
    else return traits_.factor(A);
  }
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const override { return traits_.solve(B, X); }
  std::string name() const override { return std::string(traits_.name()); }
  int last_iterations() const override
  {
    if constexpr(internal::Has_iteration_count<T>::value) return traits_.last_iterations();
    else return 0;
  }
  /// The model run.
  const T& traits() const { return traits_; }

private:
  T traits_;
};

/// \ingroup PkgPoissonMeshEditingSolvers
/// One entry of the `Solver_registry`.
struct Solver_backend
{
  /// The name programs take (the tools' `--solver NAME`): lower case, no spaces.
  std::string name;
  /// Above 0: a direct factorization the automatic choice of
  /// `Automatic_solver_traits` may run instead of its own when the rank is
  /// higher (its own: CHOLMOD 20, `SimplicialLDLT` 10); 0: run only when named.
  int automatic_rank = 0;
  /// A fresh solver (a lambda without captures will do); the
  /// conjugate-gradient settings given to `Automatic_solver_traits`
  /// (tolerance, iterations, preconditioner), for backends that iterate.
  std::unique_ptr<Runtime_factorization> (*make)(const Conjugate_gradient_traits&) = nullptr;
};

/// \ingroup PkgPoissonMeshEditingSolvers
/// The solvers that `Automatic_solver_traits` can run by name besides its
/// own (`cholmod`, `ldlt`, `cg`, `amg`). A backend's header registers it
/// when it is included anywhere in the program, before `main()` starts
/// (`Petsc_solver_traits.h` registers `petsc`); a new backend does the
/// same, changing no other file:
///
///     inline const bool my_solver_registered = PME::Solver_registry::add(
///       {"mine", 0, [](const PME::Conjugate_gradient_traits&) -> std::unique_ptr<PME::Runtime_factorization> {
///          return std::make_unique<PME::Runtime_model<My_traits>>(); }});
///
/// The automatic model's own solvers are not registered: they are
/// instantiated only where a program solves, so that a file that includes
/// an algorithm's header and solves nothing does not compile them.
/// `backends()` is sorted (automatic rank, highest first; then by name),
/// so that no list depends on the order in which the program's files
/// registered. Thread-safe.
class Solver_registry
{
public:
  /// Registers `backend`; false (and nothing changed) if it has no name or
  /// no `make`, or if its name is taken (by an earlier registration, or
  /// reserved: `auto` and the automatic model's own solvers).
  static bool add(Solver_backend backend)
  {
    if(backend.name.empty() || !backend.make) return false;
    for(const char* own : {"auto", "cholmod", "ldlt", "cg", "amg"})
      if(backend.name == own) return false;
    State& s = state();
    const std::lock_guard<std::mutex> lock(s.mutex);
    for(const Solver_backend& b : s.backends)
      if(b.name == backend.name) return false;
    std::size_t at = 0; // its place in the order
    while(at < s.backends.size() &&
          (s.backends[at].automatic_rank > backend.automatic_rank ||
           (s.backends[at].automatic_rank == backend.automatic_rank && s.backends[at].name < backend.name)))
      ++at;
    s.backends.insert(s.backends.begin() + std::ptrdiff_t(at), std::move(backend));
    return true;
  }

  /// The registered backends, in the order above.
  static std::vector<Solver_backend> backends()
  {
    State& s = state();
    const std::lock_guard<std::mutex> lock(s.mutex);
    return s.backends;
  }

  /// The backend named `name`; an empty one (no `make`) if none is.
  static Solver_backend find(const std::string& name)
  {
    for(Solver_backend& b : backends())
      if(b.name == name) return b;
    return Solver_backend();
  }

private:
  struct State
  {
    std::mutex mutex;
    std::vector<Solver_backend> backends;
  };
  static State& state()
  {
    static State s; // built on first use: registrations before main() may come in any order
    return s;
  }
};

} // namespace Poisson_mesh_editing

#endif // PME_SOLVER_REGISTRY_H
