#!/usr/bin/env python3
"""Hostile-input campaign for the command-line tools: mutates small valid
input files (byte flips, cut files, numbers replaced by extreme or
malformed ones, lines repeated or dropped) and runs every tool on them.

A run is a crash if the tool dies from a signal, a hang if it runs past the
time limit, a bad message if it fails with anything but exactly one line on
stderr, or with a line that shows internals (std::, bad_alloc, CGAL,
CHOLMOD, a source file), and a stray file if it leaves a staging file or an
output after failing. Prints the counts per tool and fails if any is not 0.

    python3 scripts/mutate_tools.py [--build build/release] [--mutants 10000] [--jobs 2] [--seed 1]
"""
import argparse
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

def grid_off(n, z_amp, dz=0.0):
    lines = ["OFF", f"{(n + 1) ** 2} {2 * n * n} 0"]
    for j in range(n + 1):
        for i in range(n + 1):
            lines.append(f"{i / n:.6f} {j / n:.6f} {z_amp * ((i * 7 + j * 3) % 5) / 5 + dz:.6f}")
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            lines.append(f"3 {a} {a + 1} {a + n + 2}")
            lines.append(f"3 {a} {a + n + 2} {a + n + 1}")
    return "\n".join(lines) + "\n"


def obj_of(off):
    rows = [l for l in off.splitlines() if l.strip()]
    nv, nf = map(int, rows[1].split()[:2])
    out = [f"v {r}" for r in rows[2:2 + nv]]
    for r in rows[2 + nv:2 + nv + nf]:
        k = r.split()
        out.append("f " + " ".join(str(int(x) + 1) for x in k[1:]))
    return "\n".join(out) + "\n"


def ply_of(off):
    rows = [l for l in off.splitlines() if l.strip()]
    nv, nf = map(int, rows[1].split()[:2])
    head = ["ply", "format ascii 1.0", f"element vertex {nv}", "property float x", "property float y",
            "property float z", f"element face {nf}", "property list uchar int vertex_indices", "end_header"]
    return "\n".join(head + rows[2:2 + nv + nf]) + "\n"


EXTREME = ["1e308", "-1e308", "1e400", "nan", "inf", "-1", "3.7", "2147483648", "99999999999999999999",
           "0x10", "1e-320", "", "-0", "+5", "1,5", "1e154", "1e300"]


def mutate(text, rng):
    data = bytearray(text.encode())
    op = rng.randrange(7)
    if op == 0 and data:  # flip bytes
        for _ in range(rng.randint(1, 4)):
            data[rng.randrange(len(data))] = rng.randrange(256)
        return bytes(data)
    if op == 1:  # cut
        return bytes(data[:rng.randrange(len(data) + 1)])
    tokens = re.split(r"(\s+)", text)
    numbers = [i for i, t in enumerate(tokens) if re.fullmatch(r"[-+0-9.eE]+", t)]
    if op in (2, 3) and numbers:  # a number (or several) replaced
        for _ in range(1 if op == 2 else rng.randint(2, 6)):
            tokens[rng.choice(numbers)] = rng.choice(EXTREME)
        return "".join(tokens).encode()
    lines = text.splitlines(True)
    if op == 4 and lines:  # a line repeated
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i] * rng.randint(1, 3))
        return "".join(lines).encode()
    if op == 5 and lines:  # a line dropped
        del lines[rng.randrange(len(lines))]
        return "".join(lines).encode()
    if numbers:  # a number scaled hugely
        i = rng.choice(numbers)
        try:
            tokens[i] = repr(float(tokens[i]) * rng.choice([1e150, 1e300, -1e200, 1e-300]))
        except ValueError:
            pass
        return "".join(tokens).encode()
    return bytes(data)


INTERNALS = re.compile(r"std::|bad_alloc|_M_|CGAL|cholmod_|CHOLMOD (warning|error)|\.c line|\.cpp|\.hpp|\.h:|what\(\)|"
                       r"terminate called|Assertion|Poisson_solver:|set_frame:")


def tools(build):
    b = os.path.join(os.path.abspath(build), "examples")
    return {
        "pme_denoise": (os.path.join(b, "pme_denoise"), ["grid.off"], lambda f: [f["grid.off"], "-o", "out.off", "--iterations", "2"]),
        "pme_compare": (os.path.join(b, "pme_compare"), ["grid.off"],
                        lambda f: [f["grid.off"], "grid2.off", "--face-angles", "out.txt"]),
        "pme_morph": (os.path.join(b, "pme_morph"), ["grid.off"], lambda f: [f["grid.off"], "grid2.off", "--frames", "3", "--out-dir", "out"]),
        "pme_deform": (os.path.join(b, "pme_deform"), ["grid.off", "grid.sel", "grid.def"],
                       lambda f: [f["grid.off"], "--sel", f["grid.sel"], "--def", f["grid.def"], "-o", "out.off"]),
        "pme_merge": (os.path.join(b, "pme_merge"), ["tet_open.off", "grid.off"],
                      lambda f: [f["grid.off"], f["tet_open.off"], "-o", "out.off"]),
        "pme_generate": (os.path.join(b, "pme_generate"), [], None),
    }


def seeds():
    grid = grid_off(4, 0.2)
    files = {
        "grid.off": grid, "grid.obj": obj_of(grid), "grid.ply": ply_of(grid),
        "grid2.off": grid_off(4, 0.2, 0.1),
        "grid.sel": "".join("0\n" if i < 5 else "2\n" if i >= 20 else "1\n" for i in range(25)),
        "grid.def": "1 0 0 0.2\n0 1 0 0\n0 0 1 0.3\n0 0 0 1\n",
        "tet_open.off": "OFF\n4 3 0\n0 0 1\n1 0 1\n0 1 1\n0.3 0.3 1.5\n3 0 1 3\n3 1 2 3\n3 2 0 3\n",
    }
    return files


def run_one(args):
    tool, exe, make_argv, inputs, mutant_of, k, timeout = args
    rng = random.Random(k)
    work = tempfile.mkdtemp(prefix="pme_mut_")
    try:
        files = dict(inputs)
        for name, text in files.items():
            with open(os.path.join(work, name), "w") as fh:
                fh.write(text)
        if tool == "pme_generate":
            shape = rng.choice(["bar", "tube", "open-tube", "hemisphere", "bumps"])
            nums = [rng.choice(EXTREME + ["3", "8", "1", "0.5", "2", "0"]) for _ in range(rng.randint(0, 5))]
            argv = [shape] + nums + rng.choice([[], ["--twist", rng.choice(EXTREME) + ",1"], ["--rotate", "x," + rng.choice(EXTREME)]]) + ["-o", "out.off"]
        else:
            # mutate one of the tool's inputs; the format too, now and then
            name = mutant_of[rng.randrange(len(mutant_of))]
            ext = name.rsplit(".", 1)[1]
            if ext == "off" and rng.random() < 0.3:
                ext = rng.choice(["obj", "ply"])
                base = files["grid.obj" if ext == "obj" else "grid.ply"]
            else:
                base = files[name]
            target = f"mutant.{ext}"
            with open(os.path.join(work, target), "wb") as fh:
                fh.write(mutate(base, rng))
            chosen = {n: n for n in files}
            chosen[name] = target
            argv = make_argv(chosen)
        try:
            p = subprocess.run([exe] + argv, cwd=work, capture_output=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return tool, "hang", argv
        if p.returncode < 0 or p.returncode > 1:
            return tool, "crash", argv + [f"rc={p.returncode}", p.stderr.decode(errors="replace")[-300:]]
        err = p.stderr.decode(errors="replace").strip().split("\n")
        if p.returncode == 1:
            if len(err) != 1:
                return tool, "bad message", argv + err[:3]
            if INTERNALS.search(err[0]):
                return tool, "bad message", argv + err
            left = [n for n in os.listdir(work) if n.startswith(".") and ".pme-" in n]
            if left or os.path.exists(os.path.join(work, "out.off")) or os.path.exists(os.path.join(work, "out.txt")) \
                    or os.path.exists(os.path.join(work, "out")):
                return tool, "stray file", argv + left
            return tool, "refused", None
        return tool, "ok", None
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--mutants", type=int, default=10000)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=20.0)
    ap.add_argument("--tools", default="")
    a = ap.parse_args()
    files = seeds()
    table = tools(a.build)
    chosen = [t for t in table if not a.tools or t in a.tools.split(",")]
    jobs = []
    for ti, t in enumerate(chosen):
        exe, mutated, make_argv = table[t]
        for k in range(a.mutants):
            jobs.append((t, exe, make_argv, files, mutated, a.seed * 1000003 + k * 7919 + ti * 104729, a.timeout))
    counts = {t: {} for t in chosen}
    examples = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for tool, kind, detail in pool.map(run_one, jobs, chunksize=8):
            counts[tool][kind] = counts[tool].get(kind, 0) + 1
            if detail is not None and (tool, kind) not in examples:
                examples[(tool, kind)] = detail
    bad = 0
    print(f"{'tool':14} {'runs':>6} {'ok':>6} {'refused':>8} {'crash':>6} {'hang':>5} {'bad msg':>8} {'stray':>6}")
    for t in chosen:
        c = counts[t]
        print(f"{t:14} {sum(c.values()):6} {c.get('ok', 0):6} {c.get('refused', 0):8} {c.get('crash', 0):6} "
              f"{c.get('hang', 0):5} {c.get('bad message', 0):8} {c.get('stray file', 0):6}")
        bad += c.get("crash", 0) + c.get("hang", 0) + c.get("bad message", 0) + c.get("stray file", 0)
    for (t, kind), d in sorted(examples.items()):
        print(f"first {kind} of {t}: {d}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
