#!/usr/bin/env bash
# pme_generate through its command line: vertex and face counts of each
# shape (from the generators' documented formulas), closed shapes closed,
# the transformations applied, and bad input refused with no file written.
#   test_pme_generate.sh PME_GENERATE
gen=$1
source "$(dirname "$0")/tool_test_lib.sh"

# An OFF file's non-empty lines after the header: "V F 0", then V vertex lines, then faces.
counts() { awk 'NF > 0 && $1 != "OFF" { print; exit }' "$work/$1"; }
vertices() { awk 'NF == 0 || $1 == "OFF" { next } !n { n = $1; next } k < n { print; k++ }' "$work/$1"; }
faces() { awk 'NF == 0 || $1 == "OFF" { next } !n { n = $1; next } k < n { k++; next } { print }' "$work/$1"; }
# every edge of a triangle mesh used exactly twice (closed)
closed() {
  faces "$1" | awk '{ e[($2 < $3 ? $2 " " $3 : $3 " " $2)]++; e[($3 < $4 ? $3 " " $4 : $4 " " $3)]++
                      e[($4 < $2 ? $4 " " $2 : $2 " " $4)]++ }
                    END { for(k in e) if(e[k] != 2) exit 1 }'
}
# largest |coordinate c| (1 x, 2 y, 3 z) over the vertices
max_abs() { vertices "$1" | awk -v c="$2" '{ v = $c < 0 ? -$c : $c; if(v > m) m = v } END { printf "%.6f", m }'; }

expect_ok "bar" "$gen" bar 3 36 1 6 -o bar.off
expect_true "bar: 12 x 37 + 2 vertices, 888 faces" test "$(counts bar.off)" = "446 888 0"
expect_true "bar is closed" closed bar.off
expect_ok "bar twisted 45 degrees" "$gen" bar 3 36 1 6 --twist 0.7853981633974483,6 -o twisted.off
expect_true "twisted: same counts" test "$(counts twisted.off)" = "446 888 0"
# the top corner (0.5, 0.5) turned 45 degrees lands on the y axis at sqrt(1/2); untwisted, no vertex has y > 0.5
expect_true "twisted: a top corner at (0, 0.7071, 6)" \
  test "$(vertices twisted.off | awk '$3 > 5.999 && $2 > 0.70710 && $1 < 1e-9 && $1 > -1e-9 { n++ } END { print n + 0 }')" = 1
expect_ok "tube bent 180 degrees" "$gen" tube 32 80 0.25 4 --bend 3.141592653589793,4 -o bent.off
expect_true "bent tube: 2594 vertices, 5184 faces" test "$(counts bent.off)" = "2594 5184 0"
expect_true "bent tube is closed" closed bent.off
# a 4-long tube bent into a half circle of radius 4/pi: no point above 4/pi + 0.25 = 1.52
expect_true "bent tube: highest point below 1.53" test "$(max_abs bent.off 3 | awk '{ print ($1 < 1.53) }')" = 1
expect_ok "open tube without caps" "$gen" open-tube 40 16 1 -1.2 2.4 0 -o cyl.off
expect_true "open tube: 40 x 17 vertices, 1280 faces" test "$(counts cyl.off)" = "680 1280 0"
expect_ok "upper hemisphere" "$gen" hemisphere 16 40 1 upper -o upper.off
expect_true "hemisphere: pole + 8 rings of 40" test "$(counts upper.off)" = "321 600 0"
expect_ok "hemisphere rotated and moved" "$gen" hemisphere 16 24 0.6 upper --rotate y,90 --translate 1.4,0,0 -o dome.off
expect_true "dome: apex at x = 2.0" test "$(max_abs dome.off 1)" = "2.000000"
expect_ok "bumps" "$gen" bumps 10 1.6 0.12 -o bumps.off
expect_true "bumps: 11 x 11 vertices, 200 faces" test "$(counts bumps.off)" = "121 200 0"
expect_true "bumps: heights within the amplitude" test "$(max_abs bumps.off 3 | awk '{ print ($1 <= 0.12 && $1 > 0.05) }')" = 1

expect_ok "cube sphere" "$gen" sphere 6 2 -o sphere.off
expect_true "sphere: 6 x 36 + 2 vertices, 432 faces" test "$(counts sphere.off)" = "218 432 0"
expect_true "sphere is closed" closed sphere.off
expect_true "sphere: every vertex at radius 2" \
  test "$(vertices sphere.off | awk '{ r = sqrt($1 * $1 + $2 * $2 + $3 * $3); if(r < 1.999999 || r > 2.000001) n++ } END { print n + 0 }')" = 0
# Noise along the normals: a flat plate (amplitude 0) moves along z only, by about SIGMA mean edge lengths
# (grid step 0.32, mean edge 0.32 (2 + sqrt 2) / 3 = 0.3642; 121 vertices: the sample deviation within 25%).
expect_ok "flat plate with normal noise" "$gen" bumps 10 1.6 0 --noise 0.5 --seed 7 -o noisy.off
expect_ok "the same plate without noise" "$gen" bumps 10 1.6 0 -o flat.off
expect_true "noise: same counts" test "$(counts noisy.off)" = "121 200 0"
expect_true "noise: x and y unchanged" test "$(paste <(vertices flat.off) <(vertices noisy.off) | awk '{ if($1 != $4 || $2 != $5) n++ } END { print n + 0 }')" = 0
expect_true "noise: z deviation 0.5 edge within 25%" \
  test "$(vertices noisy.off | awk '{ s += $3 * $3 } END { d = sqrt(s / NR) / 0.3642; print (d > 0.375 && d < 0.625) }')" = 1
expect_ok "the same seed again" "$gen" bumps 10 1.6 0 --noise 0.5 --seed 7 -o again.off
expect_true "noise: a seed gives the same mesh" cmp -s "$work/noisy.off" "$work/again.off"
expect_ok "another seed" "$gen" bumps 10 1.6 0 --noise 0.5 --seed 8 -o other.off
expect_true "noise: another seed, another mesh" bash -c "! cmp -s '$work/noisy.off' '$work/other.off'"
expect_ok "binary PLY" "$gen" sphere 6 2 --noise 0.1 -o sphere.ply
expect_true "PLY: binary, 218 vertices" bash -c "head -c 300 '$work/sphere.ply' | grep -a -q 'format binary_little_endian' && head -c 300 '$work/sphere.ply' | grep -a -q 'element vertex 218'"
expect_error "negative noise" out.off "$gen" bar 3 3 1 1 --noise -1 -o out.off
expect_error "seed without noise" out.off "$gen" bar 3 3 1 1 --seed 3 -o out.off
expect_error "fractional seed" out.off "$gen" bar 3 3 1 1 --noise 0.1 --seed 1.5 -o out.off

expect_error "no shape" out.off "$gen" -o out.off
expect_error "no output" "" "$gen" bar 3 3 1 1
expect_error "unknown shape" out.off "$gen" cone 3 3 -o out.off
expect_error "wrong argument count" out.off "$gen" bar 3 3 1 -o out.off
expect_error "count not a number" out.off "$gen" bar x 3 1 1 -o out.off
expect_error "count zero" out.off "$gen" bar 0 3 1 1 -o out.off
expect_error "negative radius" out.off "$gen" tube 8 3 -1 1 -o out.off
expect_error "NaN length" out.off "$gen" bar 3 3 1 nan -o out.off
expect_error "bad hemisphere side" out.off "$gen" hemisphere 8 8 1 middle -o out.off
expect_error "bad cap flag" out.off "$gen" open-tube 8 3 1 0 1 2 -o out.off
expect_error "bad rotation axis" out.off "$gen" bar 3 3 1 1 --rotate w,90 -o out.off
expect_error "translate with two numbers" out.off "$gen" bar 3 3 1 1 --translate 1,2 -o out.off
expect_error "bend length zero" out.off "$gen" bar 3 3 1 1 --bend 1,0 -o out.off
expect_error "unknown option" out.off "$gen" bar 3 3 1 1 --colour red -o out.off
expect_error "unsupported output type" out.xyz "$gen" bar 3 3 1 1 -o out.xyz
expect_error "unwritable output" "" "$gen" bar 3 3 1 1 -o no_such_dir/out.off
finish
