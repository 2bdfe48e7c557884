// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_CGAL_LAB_SCENE_POISSON_HANDLE_ITEM_H
#define PME_CGAL_LAB_SCENE_POISSON_HANDLE_ITEM_H

// A boundary condition of the Poisson deformation, as a CGAL Lab item: its
// vertices drawn as points, and a manipulated frame at their centroid that
// the user drags and turns with Ctrl and the mouse (as CGAL's own handles
// in the Edit plugin). The plugin reads the frame and moves the condition.

#include <CGAL/Three/Point_container.h>
#include <CGAL/Three/Scene_item_rendering_helper.h>
#include <CGAL/Three/Three.h>
#include <CGAL/Three/Viewer_interface.h>
#include <CGAL/Qt/camera.h>
#include <CGAL/Qt/manipulatedFrame.h>

#include <QString>

#include <memory>
#include <vector>

class Scene_poisson_handle_item : public CGAL::Three::Scene_item_rendering_helper
{
  Q_OBJECT
public:
  /// `editable`: a frame to drag (false: a fixed condition, drawn only).
  Scene_poisson_handle_item(const std::vector<CGAL::qglviewer::Vec>& points, bool editable)
    : editable_(editable)
  {
    setPointContainer(0, new CGAL::Three::Point_container(CGAL::Three::Viewer_interface::PROGRAM_NO_SELECTION, false));
    set_points(points);
    CGAL::qglviewer::Vec c(0, 0, 0);
    for(const auto& p : points) c += p;
    if(!points.empty()) c /= double(points.size());
    centre_ = c;
    frame_->setPosition(c + offset());
    // A quick turn must not leave the frame spinning after the release (it
    // would go on deforming): as CGAL's own deformation handles.
    frame_->setSpinningSensitivity(1000);
    setRenderingMode(Points);
  }

  /// The viewer's offset (CGAL Lab draws world coordinates minus it).
  static CGAL::qglviewer::Vec offset() { return CGAL::Three::Three::mainViewer()->offset(); }

  /// Replaces the drawn points (world coordinates).
  void set_points(const std::vector<CGAL::qglviewer::Vec>& points)
  {
    points_ = points;
    invalidateOpenGLBuffers();
  }
  /// The centroid of the condition's original vertices.
  const CGAL::qglviewer::Vec& centre() const { return centre_; }

  Scene_item* clone() const override { return nullptr; }
  QString toolTip() const override
  {
    return editable_ ? QString("<p>An editable condition of the Poisson deformation.</p>"
                               "<p>Keep <b>Ctrl</b> pressed and drag to move it (left button: turn, "
                               "right button: translate).</p>")
                     : QString("<p>A fixed condition of the Poisson deformation.</p>");
  }
  bool supportsRenderingMode(RenderingMode m) const override { return m == Points; }
  bool isEmpty() const override { return points_.empty(); }
  bool manipulatable() const override { return editable_; }
  ManipulatedFrame* manipulatedFrame() override { return editable_ ? frame_.get() : nullptr; }

  void compute_bbox() const override
  {
    if(points_.empty()) return;
    double lo[3] = {points_[0].x, points_[0].y, points_[0].z}, hi[3] = {lo[0], lo[1], lo[2]};
    for(const auto& p : points_)
      for(int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    setBbox(Bbox(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]));
  }

  void computeElements() const override
  {
    const CGAL::qglviewer::Vec o = offset();
    buffer_.clear();
    for(const auto& p : points_)
      for(int k = 0; k < 3; ++k) buffer_.push_back(float(p[k] + o[k]));
    getPointContainer(0)->allocate(CGAL::Three::Point_container::Vertices, buffer_.data(),
                                   static_cast<int>(buffer_.size() * sizeof(float)));
    setBuffersFilled(true);
  }

  void initializeBuffers(CGAL::Three::Viewer_interface* viewer) const override
  {
    getPointContainer(0)->initializeBuffers(viewer);
    getPointContainer(0)->setFlatDataSize(buffer_.size());
  }

  void drawPoints(CGAL::Three::Viewer_interface* viewer) const override
  {
    if(!visible()) return;
    if(!isInit(viewer)) initGL(viewer);
    if(getBuffersFilled() && !getBuffersInit(viewer))
    {
      initializeBuffers(viewer);
      setBuffersInit(viewer, true);
    }
    if(!getBuffersFilled())
    {
      computeElements();
      initializeBuffers(viewer);
    }
    GLfloat size;
    viewer->glGetFloatv(GL_POINT_SIZE, &size);
    viewer->setGlPointSize(GLfloat(6));
    getPointContainer(0)->setColor(color());
    getPointContainer(0)->draw(viewer, true);
    viewer->setGlPointSize(size);
  }

  void invalidateOpenGLBuffers() override
  {
    setBuffersFilled(false);
    getPointContainer(0)->reset_vbos(ALL);
    compute_bbox();
  }

private:
  bool editable_;
  std::vector<CGAL::qglviewer::Vec> points_;
  CGAL::qglviewer::Vec centre_;
  std::unique_ptr<ManipulatedFrame> frame_ = std::make_unique<ManipulatedFrame>();
  mutable std::vector<float> buffer_;
};

#endif // PME_CGAL_LAB_SCENE_POISSON_HANDLE_ITEM_H
