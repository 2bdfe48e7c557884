// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_INDEXED_MESH_H
#define PME_INTERNAL_INDEXED_MESH_H

// Deprecated: kept so that code written against the earlier layout compiles.
// The types are in <Poisson_mesh_editing/types.h>, the class and
// read_indexed_mesh() in <Poisson_mesh_editing/Indexed_mesh.h>, the rings in
// <Poisson_mesh_editing/topology.h>.

#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/topology.h>

namespace Poisson_mesh_editing {
namespace internal {
using Poisson_mesh_editing::Indexed_mesh;
using Poisson_mesh_editing::canonical_triangle;
using Poisson_mesh_editing::vertex_rings;
} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_INDEXED_MESH_H
