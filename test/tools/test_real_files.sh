#!/bin/bash
# Real files through the tools: what a user's exporter writes (byte order
# marks, line continuations, triangle soups, turned faces, non-manifold
# vertices, quads, attributes) is read right, repaired and said, or refused
# with the option to use; what goes in comes out.
# Usage: test_real_files.sh PME_DENOISE PME_MORPH PME_COMPARE PME_GENERATE PME_MERGE PME_DEFORM
denoise=$1 morph=$2 compare=$3 gen=$4 merge=$5 deform=$6
source "$(dirname "$0")/tool_test_lib.sh"
write_fixtures

# expect_stderr NAME TEXT: the last command's stderr contains TEXT.
expect_stderr() {
  checks=$((checks + 1))
  if grep -q -F -- "$2" "$work/err.txt"; then echo "ok: $1"; else fail "$1: no '$2' in: $(cat "$work/err.txt")"; fi
}
# expect_field NAME KEY OP VALUE: pme_compare's KEY compared by awk (e.g. "<", 1e-9).
expect_field() {
  checks=$((checks + 1))
  local v
  v=$(field "$2")
  if [ -n "$v" ] && awk -v a="$v" -v b="$4" "BEGIN { exit !(a $3 b) }"; then echo "ok: $1 ($2 $v)"
  else fail "$1: $2 is '$v', expected $3 $4"; fi
}

# -- readers that never guess ---------------------------------------------------
printf '\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' >"$work/bom.obj"
expect_ok "an OBJ starting with a byte order mark" "$compare" bom.obj tet.off
expect_field "its first vertex is read (not lost to the mark)" max_vertex_distance "==" 0
printf 'v 0 0 0\r\nv 1 0 \\\r\n0\r\nv 0 1 0\r\nv 0 0 1\r\nf 1 3 \\\n2\r\nf 1 2 4\r\nf 2 3 4\r\nf 1 4 3\r\n' >"$work/cont.obj"
expect_ok "OBJ line continuations and Windows line ends" "$compare" cont.obj tet.off
expect_field "the continued lines read whole" max_vertex_distance "==" 0

# -- repairs on the way in, each said -----------------------------------------------
# A noisy soup (STL: every face its own corners): welded, then denoised.
expect_ok "a noisy sphere" "$gen" sphere 8 1 --noise 0.3 -o noisy.stl
expect_ok "the clean sphere" "$gen" sphere 8 1 -o clean.off
expect_ok "the noisy soup denoised" "$denoise" noisy.stl -o denoised.stl
expect_stderr "the weld is said" "welded 2304 points into 386 vertices"
expect_ok "noisy against clean" "$compare" noisy.stl clean.off
noisy_angle=$(field mean_normal_angle_deg)
expect_ok "denoised against clean" "$compare" denoised.stl clean.off
expect_field "the soup is denoised (not 'clean input, unchanged')" mean_normal_angle_deg "<" "$(awk -v a="$noisy_angle" 'BEGIN { print a / 2 }')"
expect_ok "the soup smoothed" "$denoise" noisy.stl -o smoothed.off --smooth
expect_ok "smoothed against noisy" "$compare" smoothed.off noisy.stl
expect_field "--smooth moves the soup" mean_vertex_distance ">" 1e-3
expect_error "--no-repair refuses the soup, naming the option" denoised2.stl "$denoise" noisy.stl -o denoised2.stl --no-repair
expect_stderr "... and the problem" "without --no-repair"

# Two tetrahedra sharing a vertex, one face turned.
cat >"$work/bowtie.off" <<'MESH'
OFF
7 8 0
0 0 0
1 0 0
0 1 0
0 0 1
-1 0 0
0 -1 0
0 0 -1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
3 0 4 5
3 0 6 4
3 0 5 6
3 4 5 6
MESH
expect_ok "a non-manifold vertex and a turned face" "$denoise" bowtie.off -o bowtie_out.off --smooth --iterations 1
expect_stderr "the split is said" "split 1 non-manifold vertex into 2"
expect_stderr "the turn is said" "turned 1 face to agree with their neighbours"
expect_true "written back with the file's 7 vertices" bash -c "sed -n 2p '$work/bowtie_out.off' | grep -q '^7 8'"
expect_error "--no-repair names the problem" x.off "$denoise" bowtie.off -o x.off --no-repair
expect_stderr "... the edge and the problem" "run edge 4,5 the same way"

# Quads: morphed, written back as quads.
cat >"$work/box.obj" <<'MESH'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
MESH
sed 's/^v 1 1 1$/v 1.5 1.5 1.5/' "$work/box.obj" >"$work/box_moved.obj"
expect_ok "quads morphed" "$morph" box.obj box_moved.obj -t 0.5 -o box_mid.obj
expect_stderr "the triangulation is said" "triangulated 6 polygons into 12 triangles"
expect_true "the in-between has the six quads" bash -c "[ \$(grep -c '^f [0-9]* [0-9]* [0-9]* [0-9]*\$' '$work/box_mid.obj') -eq 6 ]"
expect_ok "frames in the format named" "$morph" box.obj box_moved.obj --frames 3 --out-dir frames --format ply
expect_true "three PLY frames" bash -c "[ \$(ls '$work/frames' | grep -c '\\.ply\$') -eq 3 ]"

# -- attributes on the way out -------------------------------------------------------
cat >"$work/textured.obj" <<'MESH'
mtllib box.mtl
v 0 0 0 1 0 0
v 1 0 0 0 1 0
v 1 1 0 0 0 1
v 0 1 0 1 1 0
v 0 0 1 1 0 1
v 1 0 1 0 1 1
v 1 1 1 1 1 1
v 0 1 1 0.5 0.5 0.5
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
g lid
usemtl red
f 5/1/1 6/2/1 7/3/1 8/4/1
g sides
usemtl blue
s 1
f 1/1/1 4/2/1 3/3/1 2/4/1
f 1/1/1 2/2/1 6/3/1 5/4/1
f 2/1/1 3/2/1 7/3/1 6/4/1
f 3/1/1 4/2/1 8/3/1 7/4/1
f 4/1/1 1/2/1 5/3/1 8/4/1
MESH
expect_ok "OBJ with colours, texture coordinates, groups and materials" "$denoise" textured.obj -o textured_out.obj --smooth --iterations 1
expect_stderr "... one iteration said in the singular" "smoothed, 1 iteration, "
for line in "mtllib box.mtl" "g lid" "usemtl red" "g sides" "usemtl blue" "s 1" "vt 1 1" "f 5/1/5 6/2/6 7/3/7 8/4/8"; do
  expect_true "kept: $line" grep -q -x -F "$line" "$work/textured_out.obj"
done
expect_true "kept: vertex colours" grep -q '^v .* 0.5 0.5 0.5$' "$work/textured_out.obj"
expect_true "normals recomputed, one per vertex" bash -c "[ \$(grep -c '^vn ' '$work/textured_out.obj') -eq 8 ]"
expect_ok "the same as PLY" "$denoise" textured.obj -o textured_out.ply --smooth --iterations 1
expect_stderr "what PLY cannot hold is said" "texture coordinates dropped"
cat >"$work/scan.ply" <<'MESH'
ply
format ascii 1.0
comment from a scanner
element vertex 4
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
property float confidence
element face 4
property list uchar int vertex_indices
property int label
end_header
0 0 0 255 0 0 0.5
1 0 0 0 255 0 0.25
0 1 0 0 0 255 1
0 0 1 10 20 30 0
3 0 2 1 7
3 0 1 3 8
3 1 2 3 9
3 0 3 2 10
MESH
expect_ok "PLY with colours and properties" "$denoise" scan.ply -o scan_out.ply --smooth --iterations 1
expect_true "a text PLY stays text" grep -a -q "format ascii" "$work/scan_out.ply"
for line in "comment from a scanner" "property float confidence" "property int label" "property uchar red"; do
  expect_true "kept: $line" grep -a -q -x -F "$line" "$work/scan_out.ply"
done
expect_true "kept: the values" grep -a -q " 10 20 30 0$" "$work/scan_out.ply"
expect_true "no alpha added to opaque colours" bash -c "! grep -a -q 'property uchar alpha' '$work/scan_out.ply'"
expect_ok "--binary" "$denoise" scan.ply -o scan_bin.ply --smooth --iterations 1 --binary
expect_true "binary PLY" grep -a -q "format binary_little_endian" "$work/scan_bin.ply"
expect_ok "binary PLY read back" "$compare" scan_bin.ply scan_out.ply
expect_field "the same mesh" max_vertex_distance "<" 1e-6
expect_ok "STL in, STL out, --ascii" "$denoise" noisy.stl -o noisy_text.stl --ascii
expect_true "a text STL" bash -c "head -c 5 '$work/noisy_text.stl' | grep -q solid"
expect_error "--ascii and --binary together" x.ply "$denoise" scan.ply -o x.ply --ascii --binary

# -- numbers at the edges of double precision ----------------------------------------
expect_ok "a bar" "$gen" bar 2 10 1 5 -o bar.off
awk 'NR == 2 { n = $1 } NR > 2 && NR <= 2 + n { print ($3 < 0.3 ? 0 : ($3 > 4.7 ? 2 : 1)) }' "$work/bar.off" >"$work/bar.sel"
printf '1 0 0 1e308\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/far.def"
expect_error "a 1e308 translation is refused before the solve" far.off "$deform" bar.off --sel bar.sel --def far.def -o far.off
expect_stderr "... saying what is wrong" "beyond the supported magnitude"
printf 'v 0 0 0\nv 1e-320 0 0\nv 0 1 0\nf 1 2 3\n' >"$work/subnormal.obj"
expect_ok "1e-320 is finite: read, not called 'not a finite number'" "$denoise" subnormal.obj -o subnormal_out.obj
expect_stderr "... its needle of a face said" "1 degenerate face left as it was"
expect_true "... and written back as it was" grep -q "^v 9.99988867182683[0-9]*e-321 0 0$" "$work/subnormal_out.obj"

# -- messages for the command line ---------------------------------------------------
printf '1 0 0 0\n0 1 0 0\n0 0 1 0.5\n0 0 0 1\n' >"$work/up.def"
expect_error "--levels needs --multires" x.off "$deform" bar.off --sel bar.sel --def up.def -o x.off --levels 2
expect_stderr "... and says so" "only with --multires"
expect_ok "an open tube (two borders)" "$gen" open-tube 12 6 1 0 2 0 -o tube.off
expect_ok "a cap" "$gen" hemisphere 8 12 1 lower -o cap.off
expect_error "two borders: the choice is named" x.off "$merge" cap.off tube.off -o x.off
expect_stderr "... with the option" "--border-b U,V"
expect_stderr "... and an edge of each border" "12 edges, edge"

# -- measuring without identical connectivity -----------------------------------------
expect_ok "a finer sphere" "$gen" sphere 16 1 -o fine.off
expect_ok "spheres of different connectivity compared" "$compare" fine.off clean.off
expect_field "by nearest points: the Hausdorff distance" hausdorff_distance "<" 0.05
expect_field "... and the normals" mean_normal_angle_deg "<" 10
expect_ok "noise on a user's mesh (textured)" "$gen" noise textured.obj 0.1 -o textured_noisy.obj
expect_true "... keeps its attributes" grep -q -x -F "usemtl red" "$work/textured_noisy.obj"
expect_ok "... moves it" "$compare" textured_noisy.obj textured.obj
expect_field "... by some" mean_vertex_distance ">" 1e-3
# regions instead of a .sel file: the same statuses, the same result
expect_ok "deformed by --sel" "$deform" bar.off --sel bar.sel --def up.def -o by_sel.off
expect_ok "deformed by regions" "$deform" bar.off --fixed box:-1,-1,-1,1,1,0.3 --handle height:z,0.94,1 --def up.def -o by_region.off
expect_ok "the two compared" "$compare" by_region.off by_sel.off
expect_field "... are the same" max_vertex_distance "<" 1e-12
expect_error "a region with no vertex is named" x.off "$deform" bar.off --fixed sphere:9,9,9,1 --handle height:z,0.9,1 --def up.def -o x.off
expect_stderr "... with the mesh's extent" "no vertex of bar.off is in the region"

# -- the shared data's real meshes, with the defaults ------------------------------
data=${PME_DATA_DIR:-$(dirname "$0")/../../../shared/data}
if [ -d "$data/compatible/lowpoly_cat" ]; then
  cat=$data/compatible/lowpoly_cat
  expect_ok "the low-poly cat (quads, non-manifold edges) morphed" "$morph" "$cat/cat_000001.obj" "$cat/cat_000012.obj" -t 0.5 -o cat.obj
  expect_stderr "... its repairs said" "repaired"
  expect_true "... its quads, texture coordinates and material library kept" bash -c \
    "grep -q '^mtllib' '$work/cat.obj' && [ \$(grep -c '^vt ' '$work/cat.obj') -eq \$(grep -c '^vt ' '$cat/cat_000001.obj') ] && [ \$(grep -c '^f ' '$work/cat.obj') -eq 482 ]"
else
  echo "skipped: the low-poly cat (no $data/compatible/lowpoly_cat)"
fi
if [ -f "$data/standard/teapot.obj" ]; then
  expect_ok "the teapot (duplicate points, non-manifold vertices) denoised" "$denoise" "$data/standard/teapot.obj" -o teapot.obj
  expect_stderr "... its repairs said" "welded"
else
  echo "skipped: the teapot (no $data/standard/teapot.obj)"
fi

finish
