#!/usr/bin/env bash
# pme_morph through its command line: the built-in demo, one in-between,
# frames, and every bad input giving one line on stderr, a non-zero exit
# and no output file.
#   test_pme_morph.sh PATH_TO_PME_MORPH
tool=$1
source "$(dirname "$0")/tool_test_lib.sh"
write_fixtures

expect_ok "help" "$tool" --help
expect_ok "built-in pair" "$tool"
expect_true "built-in pair wrote 11 frames" test "$(ls "$work"/pme_morph_frames/frame_*.off | wc -l)" -eq 11
expect_ok "one in-between" "$tool" tet.off tet_moved.off -t 0.5 -o mid.obj
expect_true "in-between written" test -s "$work/mid.obj"
expect_ok "t = 1 gives the target" "$tool" tet.off tet_moved.off -t 1 -o end.off
expect_true "end point equals the target" awk 'NF==0{next} FNR==1{k=0} {k++} NR==FNR{if(k>=3&&k<=6)a[k]=$0;next} k>=3&&k<=6{split(a[k],p," ");for(i=1;i<=3;i++){d=p[i]-$i;if(d<0)d=-d;if(d>1e-9)exit 1}}' "$work/tet_moved.off" "$work/end.off"
expect_ok "frames" "$tool" tet.off tet_moved.off --frames 4 --out-dir seq
expect_true "4 frames" test -e "$work/seq/frame_003.off" -a ! -e "$work/seq/frame_004.off"
expect_ok "linear frames" "$tool" tet.off tet_moved.off --frames 3 --out-dir lin --linear
expect_ok "anchor" "$tool" tet.off tet_moved.off -t 0.5 -o anchored.off --anchor 2

expect_error "unreadable file" out.off "$tool" missing.off tet.off -t 0.5 -o out.off
expect_error "garbage file" out.off "$tool" garbage.off tet.off -t 0.5 -o out.off
expect_error "non-triangle face" out.off "$tool" quad.off quad.off -t 0.5 -o out.off --no-repair
expect_error "different connectivity" out.off "$tool" tet.off tet_other.off -t 0.5 -o out.off
expect_error "NaN coordinate" out.off "$tool" nan.obj tet.off -t 0.5 -o out.off
expect_error "t out of range" out.off "$tool" tet.off tet_moved.off -t 1.5 -o out.off
expect_error "t without output" "" "$tool" tet.off tet_moved.off -t 0.5
expect_error "both t and frames" out.off "$tool" tet.off tet_moved.off -t 0.5 -o out.off --frames 3 --out-dir d
expect_error "one frame" d "$tool" tet.off tet_moved.off --frames 1 --out-dir d
expect_error "anchor out of range" out.off "$tool" tet.off tet_moved.off -t 0.5 -o out.off --anchor 4
expect_error "unknown output type" out.xyz "$tool" tet.off tet_moved.off -t 0.5 -o out.xyz
expect_error "one input only" out.off "$tool" tet.off -t 0.5 -o out.off
expect_error "unknown option" out.off "$tool" tet.off tet_moved.off -t 0.5 -o out.off --bogus
finish
