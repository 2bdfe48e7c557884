#!/usr/bin/env bash
# The CGAL Lab plugin's headless check: the test program's hidden case
# [.cgal_lab_inputs] writes generated meshes; CGAL Lab runs
# cgal_lab/check/session.js under Xvfb with Mesa's software OpenGL (every
# action of the plugin, a screenshot per action, the drag timing at 100K
# vertices); the hidden case [.cgal_lab_compare] compares the saved results
# with the library's one-call functions (1e-9 of the diagonal). Results and
# screenshots stay in OUT (build/cgal-lab-check).
#   test_cgal_lab.sh POLYHEDRON_3 PME_TESTS SESSION_JS OUT
set -euo pipefail
lab=$1 tests=$2 session=$3 out=$4
rm -rf "$out"
mkdir -p "$out/frames"
out=$(cd "$out" && pwd)
PME_CGAL_LAB_CHECK_DIR="$out" "$tests" "[.cgal_lab_inputs]" >"$out/inputs.log" ||
  { cat "$out/inputs.log" >&2; exit 1; }
cat "$out/inputs.js" "$session" > "$out/session.js"
export LIBGL_ALWAYS_SOFTWARE=1 QT_QPA_PLATFORM=xcb
# A fresh settings folder: the session sees CGAL Lab's defaults, not a user's.
export XDG_CONFIG_HOME="$out/config" HOME="$out"
rc=0
timeout 600 xvfb-run -a -s "-screen 0 1280x1024x24" "$lab" --no-autostart "$out/session.js" \
  > "$out/lab.log" 2>&1 || rc=$?
if [ ! -f "$out/session_status.txt" ]; then
  echo "FAILED: the session did not finish (exit $rc); its log:" >&2
  tail -40 "$out/lab.log" >&2
  exit 1
fi
status=$(cat "$out/session_status.txt")
if [ "$status" != "ok" ]; then
  echo "FAILED: the session reported: $status" >&2
  grep -i "error" "$out/lab.log" | tail -20 >&2 || true
  exit 1
fi
# The error lines the plugin printed for the session's bad inputs.
grep -a "Poisson editing:" "$out/lab.log" | sed 's/<[^>]*>//g' | head -5 || true
failures=0
if [ -e "$out/not_a_mesh.off" ]; then echo "FAILED: a failed save wrote not_a_mesh.off" >&2; failures=$((failures + 1)); fi
for shot in interpolation local_morph deformation denoising smoothing merging merging_keys drag_100k_preview drag_100k; do
  f="$out/$shot.png"
  if [ ! -s "$f" ]; then echo "FAILED: no screenshot $shot.png" >&2; failures=$((failures + 1)); continue; fi
  # A picture, not a blank window: its grey levels must vary.
  sd=$(convert "$f" -colorspace Gray -format "%[fx:standard_deviation]" info:)
  if awk -v s="$sd" 'BEGIN { exit !(s < 0.02) }'; then
    echo "FAILED: $shot.png is blank (grey-level deviation $sd)" >&2; failures=$((failures + 1))
  fi
done
PME_CGAL_LAB_CHECK_DIR="$out" "$tests" "[.cgal_lab_compare]" || failures=$((failures + 1))
echo "drag timing (CGAL Lab, Mesa software OpenGL):"
cat "$out/drag_timing.txt"
exit $((failures > 0))
