// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Poisson editing in CGAL Lab: one plugin, one "Poisson editing" menu and
// one dock widget with a tab per capability of the library:
//   - shape interpolation between two selected compatible meshes (a t
//     slider updating a third item live, local morphing from a vertex
//     selection, export of a frame sequence);
//   - deformation by generalized boundary conditions (fixed and editable
//     conditions from selection items, each editable one a handle item
//     with a manipulated frame; every drag is one update through the kept
//     factorization);
//   - normal-driven denoising and smoothing of a mesh or of its selected faces;
//   - merging two selected meshes at their borders.
// Every operation computes into copies and changes the scene only once it
// has succeeded; an error is one line in the message area.
//
// Besides the menu and the dock, the plugin has slots for CGAL Lab's
// script interface (the headless check, cgal_lab/check/session.js, drives
// the same code through them).

#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/Poisson_merger.h>

#include "Scene_poisson_handle_item.h"
#include "Scene_poisson_preview_item.h"
#include "Scene_polyhedron_selection_item.h"
#include "Scene_surface_mesh_item.h"

#include <CGAL/Three/Polyhedron_demo_plugin_helper.h>
#include <CGAL/Three/Three.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QtPlugin>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace PME = Poisson_mesh_editing;
using CGAL::Three::Three;
using Vertex = SMesh::Vertex_index;
using Face = SMesh::Face_index;

namespace {

// Writes `m` as OFF, 17 digits, through a temporary file renamed at the end:
// on failure the file at `path` is as it was.
bool write_off_atomically(const SMesh& m, const QString& path, QString& error)
{
  const QString tmp = path + ".partial";
  {
    std::ofstream out(tmp.toStdString());
    if(!out || !CGAL::IO::write_OFF(out, m, CGAL::parameters::stream_precision(17)) || !(out << std::flush))
    {
      std::remove(tmp.toStdString().c_str());
      error = "cannot write " + path;
      return false;
    }
  }
  if(std::rename(tmp.toStdString().c_str(), path.toStdString().c_str()) != 0)
  {
    std::remove(tmp.toStdString().c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}

// Copies rows of `X` (one per vertex, in the mesh's vertex order) into `m`.
void write_points(const PME::Point_matrix& X, SMesh& m)
{
  Eigen::Index i = 0;
  for(Vertex v : vertices(m))
  {
    m.point(v) = Point_3(X(i, 0), X(i, 1), X(i, 2));
    ++i;
  }
}

// Drags solve on a coarse level of this many vertices by default: at 100K
// vertices a drag then costs about a tenth of the library's time at full
// resolution; the release solves on the whole mesh.
constexpr int default_drag_level = 10000;

// A deformation session's settings on a mesh of `n` vertices with drags on
// a coarse level of `drag_level` vertices (0: at full resolution). The
// pyramid is kept for the session; multiresolution is switched on for
// drags only. A mesh smaller than twice the level drags at full resolution.
// (test/test_cgal_lab_check.cpp gives the one-call function the same.)
Poisson_mesh_editing::Deformation_settings deformation_settings(std::size_t n, int drag_level)
{
  Poisson_mesh_editing::Deformation_settings s;
  if(drag_level > 0 && n >= 2 * std::size_t(drag_level)) s.multiresolution.coarse_vertices = std::size_t(drag_level);
  return s;
}

// The vertices of the border loop through `v`, in the loop's order; empty
// if `v` is not on a border.
std::vector<Vertex> border_loop_through(const SMesh& m, Vertex v)
{
  std::vector<Vertex> loop;
  for(SMesh::Halfedge_index h : CGAL::halfedges_around_target(v, m))
    if(is_border(h, m))
    {
      SMesh::Halfedge_index g = h;
      do
      {
        loop.push_back(target(g, m));
        g = next(g, m);
      } while(g != h);
      break;
    }
  return loop;
}

// The vertices of `selected` (on mesh `m`, called `which` in errors) in
// their order along the border they are on.
template <class VertexSet>
std::vector<Vertex> in_border_order(const SMesh& m, const VertexSet& selected, const std::string& which)
{
  if(selected.empty()) throw Poisson_mesh_editing::Invalid_input("merge: key pairs: no vertex selected on " + which);
  const Vertex first = *std::min_element(selected.begin(), selected.end());
  const std::vector<Vertex> loop = border_loop_through(m, first);
  if(loop.empty())
    throw Poisson_mesh_editing::Invalid_input("merge: key pairs: vertex " + std::to_string(std::size_t(first)) + " of " +
                                              which + " is not on its border");
  std::vector<Vertex> ordered;
  for(Vertex v : loop)
    if(selected.count(v)) ordered.push_back(v);
  if(ordered.size() != selected.size())
    for(Vertex v : selected)
      if(std::find(ordered.begin(), ordered.end(), v) == ordered.end())
        throw Poisson_mesh_editing::Invalid_input(
          "merge: key pairs: vertex " + std::to_string(std::size_t(v)) + " of " + which +
          (border_loop_through(m, v).empty() ? " is not on its border"
                                             : " is on another border than vertex " + std::to_string(std::size_t(first))));
  return ordered;
}

// Key pairs from border vertices selected on A and on B: both in border
// order, paired with the cyclic shift and direction that bring the pairs
// closest about the two sets' centroids (the parts need not touch).
std::vector<std::pair<std::size_t, std::size_t>> pair_in_border_order(const SMesh& a, const std::vector<Vertex>& va,
                                                                      const SMesh& b, const std::vector<Vertex>& vb)
{
  const std::size_t k = va.size();
  if(vb.size() != k)
    throw Poisson_mesh_editing::Invalid_input("merge: key pairs: " + std::to_string(k) + " vertices selected on A against " +
                                              std::to_string(vb.size()) + " on B");
  auto position = [](const SMesh& m, Vertex v) {
    const Point_3& p = m.point(v);
    return Eigen::Vector3d(p.x(), p.y(), p.z());
  };
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < k; ++i)
  {
    ca += position(a, va[i]) / double(k);
    cb += position(b, vb[i]) / double(k);
  }
  // The B vertex paired with A's i-th: along B's border order or against it.
  auto partner = [k](std::size_t i, std::size_t shift, int direction) {
    return direction > 0 ? (shift + i) % k : (shift + k - i) % k;
  };
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_shift = 0;
  int best_direction = 1;
  for(int direction : {1, -1})
    for(std::size_t shift = 0; shift < k; ++shift)
    {
      double cost = 0.0;
      for(std::size_t i = 0; i < k; ++i)
      {
        cost += ((position(a, va[i]) - ca) - (position(b, vb[partner(i, shift, direction)]) - cb)).squaredNorm();
      }
      if(cost < best)
      {
        best = cost;
        best_shift = shift;
        best_direction = direction;
      }
    }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for(std::size_t i = 0; i < k; ++i)
    pairs.emplace_back(std::size_t(va[i]), std::size_t(vb[partner(i, best_shift, best_direction)]));
  return pairs;
}

double diagonal(const SMesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

} // namespace

class Poisson_editing_plugin : public QObject, public CGAL::Three::Polyhedron_demo_plugin_helper
{
  Q_OBJECT
  Q_INTERFACES(CGAL::Three::Polyhedron_demo_plugin_interface)
  Q_PLUGIN_METADATA(IID "com.geometryfactory.PolyhedronDemo.PluginInterface/1.0")

public:
  void init(QMainWindow* mw, CGAL::Three::Scene_interface* scene, Messages_interface*) override
  {
    this->mw = mw;
    this->scene = scene;
    auto action = [&](const char* name, const char* text, auto slot) {
      QAction* a = new QAction(tr(text), mw);
      a->setObjectName(name);
      a->setProperty("subMenuName", "Poisson editing");
      connect(a, &QAction::triggered, this, slot);
      actions_ << a;
      return a;
    };
    interpolate_action_ = action("actionPoissonInterpolation", "Shape interpolation", &Poisson_editing_plugin::start_interpolation);
    action("actionPoissonDeformation", "Deformation by boundary conditions",
                            &Poisson_editing_plugin::start_deformation);
    filter_action_ = action("actionPoissonFilter", "Denoise or smooth by normals", &Poisson_editing_plugin::run_filter);
    merge_action_ = action("actionPoissonMerge", "Merge at borders", &Poisson_editing_plugin::run_merge);
    build_dock();
  }

  QList<QAction*> actions() const override { return actions_; }

  bool applicable(QAction* a) const override
  {
    Scene_surface_mesh_item *first = nullptr, *second = nullptr;
    if(a == interpolate_action_ || a == merge_action_) return two_selected_meshes(first, second);
    if(a == filter_action_) return mesh_item(scene->mainSelectionIndex()) || selection_item(scene->mainSelectionIndex());
    return mesh_item(scene->mainSelectionIndex()) != nullptr;
  }

  bool eventFilter(QObject* o, QEvent* e) override
  {
    // The end of a drag: the refined update, when refinement is kept for it.
    if(e->type() == QEvent::MouseButtonRelease && drag_pending_ && deformation_) update_deformation(true);
    return QObject::eventFilter(o, e);
  }

public Q_SLOTS:
  // ---- the four operations (the menu's actions) -------------------------

  /// Starts interpolation between the two selected meshes (the first
  /// selected is the source): a new item shows the in-between at the t
  /// slider. With "Region only", the source's selection item gives the region.
  void start_interpolation()
  {
    Scene_surface_mesh_item *src = nullptr, *tgt = nullptr;
    if(!two_selected_meshes(src, tgt)) return fail("shape interpolation: select two surface meshes (source, then target)");
    attempt([&] {
      auto psi = std::make_unique<PME::Poisson_shape_interpolator<SMesh>>(*src->face_graph(), *tgt->face_graph());
      if(region_only_->isChecked())
      {
        Scene_polyhedron_selection_item* region = selection_of(src);
        if(!region || region->selected_vertices.empty())
          throw PME::Invalid_input("no vertex selected on " + src->name().toStdString() + " for the region");
        std::vector<Vertex> vs(region->selected_vertices.begin(), region->selected_vertices.end());
        psi->set_transition_function(
          PME::region_transition(*src->face_graph(), vs, ramp_width_->value() * diagonal(*src->face_graph())));
      }
      psi_ = std::move(psi);
      auto* frame = new Scene_surface_mesh_item(*src->face_graph());
      frame->setName(src->name() + " to " + tgt->name());
      frame->setColor(QColor(120, 170, 230));
      psi_frame_ = frame;
      last_item_ = scene->addItem(frame);
      connect(frame, &QObject::destroyed, this, [this, frame] {
        if(psi_frame_ == frame) psi_frame_ = nullptr;
      });
      tabs_->setCurrentIndex(0);
      dock_->show();
      update_interpolation();
    });
  }

  /// Starts a deformation session on the selected mesh: a copy receives
  /// the deformation; conditions are then added from selection items.
  void start_deformation()
  {
    Scene_surface_mesh_item* item = mesh_item(scene->mainSelectionIndex());
    if(!item) return fail("deformation: select a surface mesh");
    attempt([&] {
      end_deformation();
      auto* copy = new Scene_surface_mesh_item(*item->face_graph());
      const PME::Deformation_settings s = deformation_settings(num_vertices(*item->face_graph()), drag_level_->value());
      std::unique_ptr<PME::Poisson_deformation<SMesh>> d;
      try
      {
        d = std::make_unique<PME::Poisson_deformation<SMesh>>(*copy->face_graph(), PME::parameters::deformation_settings(s));
      }
      catch(...)
      {
        delete copy;
        throw;
      }
      deformation_ = std::move(d);
      deform_source_ = item;
      copy->setName(item->name() + " (Poisson deformed)");
      copy->setColor(QColor(230, 170, 110));
      deformed_ = copy;
      last_item_ = scene->addItem(copy);
      connect(copy, &QObject::destroyed, this, [this, copy] {
        if(deformed_ == copy) end_deformation();
      });
      tabs_->setCurrentIndex(1);
      dock_->show();
      deform_status_->setText(tr("Add conditions from selection items of %1.").arg(item->name()));
    });
  }

  /// Denoises (or smooths) the selected mesh, or the selected faces of a selection item, in place.
  void run_filter()
  {
    const int index = scene->mainSelectionIndex();
    Scene_surface_mesh_item* item = mesh_item(index);
    Scene_polyhedron_selection_item* region = selection_item(index);
    if(region) item = region->polyhedron_item();
    if(!item) return fail("normal filter: select a surface mesh or a selection of faces");
    tabs_->setCurrentIndex(2);
    dock_->show();
    attempt([&] {
      SMesh result = *item->face_graph();
      const auto np = PME::parameters::sigma_g(sigma_g_->value() * M_PI / 180.0,
                                               PME::parameters::sigma_f(sigma_f_->value(),
                                                                        CGAL::parameters::number_of_iterations(iterations_->value())));
      const bool smooth = filter_kind_->currentIndex() == 1;
      PME::Filter_report r;
      if(region)
      {
        if(region->selected_facets.empty()) throw PME::Invalid_input("no face selected in " + region->name().toStdString());
        std::vector<Face> fs(region->selected_facets.begin(), region->selected_facets.end());
        r = smooth ? PME::smooth_by_normals(fs, result, np) : PME::denoise_by_normals(fs, result, np);
      }
      else
        r = smooth ? PME::smooth_by_normals(result, np) : PME::denoise_by_normals(result, np);
      for(Vertex v : vertices(result)) item->face_graph()->point(v) = result.point(v);
      changed(item);
      last_item_ = scene->item_id(item);
      Three::information(tr("Poisson editing: %1 %2: %3 solves, %4 vertices moved")
                           .arg(smooth ? "smoothed" : "denoised")
                           .arg(item->name())
                           .arg(r.iterations)
                           .arg(r.moved_vertices));
    });
  }

  /// Merges the two selected meshes (the first is A, the part) at their borders into a new item.
  void run_merge()
  {
    Scene_surface_mesh_item *a = nullptr, *b = nullptr;
    if(!two_selected_meshes(a, b)) return fail("merge: select two surface meshes (the part A, then B)");
    tabs_->setCurrentIndex(3);
    dock_->show();
    attempt([&] {
      PME::Merge_settings s = merge_settings();
      if(s.correspondence == PME::Seam_correspondence::Key_pairs)
      {
        Scene_polyhedron_selection_item *sa = selection_of(a), *sb = selection_of(b);
        if(!sa || !sb)
          throw PME::Invalid_input("merge: key pairs: select border vertices on " + (sa ? b : a)->name().toStdString() +
                                   " (a selection item of it)");
        s.key_pairs = pair_in_border_order(
          *a->face_graph(), in_border_order(*a->face_graph(), sa->selected_vertices, "A (" + a->name().toStdString() + ")"),
          *b->face_graph(), in_border_order(*b->face_graph(), sb->selected_vertices, "B (" + b->name().toStdString() + ")"));
      }
      SMesh merged;
      const PME::Merge_report r =
        PME::merge_at_boundaries(*a->face_graph(), *b->face_graph(), merged, PME::parameters::merge_settings(s));
      auto* item = new Scene_surface_mesh_item(std::move(merged));
      item->setName(a->name() + " + " + b->name());
      item->setColor(QColor(150, 200, 140));
      last_item_ = scene->addItem(item);
      Three::information(tr("Poisson editing: merged %1 and %2: %3 vertices, seam of %4 vertices, largest seam gap %5")
                           .arg(a->name())
                           .arg(b->name())
                           .arg(r.vertices)
                           .arg(r.seam_vertices)
                           .arg(r.max_seam_gap));
    });
  }

  // ---- deformation: conditions and handles ------------------------------

  /// Adds the selected vertices (and those of the selected faces) of the
  /// selected selection item as a fixed condition.
  void add_fixed_condition() { add_condition(false); }
  /// The same, as an editable condition with its handle item.
  void add_editable_condition() { add_condition(true); }

  /// Ends the deformation session (the deformed item stays).
  void end_deformation()
  {
    for(Handle& h : handles_)
      if(h.item) scene->erase(scene->item_id(h.item));
    handles_.clear();
    if(preview_) scene->erase(scene->item_id(preview_));
    preview_ = nullptr;
    deformation_.reset();
    deformed_ = nullptr;
    deform_source_ = nullptr;
  }

  // ---- for scripts ------------------------------------------------------

  /// Selects the items of the given indices (the first is the main one).
  void selectItems(const QVariantList& indices)
  {
    QList<int> l;
    for(const QVariant& v : indices) l << v.toInt();
    QMetaObject::invokeMethod(mw, "selectSceneItems", Q_ARG(QList<int>, l));
  }
  /// Makes a selection item on mesh item `index` with the given vertex and
  /// face indices; returns its index, or -1 with an error line (nothing
  /// added) if `index` is not a surface mesh or an index is out of range.
  int makeSelection(int index, const QVariantList& vertex_indices, const QVariantList& face_indices)
  {
    Scene_surface_mesh_item* item = mesh_item(index);
    if(!item)
    {
      fail(QString("selection: item %1 is not a surface mesh").arg(index));
      return -1;
    }
    const SMesh& m = *item->face_graph();
    // Checked first: on a bad index nothing is added.
    for(const QVariant& v : vertex_indices)
      if(!(v.toDouble() >= 0 && v.toDouble() < double(num_vertices(m))))
      {
        fail(QString("selection: vertex %1 is not a vertex of %2").arg(v.toString(), item->name()));
        return -1;
      }
    for(const QVariant& f : face_indices)
      if(!(f.toDouble() >= 0 && f.toDouble() < double(num_faces(m))))
      {
        fail(QString("selection: face %1 is not a face of %2").arg(f.toString(), item->name()));
        return -1;
      }
    auto* sel = new Scene_polyhedron_selection_item(item, mw);
    for(const QVariant& v : vertex_indices) sel->selected_vertices.insert(Vertex(v.toUInt()));
    for(const QVariant& f : face_indices) sel->selected_facets.insert(Face(f.toUInt()));
    sel->invalidateOpenGLBuffers();
    sel->setName(item->name() + " selection");
    // CGAL Lab's selection plugin keeps a new selection item only while its
    // mesh is the selected item.
    scene->setSelectedItem(index);
    return scene->addItem(sel);
  }
  /// Reads the OFF file `path` into a new surface mesh item; returns its
  /// index, or -1 with an error line (nothing added). Scripts load their
  /// meshes with it, so that a session needs no IO plugin of CGAL Lab.
  int loadMesh(const QString& path)
  {
    auto m = std::make_unique<SMesh>();
    if(!CGAL::IO::read_OFF(path.toStdString(), *m) || num_faces(*m) == 0)
    {
      fail("load: cannot read " + path + " as a surface mesh (OFF)");
      return -1;
    }
    auto* item = new Scene_surface_mesh_item(m.release());
    item->setName(QFileInfo(path).completeBaseName());
    return last_item_ = scene->addItem(item);
  }
  /// The index of the item the last operation made or changed.
  int lastItem() const { return last_item_; }
  /// The number of items in the scene.
  int itemCount() const { return scene->numberOfEntries(); }
  /// Writes surface mesh item `index` as OFF (17 digits); false on failure.
  bool saveItem(int index, const QString& path)
  {
    Scene_surface_mesh_item* item = mesh_item(index);
    QString error;
    if(!item) error = QString("save: item %1 is not a surface mesh").arg(index);
    else if(write_off_atomically(*item->face_graph(), path, error)) return true;
    fail(error);
    return false;
  }
  /// Redraws and saves a screenshot of the main window.
  bool screenshot(const QString& path)
  {
    Three::mainViewer()->update();
    QApplication::processEvents();
    return mw->grab().save(path);
  }
  /// Sets the interpolation time (the slider, 0 to 1).
  void setInterpolationTime(double t) { t_slider_->setValue(int(std::lround(t * t_slider_->maximum()))); }
  /// Writes `count` frames, t from 0 to 1, into `folder` as frame_000.off, ...
  bool exportFrames(const QString& folder, int count) { return export_frames(folder, count); }
  /// Sets the filter: `kind` "denoise" or "smooth", sigma_g in degrees, sigma_f, iterations.
  void setFilter(const QString& kind, double sigma_g_degrees, double sigma_f, int iterations)
  {
    filter_kind_->setCurrentIndex(kind == "smooth" ? 1 : 0);
    sigma_g_->setValue(sigma_g_degrees);
    sigma_f_->setValue(sigma_f);
    iterations_->setValue(iterations);
  }
  /// Sets the merge correspondence: "arc-length", "projection", "cylinder"
  /// or "key-pairs" (from a selection item of each mesh: as many border
  /// vertices on A as on B, paired in order along the borders).
  void setMerge(const QString& correspondence, double dx, double dy, double dz)
  {
    correspondence_->setCurrentIndex(correspondence == "projection" ? 1
                                     : correspondence == "cylinder" ? 2
                                     : correspondence == "key-pairs" ? 3
                                                                     : 0);
    direction_[0]->setValue(dx);
    direction_[1]->setValue(dy);
    direction_[2]->setValue(dz);
  }
  /// Sets the deformation options read at the start of a session: rigidity
  /// refinement, and whether a drag updates with it or only its release.
  void setDeformationOptions(bool refine, bool refine_while_dragging)
  {
    refine_->setChecked(refine);
    refine_dragging_->setChecked(refine_while_dragging);
  }
  /// Sets the coarse level drags solve on (read when a session starts):
  /// its number of vertices, or 0 for drags at full resolution.
  void setDragLevel(int vertices) { drag_level_->setValue(vertices); }
  /// Moves editable condition `k` as a drag does: its frame turned by
  /// `angle` degrees about (ax, ay, az) and translated by (tx, ty, tz).
  /// Returns the update's time in milliseconds (-1 if `k` is not a handle).
  double moveHandle(int k, double ax, double ay, double az, double angle, double tx, double ty, double tz)
  {
    Handle* h = handle(k);
    if(!h) return -1;
    const CGAL::qglviewer::Vec o = Scene_poisson_handle_item::offset();
    const CGAL::qglviewer::Quaternion q(CGAL::qglviewer::Vec(ax, ay, az), angle * M_PI / 180.0);
    // A frame as the user sees it: the update (run by the frame's modified()
    // signal, as a mouse drag runs it), the redraw and its composition.
    QElapsedTimer timer;
    timer.start();
    h->item->manipulatedFrame()->setPositionAndOrientation(h->item->centre() + o + CGAL::qglviewer::Vec(tx, ty, tz), q);
    QApplication::processEvents();
    Three::mainViewer()->makeCurrent();
    Three::mainViewer()->glFinish();
    last_frame_ms_ = double(timer.nsecsElapsed()) * 1e-6;
    return last_frame_ms_;
  }
  /// The time of the last `moveHandle()`: update, redraw and composition, in milliseconds.
  double lastFrameMs() const { return last_frame_ms_; }
  /// Scales editable condition `k` by `s` about its moved centre (the dock's scale box).
  void scaleHandle(int k, double s)
  {
    if(Handle* h = handle(k))
    {
      h->scale = s;
      update_deformation(true);
    }
  }
  /// Drags editable condition `k` with the mouse, as a person does: selects
  /// its handle item (CGAL Lab then gives its frame to the viewer) and sends
  /// the viewer a Ctrl + button press at its centre, `steps` moves to
  /// (dx, dy) pixels away and the release; the right button moves the
  /// handle, the left one (`turn`) turns it. Returns the number of
  /// deformation updates the drag made, its release included (-1 if `k` is
  /// not a handle).
  int mouseDrag(int k, int dx, int dy, bool turn, int steps)
  {
    Handle* h = handle(k);
    if(!h) return -1;
    QMetaObject::invokeMethod(mw, "selectSceneItems", Q_ARG(QList<int>, QList<int>{scene->item_id(h->item)}));
    QApplication::processEvents();
    QWidget* viewer = Three::mainViewer();
    const Qt::MouseButton button = turn ? Qt::LeftButton : Qt::RightButton;
    const QPoint start(viewer->width() / 2, viewer->height() / 2);
    const int before = updates_;
    auto send = [&](QEvent::Type type, const QPoint& at, Qt::MouseButtons held) {
      QMouseEvent e(type, at, viewer->mapToGlobal(at), button, held, Qt::ControlModifier);
      QApplication::sendEvent(viewer, &e);
      QApplication::processEvents();
    };
    send(QEvent::MouseButtonPress, start, button);
    for(int i = 1; i <= steps; ++i) send(QEvent::MouseMove, start + QPoint(dx * i / steps, dy * i / steps), button);
    send(QEvent::MouseButtonRelease, start + QPoint(dx, dy), Qt::NoButton);
    return updates_ - before;
  }
  /// Whether the last deformation update was a release's (with refinement when it is on).
  bool lastUpdateRefined() const { return updates_ > 0 && !drag_pending_; }
  /// The similarity editable condition `k` is at, as 16 numbers (a 4 x 4
  /// matrix, row by row); empty if `k` is not a handle.
  QVariantList handleMotion(int k)
  {
    QVariantList l;
    if(Handle* h = handle(k))
    {
      const Eigen::Matrix4d T = motion(*h);
      for(int i = 0; i < 4; ++i)
        for(int j = 0; j < 4; ++j) l << T(i, j);
    }
    return l;
  }
  /// Ends a drag: the update with refinement when drags skip it.
  void releaseHandle()
  {
    if(deformation_) update_deformation(true);
  }
  /// Sets local morphing: from the source's vertex selection, with a ramp
  /// of `width` bounding-box diagonals (read when interpolation starts).
  void setRegionOnly(bool on, double width)
  {
    region_only_->setChecked(on);
    ramp_width_->setValue(width);
  }
  /// Shows the items of the given indices only, and frames them (with
  /// `setViewDirection()`).
  void showOnly(const QVariantList& indices)
  {
    CGAL::Bbox_3 box;
    for(int i = 0; i < scene->numberOfEntries(); ++i)
    {
      bool shown = false;
      for(const QVariant& v : indices) shown = shown || v.toInt() == i;
      scene->item(i)->setVisible(shown);
      if(shown && !scene->item(i)->isEmpty())
      {
        const CGAL::Three::Scene_item::Bbox b = scene->item(i)->bbox();
        box += CGAL::Bbox_3(b.xmin(), b.ymin(), b.zmin(), b.xmax(), b.ymax(), b.zmax());
      }
    }
    // Frames the shown items (the scene's box holds every item).
    if(box.xmin() <= box.xmax())
    {
      const CGAL::qglviewer::Vec o = Scene_poisson_handle_item::offset();
      Three::mainViewer()->camera()->setSceneBoundingBox(CGAL::qglviewer::Vec(box.xmin(), box.ymin(), box.zmin()) + o,
                                                         CGAL::qglviewer::Vec(box.xmax(), box.ymax(), box.zmax()) + o);
    }
  }
  /// The last error line (empty if none since the last call).
  QString takeLastError()
  {
    QString e = last_error_;
    last_error_.clear();
    return e;
  }
  /// Writes `text` into the file `path` (for a script's report); false on failure.
  bool writeText(const QString& path, const QString& text)
  {
    std::ofstream out(path.toStdString());
    out << text.toStdString();
    return bool(out << std::flush);
  }
  /// The time of the last deformation update, in milliseconds: in all
  /// (before the redraw, which `lastFrameMs()` includes), in the library
  /// (propagation and solve), and in the items' update.
  double lastUpdateMs() const { return last_update_ms_; }
  /// \copydoc lastUpdateMs
  double lastSolveMs() const { return last_solve_ms_; }
  /// \copydoc lastUpdateMs
  double lastBuffersMs() const { return last_buffers_ms_; }
  /// Sets how item `index` is drawn: "flat", "flat+edges", "gouraud" or "wireframe".
  void setRenderingMode(int index, const QString& mode)
  {
    if(Scene_item* it = scene->item(index))
      it->setRenderingMode(mode == "flat"       ? Flat
                           : mode == "gouraud"  ? Gouraud
                           : mode == "wireframe" ? Wireframe
                                                 : FlatPlusEdges);
  }
  /// Looks along (x, y, z), z up (y up when looking along z), at the whole scene.
  void setViewDirection(double x, double y, double z)
  {
    CGAL::qglviewer::Camera* c = Three::mainViewer()->camera();
    c->setViewDirection(CGAL::qglviewer::Vec(x, y, z));
    c->setUpVector(std::abs(z) > 0.9 * std::sqrt(x * x + y * y + z * z) ? CGAL::qglviewer::Vec(0, 1, 0)
                                                                          : CGAL::qglviewer::Vec(0, 0, 1));
    c->showEntireScene();
  }
  /// The number of vertices of the deformed mesh (0 without a session).
  int deformedVertices() const { return deformed_ ? int(num_vertices(*deformed_->face_graph())) : 0; }

private:
  struct Handle
  {
    PME::Poisson_deformation<SMesh>::Condition condition;
    Scene_poisson_handle_item* item = nullptr;
    double scale = 1.0;
  };

  Scene_surface_mesh_item* mesh_item(int i) const { return qobject_cast<Scene_surface_mesh_item*>(scene->item(i)); }
  // The two selected items, in selection order, when both are surface meshes.
  bool two_selected_meshes(Scene_surface_mesh_item*& first, Scene_surface_mesh_item*& second) const
  {
    const QList<int> sel = scene->selectionIndices();
    if(sel.size() != 2) return false;
    first = mesh_item(sel[0]);
    second = mesh_item(sel[1]);
    return first && second;
  }
  Scene_polyhedron_selection_item* selection_item(int i) const
  {
    return qobject_cast<Scene_polyhedron_selection_item*>(scene->item(i));
  }
  // The selection item of `item`: the one selected if any, else the most
  // recent in the scene.
  Scene_polyhedron_selection_item* selection_of(Scene_surface_mesh_item* item) const
  {
    for(int i : scene->selectionIndices())
      if(Scene_polyhedron_selection_item* s = selection_item(i))
        if(s->polyhedron_item() == item) return s;
    for(int i = scene->numberOfEntries() - 1; i >= 0; --i)
      if(Scene_polyhedron_selection_item* s = selection_item(i))
        if(s->polyhedron_item() == item) return s;
    return nullptr;
  }
  Handle* handle(int k)
  {
    int e = 0;
    for(Handle& h : handles_)
      if(h.item && h.item->manipulatable() && e++ == k) return &h;
    return nullptr;
  }

  void fail(const QString& what)
  {
    last_error_ = what;
    Three::error("Poisson editing: " + what);
    std::cerr << "Poisson editing: " << what.toStdString() << std::endl;  // for scripts run from a terminal
  }

  // Runs `f`; a library error becomes one line in the message area.
  template <class F>
  void attempt(F&& f)
  {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try
    {
      f();
    }
    catch(const PME::Error& e)
    {
      fail(e.what());
    }
    catch(const std::exception& e)
    {
      fail(QString("internal error: ") + e.what());
    }
    QApplication::restoreOverrideCursor();
  }

  void changed(Scene_surface_mesh_item* item)
  {
    item->invalidateOpenGLBuffers();
    item->itemChanged();
  }

  void add_condition(bool editable)
  {
    if(!deformation_) return fail("deformation: start a deformation session first");
    Scene_polyhedron_selection_item* sel = selection_item(scene->mainSelectionIndex());
    if(!sel || sel->polyhedron_item() != deform_source_)
      return fail("deformation: select a selection item of " + deform_source_->name());
    std::vector<Vertex> vs(sel->selected_vertices.begin(), sel->selected_vertices.end());
    for(Face f : sel->selected_facets)
      for(Vertex v : vertices_around_face(halfedge(f, *deform_source_->face_graph()), *deform_source_->face_graph()))
        if(!sel->selected_vertices.count(v)) vs.push_back(v);
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    if(vs.empty()) return fail("deformation: " + sel->name() + " selects no vertex");
    attempt([&] {
      const PME::Propagation_settings p = propagation();
      Handle h;
      h.condition = editable ? deformation_->add_editable(vs, PME::Condition_shape::Region, p)
                             : deformation_->add_fixed(vs, PME::Condition_shape::Region, p);
      h.item = new Scene_poisson_handle_item(condition_points(h.condition), editable);
      h.item->setName(QString(editable ? "Poisson handle %1" : "Poisson fixed %1").arg(handles_.size()));
      h.item->setColor(editable ? QColor(230, 60, 60) : QColor(60, 60, 230));
      connect(h.item, &QObject::destroyed, this, [this, it = h.item] {
        for(Handle& x : handles_)
          if(x.item == it) x.item = nullptr;
      });
      if(editable)
        connect(h.item->manipulatedFrame(), &CGAL::qglviewer::ManipulatedFrame::modified, this,
                [this] { update_deformation(refine_dragging_->isChecked()); });
      handles_.push_back(h);
      scene->addItem(h.item);
      QElapsedTimer timer;
      timer.start();
      // The factorizations now, not at the first drag: the whole mesh's
      // (the release) and, for drags on a coarse level, the pyramid's.
      deformation_->prepare();
      if(drags_on_coarse_level())
      {
        PME::Deformation_settings s = deformation_->settings();
        s.multiresolution.enabled = true;
        deformation_->set_settings(s);
        deformation_->prepare();
        s.multiresolution.enabled = false;
        deformation_->set_settings(s);
      }
      deform_status_->setText(tr("%1 conditions; factored in %2 ms").arg(handles_.size()).arg(timer.elapsed()));
    });
  }

  // The similarity of handle `h` from its frame (and scale):
  // T(x) = p + s R (x - c), about the handle's centroid c, then moved with the frame to p.
  static Eigen::Matrix4d motion(const Handle& h)
  {
    CGAL::qglviewer::ManipulatedFrame* f = h.item->manipulatedFrame();
    const CGAL::qglviewer::Quaternion q = f->orientation();
    const CGAL::qglviewer::Vec p = f->position() - Scene_poisson_handle_item::offset(), c = h.item->centre();
    double m[3][3];
    q.getRotationMatrix(m);
    Eigen::Matrix3d R;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) R(i, j) = m[i][j];
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = h.scale * R;
    const Eigen::Vector3d cv(c.x, c.y, c.z), pv(p.x, p.y, p.z);
    T.topRightCorner<3, 1>() = pv - h.scale * R * cv;
    return T;
  }

  // Whether this session's drags solve on a coarse level (its settings
  // have one: deformation_settings()).
  bool drags_on_coarse_level() const { return deformation_->settings().multiresolution.coarse_vertices != 0; }

  // The current positions of condition `c`'s vertices, for its handle item.
  std::vector<CGAL::qglviewer::Vec> condition_points(PME::Poisson_deformation<SMesh>::Condition c) const
  {
    const SMesh& m = *deformed_->face_graph();
    std::vector<CGAL::qglviewer::Vec> pts;
    for(std::size_t k = 0; k < deformation_->size(c); ++k)
    {
      const Point_3& q = m.point(Vertex(SMesh::size_type(deformation_->vertex_index(c, k))));
      pts.emplace_back(q.x(), q.y(), q.z());
    }
    return pts;
  }

  PME::Propagation_settings propagation() const
  {
    PME::Propagation_settings p;
    p.weighting = PME::Weighting_scheme(weighting_->currentIndex());
    p.strength = PME::Strength_field(strength_->currentIndex());
    p.influence_radius = radius_->value() * (deform_source_ ? diagonal(*deform_source_->face_graph()) : 1.0);
    return p;
  }

  // Reads every handle's frame (and scale), sets its condition, solves,
  // and shows the result; `refined`: with the rigidity refinement.
  void update_deformation(bool refined)
  {
    if(!deformation_ || !deformed_) return;
    bool any = false;
    for(Handle& h : handles_)
      if(h.item && h.item->manipulatable()) any = true;
    if(!any) return;
    QElapsedTimer timer;
    timer.start();
    try
    {
      for(Handle& h : handles_)
      {
        if(!h.item || !h.item->manipulatable()) continue;
        deformation_->reset(h.condition);
        deformation_->transform(h.condition, motion(h));
      }
      // Drags that skip the refinement solve once (the paper's propagation);
      // the release then refines.
      PME::Deformation_settings s = deformation_->settings();
      s.refinement.max_iterations = refined && refine_->isChecked() ? PME::Refinement_settings().max_iterations : 0;
      s.refinement.measure = refined;  // a drag's preview skips the energy and fold count
      s.multiresolution.enabled = drags_on_coarse_level() && !refined;
      deformation_->set_settings(s);
      deformation_->write();
      last_solve_ms_ = double(timer.nsecsElapsed()) * 1e-6;
      drag_pending_ = !refined;
    }
    catch(const PME::Error& e)
    {
      fail(QString("deformation: ") + e.what());
      return;
    }
    const SMesh& m = *deformed_->face_graph();
    for(Handle& h : handles_)
      if(h.item && h.item->manipulatable()) h.item->set_points(condition_points(h.condition));
    if(refined)
    {
      deformed_->invalidate(Scene_item_rendering_helper::GEOMETRY);
      deformed_->itemChanged();
      deformed_->setVisible(true);
      if(preview_) preview_->setVisible(false);
    }
    else
    {
      // A drag: the light preview item, the mesh item at the release.
      if(!preview_)
      {
        preview_ = new Scene_poisson_preview_item(m);
        preview_->setName(deformed_->name() + " (drag preview)");
        preview_->setColor(deformed_->color());
        scene->addItem(preview_);
        connect(preview_, &QObject::destroyed, this, [this] { preview_ = nullptr; });
      }
      else
        preview_->set_points(m);
      preview_->setVisible(true);
      deformed_->setVisible(false);
    }
    last_buffers_ms_ = double(timer.nsecsElapsed()) * 1e-6 - last_solve_ms_;
    last_update_ms_ = double(timer.nsecsElapsed()) * 1e-6;
    ++updates_;
    deform_status_->setText(tr("update: %1 ms%2").arg(last_update_ms_, 0, 'f', 1).arg(refined ? " (refined)" : ""));
  }

  void update_interpolation()
  {
    if(!psi_ || !psi_frame_) return;
    const double t = double(t_slider_->value()) / t_slider_->maximum();
    t_label_->setText(QString("t = %1").arg(t, 0, 'f', 3));
    attempt([&] {
      write_points(psi_->compute(t), *psi_frame_->face_graph());
      psi_frame_->invalidate(Scene_item_rendering_helper::GEOMETRY);
      psi_frame_->itemChanged();
    });
  }

  bool export_frames(const QString& folder, int count)
  {
    if(!psi_ || !psi_frame_)
    {
      fail("export: start a shape interpolation first");
      return false;
    }
    if(count < 2 || !QDir(folder).exists())
    {
      fail(QString("export: need at least 2 frames and an existing folder (%1)").arg(folder));
      return false;
    }
    bool ok = true;
    attempt([&] {
      std::vector<double> times;
      for(int i = 0; i < count; ++i) times.push_back(double(i) / (count - 1));
      SMesh frame = *psi_frame_->face_graph();
      psi_->compute_sequence(times, [&](std::size_t i, const PME::Point_matrix& X) {
        write_points(X, frame);
        QString error;
        if(ok && !write_off_atomically(frame, QDir(folder).filePath(QString("frame_%1.off").arg(i, 3, 10, QChar('0'))), error))
        {
          fail(error);
          ok = false;
        }
      });
    });
    return ok;
  }

  PME::Merge_settings merge_settings() const
  {
    PME::Merge_settings s;
    const int c = correspondence_->currentIndex();
    s.correspondence = c == 1   ? PME::Seam_correspondence::Projection
                       : c == 2 ? PME::Seam_correspondence::Cylindrical_mapping
                       : c == 3 ? PME::Seam_correspondence::Key_pairs
                                : PME::Seam_correspondence::Arc_length;
    s.direction = Eigen::Vector3d(direction_[0]->value(), direction_[1]->value(), direction_[2]->value());
    return s;
  }

  void build_dock()
  {
    dock_ = new QDockWidget(tr("Poisson editing"), mw);
    dock_->setObjectName("poissonEditingDock");
    tabs_ = new QTabWidget(dock_);
    dock_->setWidget(tabs_);

    // Interpolation
    auto* ti = new QWidget;
    auto* li = new QFormLayout(ti);
    t_slider_ = new QSlider(Qt::Horizontal);
    t_slider_->setRange(0, 1000);
    t_slider_->setValue(500);
    t_label_ = new QLabel("t = 0.500");
    connect(t_slider_, &QSlider::valueChanged, this, [this] { update_interpolation(); });
    li->addRow(t_label_, t_slider_);
    region_only_ = new QCheckBox(tr("Region only (the source's vertex selection)"));
    li->addRow(region_only_);
    ramp_width_ = new QDoubleSpinBox;
    ramp_width_->setRange(0.001, 1.0);
    ramp_width_->setDecimals(3);
    ramp_width_->setValue(0.1);
    li->addRow(tr("Transition width (diagonals)"), ramp_width_);
    auto* frames = new QSpinBox;
    frames->setRange(2, 1000);
    frames->setValue(11);
    auto* export_button = new QPushButton(tr("Export frames..."));
    connect(export_button, &QPushButton::clicked, this, [this, frames] {
      const QString dir = QFileDialog::getExistingDirectory(mw, tr("Folder for the frames"));
      if(!dir.isEmpty()) export_frames(dir, frames->value());
    });
    li->addRow(frames, export_button);
    auto* start_i = new QPushButton(tr("Start on the two selected meshes"));
    connect(start_i, &QPushButton::clicked, this, &Poisson_editing_plugin::start_interpolation);
    li->addRow(start_i);
    tabs_->addTab(ti, tr("Interpolation"));

    // Deformation
    auto* td = new QWidget;
    auto* ld = new QFormLayout(td);
    refine_ = new QCheckBox(tr("Rigidity refinement"));
    refine_->setChecked(true);
    refine_dragging_ = new QCheckBox(tr("... while dragging (else at release)"));
    ld->addRow(refine_);
    ld->addRow(refine_dragging_);
    drag_level_ = new QSpinBox;
    drag_level_->setRange(0, 10000000);
    drag_level_->setSingleStep(1000);
    drag_level_->setValue(default_drag_level);
    drag_level_->setSpecialValueText(tr("full resolution"));
    drag_level_->setToolTip(tr("Drags solve on a coarse level of this many vertices (multiresolution editing), "
                               "the release on the whole mesh; read when a session starts"));
    ld->addRow(tr("Drag on a coarse level of (vertices)"), drag_level_);
    auto* start_d = new QPushButton(tr("Start on the selected mesh"));
    connect(start_d, &QPushButton::clicked, this, &Poisson_editing_plugin::start_deformation);
    ld->addRow(start_d);
    weighting_ = new QComboBox;
    weighting_->addItems({tr("Nearest"), tr("Uniform"), tr("Linear"), tr("Gaussian")});
    weighting_->setCurrentIndex(int(PME::Propagation_settings().weighting));
    ld->addRow(tr("Weighting"), weighting_);
    strength_ = new QComboBox;
    strength_->addItems({tr("Constant"), tr("Linear"), tr("Cosine"), tr("Inverse distance")});
    strength_->setCurrentIndex(int(PME::Propagation_settings().strength));
    ld->addRow(tr("Strength field"), strength_);
    radius_ = new QDoubleSpinBox;
    radius_->setRange(0.0, 10.0);
    radius_->setDecimals(3);
    radius_->setValue(0.0);
    radius_->setSpecialValueText(tr("automatic"));
    ld->addRow(tr("Influence radius (diagonals)"), radius_);
    auto apply_propagation = [this] {
      if(!deformation_) return;
      attempt([&] {
        for(Handle& h : handles_) deformation_->set_propagation(h.condition, propagation());
      });
      update_deformation(true);
    };
    connect(weighting_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, apply_propagation);
    connect(strength_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, apply_propagation);
    connect(radius_, &QDoubleSpinBox::editingFinished, this, apply_propagation);
    auto* fixed = new QPushButton(tr("Fixed from selection"));
    connect(fixed, &QPushButton::clicked, this, &Poisson_editing_plugin::add_fixed_condition);
    auto* editable = new QPushButton(tr("Editable from selection"));
    connect(editable, &QPushButton::clicked, this, &Poisson_editing_plugin::add_editable_condition);
    ld->addRow(fixed, editable);
    auto* scale = new QDoubleSpinBox;
    scale->setRange(0.05, 20.0);
    scale->setSingleStep(0.05);
    scale->setValue(1.0);
    connect(scale, &QDoubleSpinBox::editingFinished, this, [this, scale] {
      // The handle selected in the scene, else the last one.
      Handle* target = nullptr;
      for(Handle& h : handles_)
        if(h.item && h.item->manipulatable() && (scene->item(scene->mainSelectionIndex()) == h.item || !target))
          target = &h;
      if(target)
      {
        target->scale = scale->value();
        update_deformation(true);
      }
    });
    ld->addRow(tr("Scale of the handle"), scale);
    auto* end = new QPushButton(tr("End the session"));
    connect(end, &QPushButton::clicked, this, &Poisson_editing_plugin::end_deformation);
    ld->addRow(end);
    deform_status_ = new QLabel;
    deform_status_->setWordWrap(true);
    ld->addRow(deform_status_);
    tabs_->addTab(td, tr("Deformation"));

    // Filtering
    auto* tf = new QWidget;
    auto* lf = new QFormLayout(tf);
    const PME::Guided_normal_filter::Parameters fs;
    filter_kind_ = new QComboBox;
    filter_kind_->addItems({tr("Denoise (guided)"), tr("Smooth (Gaussian)")});
    lf->addRow(tr("Filter"), filter_kind_);
    sigma_g_ = new QDoubleSpinBox;
    sigma_g_->setRange(0.1, 180.0);
    sigma_g_->setValue(fs.sigma_r * 180.0 / M_PI);
    lf->addRow(tr("Normal sigma (degrees)"), sigma_g_);
    sigma_f_ = new QDoubleSpinBox;
    sigma_f_->setRange(0.05, 20.0);
    sigma_f_->setValue(fs.sigma_s);
    lf->addRow(tr("Spatial sigma (mean edges)"), sigma_f_);
    iterations_ = new QSpinBox;
    iterations_->setRange(1, 200);
    iterations_->setValue(fs.iterations);
    lf->addRow(tr("Iterations"), iterations_);
    auto* run = new QPushButton(tr("Apply to the selected mesh or faces"));
    connect(run, &QPushButton::clicked, this, &Poisson_editing_plugin::run_filter);
    lf->addRow(run);
    tabs_->addTab(tf, tr("Filtering"));

    // Merging
    auto* tm = new QWidget;
    auto* lm = new QFormLayout(tm);
    correspondence_ = new QComboBox;
    correspondence_->addItems({tr("Arc length"), tr("Projection"), tr("Cylindrical mapping"), tr("Key pairs")});
    correspondence_->setToolTip(tr("Key pairs: select as many border vertices on A as on B (a selection item "
                                   "of each); they pair in order along the borders"));
    lm->addRow(tr("Correspondence"), correspondence_);
    auto* dir = new QHBoxLayout;
    const PME::Merge_settings ms;
    for(int k = 0; k < 3; ++k)
    {
      direction_[k] = new QDoubleSpinBox;
      direction_[k]->setRange(-1e3, 1e3);
      direction_[k]->setValue(ms.direction[k]);
      dir->addWidget(direction_[k]);
    }
    lm->addRow(tr("Projection direction"), dir);
    auto* merge = new QPushButton(tr("Merge the two selected meshes"));
    connect(merge, &QPushButton::clicked, this, &Poisson_editing_plugin::run_merge);
    lm->addRow(merge);
    tabs_->addTab(tm, tr("Merging"));

    mw->addDockWidget(Qt::LeftDockWidgetArea, dock_);
    dock_->hide();
    Three::mainViewer()->installEventFilter(this);
  }

  QList<QAction*> actions_;
  QAction *interpolate_action_ = nullptr, *filter_action_ = nullptr,
          *merge_action_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QSlider* t_slider_ = nullptr;
  QLabel* t_label_ = nullptr;
  QCheckBox *region_only_ = nullptr, *refine_ = nullptr, *refine_dragging_ = nullptr;
  QDoubleSpinBox *ramp_width_ = nullptr, *radius_ = nullptr, *sigma_g_ = nullptr, *sigma_f_ = nullptr;
  QDoubleSpinBox* direction_[3] = {nullptr, nullptr, nullptr};
  QComboBox *weighting_ = nullptr, *strength_ = nullptr, *filter_kind_ = nullptr, *correspondence_ = nullptr;
  QSpinBox* iterations_ = nullptr;
  QLabel* deform_status_ = nullptr;

  std::unique_ptr<PME::Poisson_shape_interpolator<SMesh>> psi_;
  Scene_surface_mesh_item* psi_frame_ = nullptr;
  std::unique_ptr<PME::Poisson_deformation<SMesh>> deformation_;
  Scene_surface_mesh_item* deform_source_ = nullptr;
  Scene_surface_mesh_item* deformed_ = nullptr;
  std::vector<Handle> handles_;
  Scene_poisson_preview_item* preview_ = nullptr;
  bool drag_pending_ = false;  // the last update was a drag's: the release refines
  QSpinBox* drag_level_ = nullptr;
  double last_frame_ms_ = -1.0, last_update_ms_ = -1.0, last_solve_ms_ = -1.0, last_buffers_ms_ = -1.0;
  int updates_ = 0;  // deformation updates so far
  int last_item_ = -1;
  QString last_error_;
};

#include "Poisson_editing_plugin.moc"
