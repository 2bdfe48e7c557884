// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_EXCEPTIONS_H
#define PME_EXCEPTIONS_H

/// \file exceptions.h
/// The exception classes every check of the library throws.

#include <cstdio>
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

namespace internal {
// A number as messages print it: the shortest form up to 12 significant
// digits (std::to_string's fixed six decimals would show 1.0000000001 as
// 1.000000 and 1e-9 as 0.000000).
inline std::string number_text(double x)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}
// Text from a file as messages show it: control characters and bytes
// outside ASCII as \xNN (so that a message stays one printable line), cut
// after 40 characters.
inline std::string printable(const std::string& text)
{
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for(std::size_t i = 0; i < text.size() && i < 40; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if(c >= 0x20 && c < 0x7f) out += char(c);
    else
    {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if(text.size() > 40) out += "...";
  return out;
}
} // namespace internal

} // namespace Poisson_mesh_editing

#endif // PME_EXCEPTIONS_H
