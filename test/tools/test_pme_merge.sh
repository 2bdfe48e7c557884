#!/usr/bin/env bash
# pme_merge through its command line: two hemispheres (one 1.5 times larger)
# merged by arc length and by key pairs into one closed mesh, a tube
# attached onto a plane by projection, every option, and every bad input
# giving one line on stderr, a non-zero exit and no output file.
#   test_pme_merge.sh PATH_TO_PME_MERGE
merge=$1
source "$(dirname "$0")/tool_test_lib.sh"
write_fixtures

# hemisphere SIGN SCALE FLIP FILE: 6 rings of 16 vertices from the equator
# (ring 0) toward the pole (last vertex), outward faces (FLIP=1 reverses).
hemisphere() {
  awk -v sg="$1" -v sc="$2" -v flip="$3" 'BEGIN {
    nl = 16; nr = 6; pi = 3.14159265358979
    print "OFF"; print nl * nr + 1, 2 * nl * (nr - 1) + nl, 0
    for (r = 0; r < nr; r++) { th = r * pi / 12
      for (k = 0; k < nl; k++) { ph = 2 * pi * k / nl
        printf "%.12f %.12f %.12f\n", sc * cos(th) * cos(ph), sc * cos(th) * sin(ph), sg * sc * sin(th) } }
    print 0, 0, sg * sc
    pole = nl * nr
    for (r = 0; r + 1 < nr; r++) for (k = 0; k < nl; k++) {
      a = r * nl + k; b = r * nl + (k + 1) % nl; c = b + nl; d = a + nl
      if ((sg > 0) != (flip == 1)) { print 3, a, b, c; print 3, a, c, d } else { print 3, a, c, b; print 3, a, d, c } }
    for (k = 0; k < nl; k++) { a = (nr - 1) * nl + k; b = (nr - 1) * nl + (k + 1) % nl
      if ((sg > 0) != (flip == 1)) print 3, a, b, pole; else print 3, a, pole, b } }' >"$work/$4"
}
hemisphere 1 1 0 upper.off
hemisphere -1 1.5 0 lower.off
hemisphere -1 1.5 1 lower_inward.off

# A tube of radius 0.5 from z = 0.1 to 1.6, open at the bottom, capped on
# top; a 20 x 20 plane [-2, 2]^2 at z = 0.
awk 'BEGIN { n = 16; m = 6; pi = 3.14159265358979
  print "OFF"; print n * (m + 1) + 1, 2 * n * m + n, 0
  for (i = 0; i <= m; i++) for (k = 0; k < n; k++) printf "%.12f %.12f %.12f\n", 0.5 * cos(2 * pi * k / n), 0.5 * sin(2 * pi * k / n), 0.1 + 1.5 * i / m
  print 0, 0, 1.6
  for (i = 0; i < m; i++) for (k = 0; k < n; k++) { a = i * n + k; b = i * n + (k + 1) % n; print 3, a, b, b + n; print 3, a, b + n, a + n }
  top = n * (m + 1); for (k = 0; k < n; k++) print 3, m * n + k, m * n + (k + 1) % n, top }' >"$work/tube.off"
# the same tube without its cap (and its centre): two borders
awk 'NR == 2 { $1 -= 1; $2 -= 16; nv = $1; nf = $2 } NR == 3 + nv { next } NR > 3 + nv + nf { exit } { print }' \
  "$work/tube.off" >"$work/band.off"
awk 'BEGIN { n = 20; print "OFF"; print (n + 1) * (n + 1), 2 * n * n, 0
  for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) printf "%.12f %.12f 0\n", -2 + 4 * i / n, -2 + 4 * j / n
  for (j = 0; j < n; j++) for (i = 0; i < n; i++) { a = j * (n + 1) + i; print 3, a, a + 1, a + n + 2; print 3, a, a + n + 2, a + n + 1 } }' >"$work/plane.off"
# the same grid bent into the saddle z = 0.25 (x^2 - y^2)
awk 'NR > 2 && NF == 3 { x = $1; y = $2; printf "%.12f %.12f %.12f\n", x, y, 0.25 * (x * x - y * y); next } { print }' \
  "$work/plane.off" >"$work/saddle.off"

printf '# vertex of A, vertex of B\n0 0\n4 12\n8 8\n12 4\n' >"$work/keys.txt"
printf '0 0\n4 4\n8 12\n12 8\n' >"$work/disorder.txt"
printf '0 0\n4 x\n' >"$work/word.txt"
printf '0 0\n4 500\n' >"$work/range.txt"
printf '0 0 3\n' >"$work/three.txt"
printf '# nothing\n' >"$work/empty.txt"
printf '20 0\n' >"$work/interior.txt"

vertices() { awk 'NR == 2 { print $1; exit }' "$work/$1"; }
# every edge of an OFF file used by exactly two faces (closed, manifold)
closed() {
  awk 'NR == 2 { nv = $1; nf = $2; next } NR > 2 + nv && NF >= 4 {
    for (i = 2; i <= 4; i++) { a = $i; b = (i < 4 ? $(i + 1) : $2); k = (a < b ? a " " b : b " " a); e[k]++ } }
    END { for (k in e) if (e[k] != 2) exit 1; exit 0 }' "$work/$1"
}

expect_ok "help" "$merge" --help
expect_ok "hemispheres by arc length" "$merge" upper.off lower.off -o sphere.off
expect_true "178 vertices (the 16 seam vertices once)" test "$(vertices sphere.off)" = 178
expect_true "closed and manifold" closed sphere.off
expect_true "no face flipped" bash -c "! grep -q WARNING '$work/err.txt'"
expect_ok "hemispheres by key pairs" "$merge" upper.off lower.off -o keyed.off --keys keys.txt
expect_true "closed and manifold (keys)" closed keyed.off
expect_ok "weight 0 (the seam on A)" "$merge" upper.off lower.off -o w0.off --weight 0
expect_ok "weight 1, cosine strength, radius, seam smoothing" "$merge" upper.off lower.off -o w1.off --weight 1 \
  --strength cosine --radius 0.8 --smooth-seam 2
expect_true "seam smoothed" grep -q "seam faces smoothed" "$work/err.txt"
expect_ok "naive" "$merge" upper.off lower.off -o naive.off --naive
expect_ok "inward lower half is reversed" "$merge" upper.off lower_inward.off -o reversed.off
expect_true "reported" grep -q "B's faces reversed" "$work/err.txt"
expect_true "closed (reversed)" closed reversed.off
expect_ok "tube onto the plane by projection" "$merge" tube.off plane.off -o attached.off --project 0,0,-1
expect_true "B was cut along the landing curve" grep -q "faces of B cut out along the landing curve" "$work/err.txt"
expect_ok "projection, cut along B's edges" "$merge" tube.off plane.off -o edge_cut.off --project 0,0,-1 --edge-cut
expect_true "B was cut along its edges" grep -q "faces of B cut out along its edges" "$work/err.txt"
expect_true "the two cuts differ" bash -c "! cmp -s attached.off edge_cut.off"
expect_true "no face flipped (projection)" bash -c "! grep -q WARNING '$work/err.txt'"
expect_ok "projection, one connectivity for every weight" "$merge" tube.off plane.off -o fixed.off --project 0,0,-1 --fixed-faces
expect_true "nothing reshaped with --fixed-faces" bash -c "! grep -q 'seam faces reshaped' '$work/err.txt'"
expect_ok "tube onto a saddle, frames following the surfaces" "$merge" tube.off saddle.off -o leaning.off --project 0,0,-1
expect_ok "tube onto a saddle, curve-plane frames" "$merge" tube.off saddle.off -o upright.off --project 0,0,-1 --plane-frames
expect_true "the frames differ on a saddle" bash -c "! cmp -s leaning.off upright.off"
expect_ok "curve-plane frames on a plane" "$merge" tube.off plane.off -o plane_frames.off --project 0,0,-1 --plane-frames
expect_ok "explicit borders" "$merge" upper.off lower.off -o borders.off --border-a 0,1 --border-b 1,0

expect_error "one input" merged.off "$merge" upper.off -o merged.off
expect_error "no output" "" "$merge" upper.off lower.off
expect_error "bad output type" merged.xyz "$merge" upper.off lower.off -o merged.xyz
expect_error "two correspondences" merged.off "$merge" upper.off lower.off -o merged.off --project 0,0,-1 --keys keys.txt
expect_error "weight above 1" merged.off "$merge" upper.off lower.off -o merged.off --weight 2
expect_error "negative radius" merged.off "$merge" upper.off lower.off -o merged.off --radius -1
expect_error "unknown strength" merged.off "$merge" upper.off lower.off -o merged.off --strength steep
expect_error "projection with two numbers" merged.off "$merge" upper.off lower.off -o merged.off --project 0,0
expect_error "projection with a word" merged.off "$merge" upper.off lower.off -o merged.off --project 0,a,1
expect_error "zero projection" merged.off "$merge" upper.off lower.off -o merged.off --project 0,0,0
expect_error "projection misses" merged.off "$merge" tube.off plane.off -o merged.off --project 1,0,0
expect_error "zero cylinder axis" merged.off "$merge" upper.off lower.off -o merged.off --cylinder 0,0,0,0,0,0
expect_error "keys out of order" merged.off "$merge" upper.off lower.off -o merged.off --keys disorder.txt
expect_error "keys: a word" merged.off "$merge" upper.off lower.off -o merged.off --keys word.txt
expect_error "keys: out of range" merged.off "$merge" upper.off lower.off -o merged.off --keys range.txt
expect_error "keys: three numbers" merged.off "$merge" upper.off lower.off -o merged.off --keys three.txt
expect_error "keys: none" merged.off "$merge" upper.off lower.off -o merged.off --keys empty.txt
expect_error "keys: missing file" merged.off "$merge" upper.off lower.off -o merged.off --keys nowhere.txt
expect_error "keys: not on the boundary" merged.off "$merge" upper.off lower.off -o merged.off --keys interior.txt
expect_error "orientation mismatch refused" merged.off "$merge" upper.off lower_inward.off -o merged.off --no-reorient
expect_error "closed mesh A" merged.off "$merge" tet.off lower.off -o merged.off
expect_error "two borders and none chosen" merged.off "$merge" upper.off band.off -o merged.off
expect_error "border-a not an edge" merged.off "$merge" upper.off lower.off -o merged.off --border-a 0,50
expect_error "border-a not on the border" merged.off "$merge" upper.off lower.off -o merged.off --border-a 16,17
expect_error "quad face" merged.off "$merge" quad.off lower.off -o merged.off --no-repair
expect_error "NaN vertex" merged.off "$merge" upper.off nan.obj -o merged.off
expect_error "unreadable mesh" merged.off "$merge" garbage.off lower.off -o merged.off
expect_error "missing mesh" merged.off "$merge" nowhere.off lower.off -o merged.off
finish
