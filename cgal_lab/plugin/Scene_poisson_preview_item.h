// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_CGAL_LAB_SCENE_POISSON_PREVIEW_ITEM_H
#define PME_CGAL_LAB_SCENE_POISSON_PREVIEW_ITEM_H

// What a drag shows: the deformed mesh as indexed, smooth-shaded
// triangles whose index buffer is made once; each update refills only the
// positions and the vertex normals. A surface mesh item rebuilds all its
// buffers (flat, smooth, edges, statistics) on every change, which costs
// more than the solve at 100K vertices; the plugin updates that item at
// the end of the drag.

#include "SMesh_type.h"

#include <CGAL/Three/Scene_item_rendering_helper.h>
#include <CGAL/Three/Three.h>
#include <CGAL/Three/Triangle_container.h>
#include <CGAL/Three/Viewer_interface.h>

#include <algorithm>
#include <vector>

class Scene_poisson_preview_item : public CGAL::Three::Scene_item_rendering_helper
{
  Q_OBJECT
public:
  explicit Scene_poisson_preview_item(const SMesh& m)
  {
    setTriangleContainer(0, new CGAL::Three::Triangle_container(CGAL::Three::Viewer_interface::PROGRAM_WITH_LIGHT, true));
    for(SMesh::Face_index f : faces(m))
      for(SMesh::Vertex_index v : vertices_around_face(halfedge(f, m), m)) indices_.push_back(unsigned(v.idx()));
    setRenderingMode(Gouraud);
    set_points(m);
  }

  /// Reads the mesh's current positions (same connectivity as at construction).
  void set_points(const SMesh& m)
  {
    const CGAL::qglviewer::Vec o = CGAL::Three::Three::mainViewer()->offset();
    const std::size_t n = num_vertices(m);
    positions_.resize(3 * n);
    normals_.assign(3 * n, 0.0f);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for(SMesh::Vertex_index v : vertices(m))
    {
      const Point_3& p = m.point(v);
      for(int k = 0; k < 3; ++k)
      {
        positions_[3 * v.idx() + k] = float(p[k] + o[k]);
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    // Area-weighted vertex normals: the sum of the incident faces' cross products.
    for(std::size_t t = 0; t + 2 < indices_.size(); t += 3)
    {
      const float* a = &positions_[3 * indices_[t]];
      const float* b = &positions_[3 * indices_[t + 1]];
      const float* c = &positions_[3 * indices_[t + 2]];
      const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const float nx = u[1] * w[2] - u[2] * w[1], ny = u[2] * w[0] - u[0] * w[2], nz = u[0] * w[1] - u[1] * w[0];
      for(int i = 0; i < 3; ++i)
      {
        float* nv = &normals_[3 * indices_[t + i]];
        nv[0] += nx;
        nv[1] += ny;
        nv[2] += nz;
      }
    }
    setBbox(Bbox(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]));
    setBuffersFilled(false);
    getTriangleContainer(0)->reset_vbos(Gl_data_names(GEOMETRY) | NORMALS);
    Q_EMIT redraw();
  }

  Scene_item* clone() const override { return nullptr; }
  QString toolTip() const override { return QString("<p>The deformed mesh while a handle is dragged.</p>"); }
  bool supportsRenderingMode(RenderingMode m) const override { return m == Gouraud; }
  bool isEmpty() const override { return indices_.empty(); }
  void compute_bbox() const override {}

  void computeElements() const override
  {
    auto* c = getTriangleContainer(0);
    c->allocate(CGAL::Three::Triangle_container::Vertex_indices, indices_.data(),
                static_cast<int>(indices_.size() * sizeof(unsigned)));
    c->allocate(CGAL::Three::Triangle_container::Smooth_vertices, positions_.data(),
                static_cast<int>(positions_.size() * sizeof(float)));
    c->allocate(CGAL::Three::Triangle_container::Smooth_normals, normals_.data(),
                static_cast<int>(normals_.size() * sizeof(float)));
    setBuffersFilled(true);
  }
  void initializeBuffers(CGAL::Three::Viewer_interface* viewer) const override
  {
    getTriangleContainer(0)->initializeBuffers(viewer);
    getTriangleContainer(0)->setIdxSize(indices_.size());
  }
  void draw(CGAL::Three::Viewer_interface* viewer) const override
  {
    if(!visible()) return;
    if(!isInit(viewer) && viewer->context()->isValid()) initGL(viewer);
    if(!getBuffersFilled())
    {
      computeElements();
      initializeBuffers(viewer);
      setBuffersInit(viewer, true);
    }
    else if(!getBuffersInit(viewer))
    {
      initializeBuffers(viewer);
      setBuffersInit(viewer, true);
    }
    getTriangleContainer(0)->setColor(color());
    getTriangleContainer(0)->setAlpha(alpha());
    getTriangleContainer(0)->draw(viewer, true);
  }
  void invalidateOpenGLBuffers() override
  {
    setBuffersFilled(false);
    getTriangleContainer(0)->reset_vbos(ALL);
  }

private:
  mutable std::vector<unsigned> indices_;  // mutable: CGAL Lab's allocate() takes non-const data
  mutable std::vector<float> positions_, normals_;
};

#endif // PME_CGAL_LAB_SCENE_POISSON_PREVIEW_ITEM_H
