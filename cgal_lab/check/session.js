// The CGAL Lab plugin's scripted session (test/tools/test_cgal_lab.sh runs
// it under Xvfb, after inputs.js, which the test program writes). It runs each
// action of the Poisson editing plugin on generated meshes, as the menu and
// the dock do, saves every result and a screenshot per action into
// input_dir, and the drag timing on a 100K-vertex tube. The test program's
// [.cgal_lab_compare] then checks the results against the one-call functions: keep the
// settings here and there the same.
var P = poisson_editing_plugin;
var out = input_dir;
var problems = [];

function open(name) {
  var index = P.loadMesh(out + "/" + name);
  expect(index >= 0, "load " + name);
  return index;
}
function expect(ok, what) {
  if(!ok) problems.push(what);
}
function save(item, name) {
  expect(P.saveItem(item, out + "/" + name), "save " + name);
}
function shot(name, items, view) {
  P.showOnly(items);
  P.setViewDirection(view[0], view[1], view[2]);
  expect(P.screenshot(out + "/" + name + ".png"), "screenshot " + name);
}

// A deformation session on `mesh`: the vertices `fixed_vertices` fixed,
// `handle_vertices` editable (handle 0), refinement at the release. Returns
// the deformed item. After a drag (which adds the preview item last) the
// handle item is the last but one, the fixed one the last but three.
function start_deformation(mesh, fixed_vertices, handle_vertices) {
  P.setDeformationOptions(true, false);
  P.selectItems([mesh]);
  actionPoissonDeformation.trigger();
  var deformed = P.lastItem();
  P.selectItems([P.makeSelection(mesh, fixed_vertices, [])]);
  P.add_fixed_condition();
  P.selectItems([P.makeSelection(mesh, handle_vertices, [])]);
  P.add_editable_condition();
  return deformed;
}

// ---- shape interpolation: the t slider, the frames, the local morph ----
var source = open("source.off");
var target = open("target.off");
P.selectItems([source, target]);
actionPoissonInterpolation.trigger();
var frame = P.lastItem();
expect(frame > target, "interpolation made no item");
P.setInterpolationTime(0.5);
save(frame, "interpolation.off");
shot("interpolation", [source, target, frame], [0, 1, 0]);
expect(P.exportFrames(out + "/frames", 11), "export frames");

var region_selection = P.makeSelection(source, region, []);
P.setRegionOnly(true, 0.1);
P.selectItems([source, target]);
actionPoissonInterpolation.trigger();
var local_frame = P.lastItem();
P.setInterpolationTime(1.0);
save(local_frame, "local.off");
shot("local_morph", [source, local_frame, region_selection], [0, 1, 0]);
P.setRegionOnly(false, 0.1);

// ---- deformation: fixed bottom, the top dragged (turned 60 degrees about
// y and moved), then released (the refined update) ----
P.setDragLevel(400);  // the tube has 1,954 vertices: drags on a coarse level of 400
var deformed = start_deformation(source, fixed, handle);
expect(P.moveHandle(0, 0, 1, 0, 60, 1, 0, -0.5) >= 0, "drag the handle");
save(deformed, "deformed_drag.off");
P.releaseHandle();
save(deformed, "deformed.off");
shot("deformation", [source, deformed, P.itemCount() - 2, P.itemCount() - 4], [0, 1, 0]);
// The mouse, as a person drags: Ctrl + right button moves the handle,
// Ctrl + left turns it; updates while the mouse moves, a refined one at
// each release. The result must be the one-call function's at the
// handle's final motion.
P.showOnly([deformed, P.itemCount() - 2, P.itemCount() - 4]);
var moved = P.mouseDrag(0, 60, -40, false, 5);
expect(moved >= 2 && P.lastUpdateRefined(), "a mouse drag moving the handle: " + moved + " updates");
var turned = P.mouseDrag(0, 80, 0, true, 5);
expect(turned >= 2 && P.lastUpdateRefined(), "a mouse drag turning the handle: " + turned + " updates");
save(deformed, "deformed_mouse.off");
expect(P.writeText(out + "/mouse_motion.txt", P.handleMotion(0).join(" ") + "\n"), "write the mouse motion");
P.end_deformation();

// ---- filtering: denoise a whole cube, smooth the faces selected on another ----
var noisy = open("noisy.off");
P.setFilter("denoise", 25, 1.5, 8);
P.selectItems([noisy]);
actionPoissonFilter.trigger();
save(noisy, "denoised.off");
shot("denoising", [noisy], [-1, -0.6, -0.8]);
var noisy2 = open("noisy.off");
var faces_selection = P.makeSelection(noisy2, [], left_faces);
P.setFilter("smooth", 25, 1.5, 8);
P.selectItems([faces_selection]);
actionPoissonFilter.trigger();
save(noisy2, "smoothed.off");
shot("smoothing", [noisy2], [-1, -0.6, -0.8]);

// ---- merging two hemispheres at their borders ----
var part = open("part.off");
var base = open("base.off");
P.setMerge("arc-length", 0, 0, -1);
P.selectItems([part, base]);
actionPoissonMerge.trigger();
var merged = P.lastItem();
expect(merged > base, "merging made no item");
save(merged, "merged.off");
shot("merging", [merged], [0, 1, -0.2]);
// by key pairs: four border vertices on each, in no particular order (the
// plugin pairs them in order along the borders)
P.makeSelection(part, part_keys, []);
P.makeSelection(base, base_keys, []);
P.setMerge("key-pairs", 0, 0, -1);
P.selectItems([part, base]);
actionPoissonMerge.trigger();
var keyed = P.lastItem();
expect(keyed > merged && P.itemCount() - 1 == keyed, "merging by key pairs made no item");
save(keyed, "merged_keys.off");
shot("merging_keys", [keyed], [0, 1, -0.2]);
P.setMerge("arc-length", 0, 0, -1);

// ---- errors: one line, nothing changed ----
var count = P.itemCount();
P.takeLastError();
P.selectItems([source, noisy]);  // not compatible
actionPoissonInterpolation.trigger();
var e1 = P.takeLastError();
expect(e1 != "" && P.itemCount() == count, "incompatible meshes: no error or an item was added");
P.selectItems([source, noisy]);  // closed meshes: no border to merge
actionPoissonMerge.trigger();
var e2 = P.takeLastError();
expect(e2.indexOf("no border") >= 0 && P.itemCount() == count, "merging closed meshes: no error or an item was added");
expect(P.saveItem(region_selection, out + "/not_a_mesh.off") == false, "saving a selection as a mesh");
expect(P.loadMesh(out + "/missing.off") == -1 && P.itemCount() == count &&
       P.takeLastError().indexOf("missing.off") >= 0, "loading a missing file");
P.makeSelection(part, [part_interior], []);  // the part's newest selection: not a border vertex
count = P.itemCount();
P.setMerge("key-pairs", 0, 0, -1);
P.selectItems([part, base]);
actionPoissonMerge.trigger();
expect(P.itemCount() == count && P.takeLastError().indexOf("vertex " + part_interior + " of A") >= 0,
       "a key pair off the border: no error naming the vertex, or an item was added");
P.setMerge("arc-length", 0, 0, -1);
expect(P.makeSelection(source, [0, 999999], []) == -1 && P.itemCount() == count &&
       P.takeLastError().indexOf("vertex 999999") >= 0, "a selection of a vertex out of range");

// ---- the drag timing on a 100K-vertex tube ----
var big = open("big.off");
P.setDragLevel(10000);  // the plugin's default
var big_deformed = start_deformation(big, big_fixed, big_handle);
P.setRenderingMode(big_deformed, "flat");  // at 100K vertices the edges are a black mass
P.showOnly([big_deformed]);
var times = [];
for(var i = 1; i <= 20; ++i)
  times.push(P.moveHandle(0, 0, 1, 0, 3 * i, 0.05 * i, 0, 0));
save(big_deformed, "big_drag.off");
// The last drag's frame: the library, the items, and the rest (redraw and composition).
var drag_frame = P.lastFrameMs(), drag_solve = P.lastSolveMs(), drag_buffers = P.lastBuffersMs();
shot("drag_100k_preview", [P.itemCount() - 1, P.itemCount() - 2, P.itemCount() - 4], [0, 1, 0]);
P.releaseHandle();
var release = P.lastUpdateMs();
times.sort(function(a, b) { return a - b; });
var report = "vertices " + P.deformedVertices() + "\n" +
             "drag updates " + times.length + "\n" +
             "median_ms " + times[10].toFixed(1) + "\n" +
             "max_ms " + times[times.length - 1].toFixed(1) + "\n" +
             "last_drag_library_ms " + drag_solve.toFixed(1) + "\n" +
             "last_drag_items_ms " + drag_buffers.toFixed(1) + "\n" +
             "last_drag_frame_ms " + drag_frame.toFixed(1) + "\n" +
             "last_drag_redraw_ms " + (drag_frame - drag_solve - drag_buffers).toFixed(1) + "\n" +
             "release_refined_ms " + release.toFixed(1) + "\n";
shot("drag_100k", [big_deformed, P.itemCount() - 2, P.itemCount() - 4], [0, 1, 0]);
expect(P.writeText(out + "/drag_timing.txt", report), "write the timing");

expect(P.writeText(out + "/session_status.txt",
                   problems.length == 0 ? "ok\n" : problems.join("\n") + "\n"), "write the status");
main_window.quit();
