#!/usr/bin/env bash
# pme_denoise and pme_compare through their command lines: a noisy grid made
# flatter, the machine-readable comparison line, and every bad input giving
# one line on stderr, a non-zero exit and no output file.
#   test_pme_denoise.sh PATH_TO_PME_DENOISE PATH_TO_PME_COMPARE
denoise=$1
compare=$2
source "$(dirname "$0")/tool_test_lib.sh"
write_fixtures

# A 20 x 20 grid of squares (two triangles each), flat, and a copy with a
# deterministic bumpy height (about 0.3 edge lengths).
grid() { # grid NOISE FILE
  awk -v noise="$1" 'BEGIN {
    n = 20; print "OFF"; print (n + 1) * (n + 1), 2 * n * n, 0
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) {
      z = noise * 0.3 / n * sin(12.9898 * i + 78.233 * j) * 1.7
      printf "%.9f %.9f %.9f\n", i / n, j / n, z }
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
      a = j * (n + 1) + i; b = a + 1; c = a + n + 2; d = a + n + 1
      print 3, a, b, c; print 3, a, c, d } }' >"$work/$2"
}
grid 0 flat.off
grid 1 bumpy.off
# Three triangles on one edge: not a manifold mesh.
cat >"$work/fin.off" <<'MESH'
OFF
5 3 0
0 0 0
1 0 0
0.5 1 0
0.5 -1 0
0.5 0 1
3 0 1 2
3 1 0 3
3 0 1 4
MESH
# Two triangles meeting at one vertex only (a bowtie): two fans at vertex 0.
cat >"$work/bowtie.off" <<'MESH'
OFF
5 2 0
0 0 0
1 0 0
1 1 0
-1 0 0
-1 -1 0
3 0 1 2
3 0 3 4
MESH
# Two triangles on one edge in the same direction: not consistently oriented.
cat >"$work/flipped.off" <<'MESH'
OFF
4 2 0
0 0 0
1 0 0
0 1 0
0 -1 0
3 0 1 2
3 0 1 3
MESH
# An open fan of three triangles around vertex 0: manifold.
cat >"$work/fan.off" <<'MESH'
OFF
5 3 0
0 0 0
1 0 0.1
0 1 -0.1
-1 0 0.1
0 -1 0.2
3 0 1 2
3 0 2 3
3 0 3 4
MESH

expect_ok "help" "$denoise" --help
expect_ok "compare help" "$compare" --help
expect_ok "compare the bumpy grid with the flat one" "$compare" bumpy.off flat.off
noisy_error=$(field mean_normal_angle_deg)
expect_true "one line of name value pairs" test "$(wc -l <"$work/out.txt")" -eq 1 -a "$(awk '{print NF % 2}' "$work/out.txt")" -eq 0
expect_true "the bumpy grid is 10+ degrees off" awk -v e="$noisy_error" 'BEGIN { exit !(e > 10) }'
expect_ok "denoise" "$denoise" bumpy.off -o denoised.off
expect_true "denoised file written" test -s "$work/denoised.off"
expect_ok "compare the result" "$compare" denoised.off flat.off
expect_true "normal error 4 times lower" awk -v a="$(field mean_normal_angle_deg)" -v b="$noisy_error" 'BEGIN { exit !(4 * a < b) }'
expect_ok "smooth, OBJ out" "$denoise" bumpy.off -o smoothed.obj --smooth --iterations 3
expect_true "smoothed file written" test -s "$work/smoothed.obj"
expect_ok "every option" "$denoise" bumpy.off -o opts.ply --filter bilateral --sigma-f 1.5 --sigma-g 0.1 --iterations 2 --normal-passes 2 --rings 2 --face-map rotation --anchoring constrained
expect_true "every option: the filter said" grep -q "^pme_denoise: filter bilateral (sigma_s 1.5, sigma_r 0.1 pi, 2 passes)$" "$work/err.txt"
expect_ok "the default filter says what it chose" "$denoise" bumpy.off -o auto.off
expect_true "automatic: the choice and its reason" grep -q "^pme_denoise: filter automatic: guided .*iterations: .*% of edges flat)$" "$work/err.txt"
# The solvers by name: conjugate gradients say so on stderr, and every
# solver gives the default's result (to the CG tolerance; the grid is the
# unit square).
for solver in ldlt cg amg; do
  expect_ok "solver $solver" "$denoise" bumpy.off -o "by_$solver.off" --solver "$solver"
  if [ "$solver" = cg ]; then
    expect_true "solver cg: said on stderr" grep -q "^pme_denoise: solver: conjugate gradients (Jacobi)$" "$work/err.txt"
  fi
  expect_ok "solver $solver: compared with the default's result" "$compare" "by_$solver.off" denoised.off
  expect_true "solver $solver: within 1e-6" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d <= 1e-6) }'
done
expect_error "unknown solver" out.off "$denoise" bumpy.off -o out.off --solver superlu
expect_true "unknown solver: the names listed" grep -q "unknown solver 'superlu' (the solvers: auto, .*ldlt, cg" "$work/err.txt"
expect_ok "compare a mesh with itself" "$compare" flat.off flat.off
expect_true "itself: zero" test "$(field mean_normal_angle_deg)" = 0 -a "$(field max_vertex_distance)" = 0
expect_ok "compare with per-face angles" "$compare" bumpy.off flat.off --face-angles angles.txt
expect_true "one angle per face" test "$(wc -l <"$work/angles.txt")" = "$(field faces)"
expect_true "the angles' mean is the mean normal angle" \
  awk -v m="$(field mean_normal_angle_deg)" '{ s += $1 } END { d = s / NR - m; exit !(d < 1e-4 * m && d > -1e-4 * m) }' "$work/angles.txt"
expect_ok "compare a closed mesh with itself" "$compare" tet.off tet.off
expect_true "itself: volume ratio 1" test "$(field volume_ratio)" = 1

expect_error "unreadable file" out.off "$denoise" missing.off -o out.off
expect_error "garbage file" out.off "$denoise" garbage.off -o out.off
expect_error "non-triangle face" out.off "$denoise" quad.off -o out.off --no-repair
expect_error "NaN coordinate" out.off "$denoise" nan.obj -o out.off
expect_error "non-manifold edge" out.off "$denoise" fin.off -o out.off --no-repair
expect_true "fin: edge 0,1 named" grep -q "edge 0,1 has 3 faces" "$work/err.txt"
expect_error "two fans at a vertex" out.off "$denoise" bowtie.off -o out.off --no-repair
expect_true "bowtie: vertex 0 named" grep -q "at vertex 0 form 2 fans" "$work/err.txt"
expect_error "an edge used twice in one direction" out.off "$denoise" flipped.off -o out.off --no-repair
expect_true "flipped: the edge named" grep -q "run edge 0,1 the same way" "$work/err.txt"
expect_ok "an open fan is a manifold mesh" "$denoise" fan.off -o fan_out.off
expect_ok "a closed tetrahedron too" "$denoise" tet.off -o tet_out.off
expect_error "no output" "" "$denoise" bumpy.off
expect_error "unknown output type" out.xyz "$denoise" bumpy.off -o out.xyz
expect_error "sigma-f zero" out.off "$denoise" bumpy.off -o out.off --sigma-f 0
expect_error "sigma-g negative" out.off "$denoise" bumpy.off -o out.off --sigma-g -0.2
expect_error "negative iterations" out.off "$denoise" bumpy.off -o out.off --iterations -1
expect_error "not a number" out.off "$denoise" bumpy.off -o out.off --sigma-f abc
expect_error "bad anchoring" out.off "$denoise" bumpy.off -o out.off --anchoring pinned
expect_error "unknown filter" out.off "$denoise" bumpy.off -o out.off --filter l1
expect_true "unknown filter: the names listed" grep -q "unknown filter 'l1' (the filters: auto, guided, bilateral, gaussian)" "$work/err.txt"
expect_error "the automatic filter takes no sigma" out.off "$denoise" bumpy.off -o out.off --sigma-g 0.1
expect_true "automatic: the option to use" grep -q "use --filter guided, bilateral or gaussian" "$work/err.txt"
expect_error "--smooth with another filter" out.off "$denoise" bumpy.off -o out.off --smooth --filter guided
expect_error "bad face map" out.off "$denoise" bumpy.off -o out.off --face-map shear
expect_error "two inputs" out.off "$denoise" bumpy.off flat.off -o out.off
expect_error "unknown option" out.off "$denoise" bumpy.off -o out.off --bogus
expect_ok "compare: different connectivity, by the surfaces" "$compare" tet.off tet_other.off
expect_true "compare: the surface line" grep -q "mean_surface_distance" "$work/out.txt"
expect_ok "compare: different sizes, by the surfaces" "$compare" tet.off flat.off
expect_true "compare: a Hausdorff distance" grep -q "hausdorff_distance" "$work/out.txt"
expect_error "compare: unreadable" "" "$compare" missing.off flat.off
expect_error "compare: one file" "" "$compare" flat.off
expect_ok "compare: angles of other meshes, by the nearest face" "$compare" tet.off flat.off --face-angles angles_other.txt
expect_true "compare: one angle per face of A" bash -c "[ \$(wc -l <'$work/angles_other.txt') -eq 4 ]"
expect_error "compare: unwritable angles file" "" "$compare" bumpy.off flat.off --face-angles no_such_dir/a.txt
expect_error "compare: unknown option" "" "$compare" bumpy.off flat.off --bogus x
finish
