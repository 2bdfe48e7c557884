// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_EXCEPTIONS_H
#define PME_EXCEPTIONS_H

/// \file exceptions.h
/// The exception classes every check of the library throws.

#include <stdexcept>
#include <string>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingErrors
/// Base class of every exception thrown by the library. Checks that throw
/// these are active in every build type (they are not `CGAL_precondition`s).
class Error : public std::runtime_error {
public:
  /// Constructs the error with its message.
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// \ingroup PkgPoissonMeshEditingErrors
/// Thrown when an input a user supplies cannot be used: a non-triangle face,
/// incompatible meshes, a non-finite coordinate, a parameter out of range.
/// The message names the offending element (vertex, face or parameter).
/// When it is thrown, no mesh or property map passed in has been modified.
class Invalid_input : public Error {
public:
  /// Constructs the error with its message.
  explicit Invalid_input(const std::string& what) : Error(what) {}
};

/// \ingroup PkgPoissonMeshEditingErrors
/// Thrown when the sparse factorization or solve fails numerically
/// (for example a matrix that is not positive definite because every face
/// of a component is degenerate). No output has been written.
class Solver_failure : public Error {
public:
  /// Constructs the error with its message.
  explicit Solver_failure(const std::string& what) : Error(what) {}
};

} // namespace Poisson_mesh_editing

#endif // PME_EXCEPTIONS_H
