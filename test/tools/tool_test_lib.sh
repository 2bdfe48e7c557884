# Helpers for the command-line tool tests (sourced). Each check runs a
# command in a fresh folder and asserts its exit code, the shape of its
# error output and which files it left.
set -u
failures=0
checks=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAILED: $*" >&2; failures=$((failures + 1)); }

# expect_error NAME FORBIDDEN_FILE CMD...: non-zero exit, exactly one line on
# stderr starting with the tool's name, and FORBIDDEN_FILE not created.
expect_error() {
  local name=$1 forbidden=$2; shift 2
  checks=$((checks + 1))
  local rc=0
  (cd "$work" && "$@" >"$work/out.txt" 2>"$work/err.txt") || rc=$?
  local lines
  lines=$(wc -l <"$work/err.txt")
  if [ "$rc" -eq 0 ]; then fail "$name: exit code 0"; return; fi
  if [ "$lines" -ne 1 ]; then fail "$name: $lines lines on stderr: $(cat "$work/err.txt")"; return; fi
  if [ -n "$forbidden" ] && [ -e "$work/$forbidden" ]; then fail "$name: wrote $forbidden"; return; fi
  echo "ok: $name -> $(cat "$work/err.txt")"
}

# field KEY: the value after KEY on the last command's stdout (pme_compare's "key value" pairs).
field() { awk -v k="$1" '{ for (i = 1; i < NF; i += 2) if ($i == k) print $(i + 1) }' "$work/out.txt"; }

# expect_ok NAME CMD...: exit code 0.
expect_ok() {
  local name=$1; shift
  checks=$((checks + 1))
  if (cd "$work" && "$@" >"$work/out.txt" 2>"$work/err.txt"); then echo "ok: $name"
  else fail "$name: exit code non-zero: $(cat "$work/err.txt")"; fi
}

# expect_true NAME TEST...: a shell test that must hold.
expect_true() {
  local name=$1; shift
  checks=$((checks + 1))
  if (cd "$work" && "$@"); then echo "ok: $name"; else fail "$name"; fi
}

finish() {
  echo "$((checks - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ]
}

# A small valid triangle mesh (a tetrahedron), a quad mesh, a NaN mesh.
write_fixtures() {
  cat >"$work/tet.off" <<'MESH'
OFF
4 4 0
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 1 2 3
3 0 3 2
MESH
  cat >"$work/tet_moved.off" <<'MESH'
OFF
4 4 0
0 0 0
1.2 0 0
0 1 0.1
0 0 1.5
3 0 2 1
3 0 1 3
3 1 2 3
3 0 3 2
MESH
  cat >"$work/tet_other.off" <<'MESH'
OFF
4 4 0
0 0 0
1 0 0
0 1 0
0 0 1
3 0 1 2
3 0 3 1
3 1 3 2
3 0 2 3
MESH
  cat >"$work/quad.off" <<'MESH'
OFF
5 5 0
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 1
4 0 3 2 1
3 0 1 4
3 1 2 4
3 2 3 4
3 3 0 4
MESH
  cat >"$work/nan.obj" <<'MESH'
v 0 0 0
v 1 0 0
v 0 nan 0
v 0 0 1
f 1 3 2
f 1 2 4
f 2 3 4
f 1 4 3
MESH
  echo "this is not a mesh" >"$work/garbage.off"
}
