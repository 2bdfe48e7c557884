#!/usr/bin/env bash
# The tools against a hostile user and a failing disk: writes that fail (a
# file size limit stands for a full disk) leave every existing file as it
# was and no stray file or folder; frame sequences are all or nothing; the
# strict reader names the file, the line and the cause for malformed
# numbers and indices, and refuses header counts the file cannot hold;
# meshes beyond the supported scale and results that are not finite are
# refused; limits on work are stated.
#   test_hostile_inputs.sh PME_DENOISE PME_MORPH PME_COMPARE PME_GENERATE PME_MERGE PME_DEFORM
denoise=$1
morph=$2
compare=$3
gen=$4
merge=$5
deform=$6
source "$(dirname "$0")/tool_test_lib.sh"
write_fixtures

# A mesh of about 40 KB, so that a 4 KiB file size limit cuts any write of it.
"$gen" bumps 30 1 0.05 -o "$work/bumps.off" 2>/dev/null || fail "pme_generate bumps"
"$gen" bumps 30 1 0.05 --translate 0,0,0.01 -o "$work/bumps2.off" 2>/dev/null || fail "pme_generate bumps 2"

# limited CMD...: runs CMD with a 4 KiB file size limit, SIGXFSZ ignored (so a
# write past the limit fails with EFBIG, as on a full disk).
limited() { (ulimit -f 4; trap '' XFSZ; exec "$@"); }
# no_stray DIR: no staging file left in DIR
no_stray() { [ -z "$(find "$1" -maxdepth 1 -name '.*.pme-*' -print -quit)" ]; }

echo "old content" >"$work/keep.off"
cp "$work/keep.off" "$work/keep.orig"
expect_error "denoise: full disk" "" limited "$denoise" bumps.off -o keep.off
expect_true "denoise: the existing output is untouched" cmp -s "$work/keep.off" "$work/keep.orig"
expect_true "denoise: no staging file left" no_stray "$work"
expect_error "generate: full disk" "" limited "$gen" bumps 30 1 0.05 -o keep.off
expect_true "generate: the existing output is untouched" cmp -s "$work/keep.off" "$work/keep.orig"
expect_error "morph -t: full disk" "" limited "$morph" bumps.off bumps2.off -t 0.5 -o keep.off
expect_true "morph -t: the existing output is untouched" cmp -s "$work/keep.off" "$work/keep.orig"
expect_error "merge: full disk" "" limited "$merge" bumps.off bumps2.off -o keep.off
expect_true "merge: the existing output is untouched" cmp -s "$work/keep.off" "$work/keep.orig"
# bumps 30: 31 x 31 vertices, row by row; the first row fixed, the last the handle
awk 'BEGIN { for (i = 0; i < 961; i++) print (i < 31 ? 0 : i >= 930 ? 2 : 1) }' >"$work/bumps.sel"
printf '1 0 0 0.2\n0 1 0 0\n0 0 1 0.1\n0 0 0 1\n' >"$work/shift.def"
expect_error "deform: full disk" "" limited "$deform" bumps.off --sel bumps.sel --def shift.def -o keep.off
expect_true "deform: the existing output is untouched" cmp -s "$work/keep.off" "$work/keep.orig"
expect_ok "deform: the same run with room on the disk" "$deform" bumps.off --sel bumps.sel --def shift.def -o deformed.off
expect_error "generate: full disk, new file" fresh.off limited "$gen" bumps 30 1 0.05 -o fresh.off
expect_true "no staging file left after any of them" no_stray "$work"
# A write that succeeds replaces the file whole, keeping its permissions.
chmod 640 "$work/keep.off"
expect_ok "denoise: a good write replaces the file" "$denoise" bumps.off -o keep.off --iterations 1
expect_true "the new file is a mesh" test "$(head -c 3 "$work/keep.off")" = OFF
expect_true "its permissions are kept" test "$(stat -c %a "$work/keep.off")" = 640

# Frames: all or nothing.
mkdir -p "$work/seq"
for i in 0 1 2; do echo "old frame $i" >"$work/seq/frame_00$i.off"; done
cp -r "$work/seq" "$work/seq.orig"
expect_error "morph frames: full disk" "" limited "$morph" bumps.off bumps2.off --frames 3 --out-dir seq
expect_true "morph frames: every old frame untouched" diff -r "$work/seq" "$work/seq.orig"
expect_true "morph frames: no staging file left" no_stray "$work/seq"
expect_error "morph frames into a new folder: full disk" newseq limited "$morph" bumps.off bumps2.off --frames 3 --out-dir newseq
expect_ok "morph frames: a good run replaces all" "$morph" bumps.off bumps2.off --frames 3 --out-dir seq
expect_true "morph frames: all three are meshes now" \
  test "$(head -c 3 "$work/seq/frame_000.off")$(head -c 3 "$work/seq/frame_002.off")" = OFFOFF
expect_error "morph: too many frames" big "$morph" bumps.off bumps2.off --frames 2147483647 --out-dir big

# pme_compare's per-face angles: never a truncated file reported as success.
expect_error "compare angles: full disk" angles.txt limited "$compare" bumps.off bumps2.off --face-angles angles.txt
expect_true "compare angles: no staging file left" no_stray "$work"

# refused_with NAME FILE MESSAGE: pme_denoise refuses FILE (one line, no
# output) with a message containing MESSAGE.
refused_with() {
  expect_error "$1" out.off "$denoise" "$2" -o out.off
  expect_true "... says: $3" grep -qF "$3" "$work/err.txt"
}
# The strict reader: the file, the line, the cause.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 3.7 0.2 4.9\n' >"$work/frac.off"
refused_with "fractional OFF index" frac.off "frac.off:6: vertex index '3.7' is not a non-negative integer"
printf 'OFF\n3 150000000 0\n0 0 0\n1 0 0\n0 1 0\n' >"$work/huge.off"
refused_with "a header declaring 150M faces in a 40-byte file" huge.off "huge.off:2: the header declares 150000000 faces"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n' >"$work/zero.obj"
refused_with "OBJ index 0" zero.obj "zero.obj:4: face 0: vertex index 0 (OBJ counts vertices from 1)"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' >"$work/far.obj"
refused_with "OBJ index out of range" far.obj "far.obj:4: face 0 refers to vertex 8 (counted from 0), but the file has 3 vertices"
# OFF and binary PLY (read in place, each face checked as it is read): the same message and line
printf 'OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 7\n' >"$work/far.off"
refused_with "OFF index out of range" far.off "far.off:7: face 1 refers to vertex 7, but the file has 3 vertices"
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n'
  printf 'element face 1\nproperty list uchar int vertex_indices\nend_header\n'
  printf '\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0'
  printf '\x03\0\0\0\0\x01\0\0\0\x05\0\0\0'; } >"$work/far.ply"
refused_with "binary PLY index out of range" far.ply "far.ply: face 0 refers to vertex 5, but the file has 3 vertices"
# binary PLY with a face index of -1
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n'
  printf 'element face 1\nproperty list uchar int vertex_indices\nend_header\n'
  printf '\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0'
  printf '\x03\0\0\0\0\x01\0\0\0\xff\xff\xff\xff'; } >"$work/neg.ply"
refused_with "binary PLY index -1" neg.ply "neg.ply: face 0 refers to vertex -1, a negative index"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e400 0\n3 0 1 2\n' >"$work/overflow.off"
refused_with "a coordinate beyond double precision" overflow.off "overflow.off:5: coordinate '1e400' is beyond the largest double (about 1.8e308)"
# Below the smallest normal double a coordinate is finite: read as the
# subnormal (here, next to 0 in a unit triangle), not refused.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 1e-320\n3 0 1 2\n' >"$work/subnormal.off"
expect_ok "a subnormal coordinate is read" "$compare" subnormal.off subnormal.off
mkdir -p "$work/folder.off"
refused_with "a folder as input" folder.off "folder.off: is a folder"

# Scale: beyond 1e70 refused saying why; a single triangle each: nothing to merge.
awk 'NR == 1 || NR == 2 || NF != 3 { print; next } { printf "%.17g %.17g %.17g\n", $1 * 1e300, $2 * 1e300, $3 * 1e300 }' \
  "$work/tet.off" >"$work/tet_huge.off"
expect_error "compare with a mesh scaled by 1e300" "" "$compare" tet.off tet_huge.off
expect_true "... says the supported magnitude" grep -q "beyond the supported magnitude 1e70" "$work/err.txt"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$work/tri.off"
printf 'OFF\n3 1 0\n0 0 1e300\n1e300 0 1e300\n0 1e300 1e300\n3 0 1 2\n' >"$work/tri_huge.off"
printf 'OFF\n3 1 0\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n' >"$work/tri_up.off"
expect_error "merge a triangle with one scaled by 1e300" merged.off "$merge" tri.off tri_huge.off -o merged.off
expect_error "merge two single triangles" merged.off "$merge" tri.off tri_up.off -o merged.off
expect_true "... says there is nothing to merge" grep -q "nothing to merge" "$work/err.txt"
expect_error "a generated bar of infinite size" inf.off "$gen" bar 3 8 1e308 1e308 -o inf.off

# Limits on work, stated; numbers printed as given; options blamed, not the mesh.
expect_error "a billion iterations" out.off "$denoise" bumps.off -o out.off --iterations 1000000000
expect_true "... states the maximum" grep -q "at most 10000" "$work/err.txt"
expect_error "t just above 1" out.off "$morph" tet.off tet_moved.off -t 1.0000000001 -o out.off
expect_true "... printed as given" grep -q "got 1.0000000001" "$work/err.txt"
for i in 0 1 2 3; do echo 1; done >"$work/tet.sel"
printf '1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/id.def"
expect_error "deform: a bad --sigma-d" out.off "$deform" tet.off --sel tet.sel --def id.def -o out.off --sigma-d -1
expect_true "... blames the option, not the mesh" grep -v -q "tet.off" "$work/err.txt"
finish
