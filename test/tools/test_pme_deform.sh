#!/usr/bin/env bash
# pme_deform through its command line: a generated square bar twisted by a
# .def rotation of its top (close to the analytic twist; naive Poisson
# editing is not), every option, CGAL's cactus files when libcgal-demo is
# installed, and every bad input giving one line on stderr, a non-zero exit
# and no output file.
#   test_pme_deform.sh PATH_TO_PME_DEFORM PATH_TO_PME_COMPARE
deform=$1
compare=$2
source "$(dirname "$0")/tool_test_lib.sh"
write_fixtures

# A 1 x 1 x 8 square bar: rings of 4 * 3 vertices at 25 heights, fan caps
# around a bottom and a top centre (the last two vertices). TWIST turns the
# ring at height z by TWIST * z / 8 radians (the analytic twist).
bar() { # bar TWIST FILE
  awk -v twist="$1" 'BEGIN {
    ns = 3; na = 24; ring = 4 * ns; L = 8; h = 0.5
    cx[0] = h; cy[0] = -h; cx[1] = h; cy[1] = h; cx[2] = -h; cy[2] = h; cx[3] = -h; cy[3] = -h
    print "OFF"; print ring * (na + 1) + 2, 2 * ring * na + 2 * ring, 0
    for (r = 0; r <= na; r++) {
      z = L * r / na; a = twist * z / L
      for (s = 0; s < 4; s++) for (k = 0; k < ns; k++) {
        t = k / ns; x = cx[s] + (cx[(s + 1) % 4] - cx[s]) * t; y = cy[s] + (cy[(s + 1) % 4] - cy[s]) * t
        printf "%.12f %.12f %.12f\n", cos(a) * x - sin(a) * y, sin(a) * x + cos(a) * y, z } }
    print 0, 0, 0; print 0, 0, L
    for (r = 0; r < na; r++) for (k = 0; k < ring; k++) {
      a = r * ring + k; b = r * ring + (k + 1) % ring; c = b + ring; d = a + ring
      print 3, a, b, c; print 3, a, c, d }
    bot = ring * (na + 1); top = bot + 1
    for (k = 0; k < ring; k++) {
      print 3, bot, (k + 1) % ring, k; print 3, top, na * ring + k, na * ring + (k + 1) % ring } }' >"$work/$2"
}
bar 0 bar.off
bar 1.5707963267948966 twisted.off
# Statuses: the bottom ring and centre fixed, the top ring and centre handle.
awk 'BEGIN { ring = 12; na = 24; n = ring * (na + 1) + 2
  print "# per vertex status: 0=fixed, 1=deformable-region, 2=handle"
  for (i = 0; i < n; i++) {
    s = 1; if (i < ring || i == n - 2) s = 0; if ((i >= na * ring && i < n - 2) || i == n - 1) s = 2; print s } }' >"$work/bar.sel"
printf '# 4x4 handle transformation matrix\n0 -1 0 0\n1 0 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/twist.def"
head -n -1 "$work/bar.sel" >"$work/short.sel"
sed 's/^2$/3/' "$work/bar.sel" >"$work/status3.sel"
sed 's/^2$/1/' "$work/bar.sel" >"$work/nohandle.sel"
printf '0 -1 0 0\n1 0 0 0\n0 0 1 0\n0 0 0\n' >"$work/fifteen.def"
printf '2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/stretch.def"
printf '0 0 0 0\n0 0 0 0\n0 0 0 0\n0 0 0 1\n' >"$work/singular.def"
printf -- '-1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/mirror.def"
printf '1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n' >"$work/lastrow.def"
printf '1 0 0 0\n0 1 x 0\n0 0 1 0\n0 0 0 1\n' >"$work/word.def"
printf '2 0 0 0\n0 2 0 0\n0 0 2 0\n0 0 0 1\n' >"$work/scale.def"
printf '0\n0\n0\n2\n2\n' >"$work/quad.sel"

expect_ok "help" "$deform" --help
expect_ok "twist the bar" "$deform" bar.off --sel bar.sel --def twist.def -o ours.off
expect_true "output written" test -s "$work/ours.off"
expect_ok "compare with the analytic twist" "$compare" ours.off twisted.off
expect_true "within 0.05 of the analytic twist" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d < 0.05) }'
expect_ok "naive Poisson editing" "$deform" bar.off --sel bar.sel --def twist.def -o naive.off --naive
expect_ok "compare naive with the analytic twist" "$compare" naive.off twisted.off
expect_true "naive is 0.3 away (the twist stays at the top)" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d > 0.3) }'
expect_ok "a uniform scale is a similarity" "$deform" bar.off --sel bar.sel --def scale.def -o scaled.obj
expect_ok "every option" "$deform" bar.off --sel bar.sel --def twist.def -o opts.ply --weighting gaussian --sigma-d 0.5 \
  --strength cosine --radius 12 --averaging slerp --distances heat
# A handle moved, not turned: the top ring shifted sideways by 2. The
# rigidity refinement (on by default) turns the bar's faces; without it
# (--refine 0, the paper's method) the result is naive editing's shear.
printf '1 0 0 2\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/shift.def"
expect_ok "shift, refined (default)" "$deform" bar.off --sel bar.sel --def shift.def -o shift_ours.off
expect_true "the refinement is reported" grep -Eq '^pme_deform: refinement: [0-9]+ iterations \((converged|iteration limit)\), rigidity energy [0-9.e+-]+ -> [0-9.e+-]+, 0 folded faces$' "$work/err.txt"
expect_true "the last line still ends with the seconds" bash -c "tail -n 1 '$work/err.txt' | grep -Eq '^pme_deform: wrote .* [0-9.e+-]+ s\\)\$'"
expect_ok "shift, the paper's method" "$deform" bar.off --sel bar.sel --def shift.def -o shift_paper.off --refine 0
expect_true "no refinement line with --refine 0" bash -c "! grep -q refinement '$work/err.txt'"
expect_ok "shift, naive" "$deform" bar.off --sel bar.sel --def shift.def -o shift_naive.off --naive
expect_ok "compare the paper's shift with naive editing's" "$compare" shift_paper.off shift_naive.off
expect_true "without refinement a moved handle gives naive editing" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d < 1e-6) }'
expect_ok "compare the refined shift with naive editing's" "$compare" shift_ours.off shift_naive.off
expect_true "the refinement changes the shape" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d > 0.05) }'
expect_true "a moved handle: no anchor to the propagation" bash -c "! grep -q 'anchored' '$work/err.txt'"
# A turned handle: the top bent onto the quarter circle (the top centre to
# (rho, 0, rho), rho = 8 / (pi / 2)); the propagation is trusted and the
# refinement keeps it, which the refinement line says.
printf '0 0 1 -2.907042\n0 1 0 0\n-1 0 0 5.092958\n0 0 0 1\n' >"$work/bend.def"
expect_ok "bend, refined (default)" "$deform" bar.off --sel bar.sel --def bend.def -o bend_ours.off
expect_true "the anchor is reported" grep -Eq '^pme_deform: refinement: .*, rotations anchored to the propagation \(weight [0-9.]+\)$' "$work/err.txt"
expect_ok "bend, no anchor" "$deform" bar.off --sel bar.sel --def bend.def -o bend_plain.off --anchoring 0
expect_true "--anchoring 0: no anchor" bash -c "! grep -q 'anchored' '$work/err.txt'"
expect_ok "bend, the round-2 propagation" "$deform" bar.off --sel bar.sel --def bend.def -o bend_old.off --strength linear \
  --averaging eigen --anchoring 0
expect_ok "bend, every propagation default named" "$deform" bar.off --sel bar.sel --def bend.def -o bend_named.off \
  --strength inverse --averaging geodesic --anchoring 2
expect_ok "compare the named defaults with the defaults" "$compare" bend_named.off bend_ours.off
expect_true "the defaults are inverse, geodesic, 2" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d == 0) }'
expect_error "a negative anchor" out.off "$deform" bar.off --sel bar.sel --def bend.def -o out.off --anchoring -1
expect_true "the anchor's setting is named" grep -q 'rotation_anchoring' "$work/err.txt"
expect_ok "refinement options" "$deform" bar.off --sel bar.sel --def shift.def -o shift_opts.off --refine 5 \
  --refine-tolerance 0 --acceleration 0 --allow-folds
expect_true "the iteration cap is honoured" grep -q 'refinement: 5 iterations (iteration limit)' "$work/err.txt"
# A sequence of edits on one factorization, and multiresolution editing.
expect_ok "two edits" "$deform" bar.off --sel bar.sel --def shift.def --def twist.def -o seq.off
expect_true "one line per edit" bash -c "grep -Eq '^pme_deform: edit 1: [0-9.e+-]+ s$' '$work/err.txt' && grep -Eq '^pme_deform: edit 2: [0-9.e+-]+ s$' '$work/err.txt'"
expect_ok "compare the sequence's last edit with the twist alone" "$compare" seq.off ours.off
expect_true "the output is the last edit's" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d < 0.01) }'
expect_ok "multiresolution, 100 coarse vertices" "$deform" bar.off --sel bar.sel --def twist.def -o multi.off --multires 100
expect_true "solved on the coarse level" grep -Eq '^pme_deform: multiresolution: solved on [0-9]+ of 302 vertices \(1 coarser level\)$' "$work/err.txt"
expect_true "the fold count is the written mesh's" grep -Eq '^pme_deform: refinement: .* [0-9]+ folded faces in the written mesh \([0-9]+ on the coarse level\)' "$work/err.txt"
expect_ok "compare the multiresolution twist with the analytic one" "$compare" multi.off twisted.off
expect_true "within 0.1 of the analytic twist" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d < 0.1) }'
expect_ok "multiresolution, automatic size" "$deform" bar.off --sel bar.sel --def twist.def -o multi_auto.off --multires
expect_true "too small: full resolution, said so" grep -q 'multiresolution: the mesh is too small' "$work/err.txt"
expect_error "multiresolution with 0 levels" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --multires 100 --levels 0
expect_error "multiresolution coarse size 2" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --multires 2
expect_error "a bad second edit" out.off "$deform" bar.off --sel bar.sel --def twist.def --def mirror.def -o out.off
for w in nearest uniform linear; do
  expect_ok "weighting $w" "$deform" bar.off --sel bar.sel --def twist.def -o w_$w.off --weighting $w --strength constant
done

# CGAL's own example files (libcgal-demo), when installed.
doc=/usr/share/doc/libcgal-dev
if [ -f "$doc/data.tar.gz" ] && [ -f "$doc/examples.tar.gz" ]; then
  tar -xzf "$doc/data.tar.gz" -C "$work" --strip-components=2 data/meshes/cactus.off
  tar -xzf "$doc/examples.tar.gz" -C "$work" --strip-components=3 examples/Surface_mesh_deformation/data/cactus.sel \
    examples/Surface_mesh_deformation/data/cactus.def
  expect_ok "the cactus" "$deform" cactus.off --sel cactus.sel --def cactus.def -o cactus_out.off
  expect_true "cactus written" test -s "$work/cactus_out.off"
else
  echo "skipped: the cactus (apt-get install libcgal-demo)"
fi

expect_error "unreadable mesh" out.off "$deform" missing.off --sel bar.sel --def twist.def -o out.off
expect_error "non-triangle face" out.off "$deform" quad.off --sel quad.sel --def twist.def -o out.off --no-repair
expect_error "unreadable sel" out.off "$deform" bar.off --sel missing.sel --def twist.def -o out.off
expect_error "unreadable def" out.off "$deform" bar.off --sel bar.sel --def missing.def -o out.off
expect_error "sel one status short" out.off "$deform" bar.off --sel short.sel --def twist.def -o out.off
expect_error "status 3" out.off "$deform" bar.off --sel status3.sel --def twist.def -o out.off
expect_error "no handle" out.off "$deform" bar.off --sel nohandle.sel --def twist.def -o out.off
expect_error "def with 15 numbers" out.off "$deform" bar.off --sel bar.sel --def fifteen.def -o out.off
expect_error "def not a number" out.off "$deform" bar.off --sel bar.sel --def word.def -o out.off
expect_error "non-uniform stretch" out.off "$deform" bar.off --sel bar.sel --def stretch.def -o out.off
expect_error "singular matrix" out.off "$deform" bar.off --sel bar.sel --def singular.def -o out.off
expect_error "reflection" out.off "$deform" bar.off --sel bar.sel --def mirror.def -o out.off
expect_error "a scale where a rigid motion is required" out.off "$deform" bar.off --sel bar.sel --def scale.def -o out.off --rigid
expect_ok "a rotation is rigid" "$deform" bar.off --sel bar.sel --def twist.def -o rigid.off --rigid
expect_error "projective last row" out.off "$deform" bar.off --sel bar.sel --def lastrow.def -o out.off
expect_error "no sel" out.off "$deform" bar.off --def twist.def -o out.off
expect_error "no output" "" "$deform" bar.off --sel bar.sel --def twist.def
expect_error "bad weighting" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --weighting closest
expect_error "bad strength" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --strength square
expect_error "negative radius" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --radius -1
expect_error "negative sigma-d" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --sigma-d -1
expect_error "bad distances" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --distances euclid
expect_error "negative refinement iterations" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --refine -1
expect_error "refinement tolerance 1" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --refine-tolerance 1
expect_error "acceleration depth 99" out.off "$deform" bar.off --sel bar.sel --def twist.def -o out.off --acceleration 99
expect_error "two inputs" out.off "$deform" bar.off bar.off --sel bar.sel --def twist.def -o out.off
finish
