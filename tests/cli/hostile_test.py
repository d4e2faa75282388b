"""Hostile input for the hexcut command line, and determinism of its output files.

Every run must end in a clear error (exit 1 bad input, 2 bad command line) naming the problem,
never in a crash, a signal, a sanitizer report or an empty message.

Usage: hostile_test.py HEXCUT MODELS_DIR GROUP  (GROUP: inspect, grid, files, cut, determinism)
Exit 77 (ctest: skipped) when the group needs a subcommand this hexcut does not have yet.
"""
import json
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile

HEXCUT, MODELS, GROUP = sys.argv[1], sys.argv[2], sys.argv[3]
WORK = tempfile.mkdtemp(prefix="hexcut_hostile_")
failures = []
CRASH_SIGNS = ("Sanitizer", "runtime error", "terminate called", "Segmentation", "Aborted")


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    # Output may quote paths that are not UTF-8.
    p = subprocess.run([HEXCUT, *args], capture_output=True, encoding="utf-8", errors="replace",
                       timeout=300)
    line = "hexcut " + " ".join(args)
    check(p.returncode >= 0, f"{line}: killed by signal {-p.returncode}")
    check(not any(s in p.stderr for s in CRASH_SIGNS), f"{line}: crashed: {p.stderr[-2000:]}")
    return p.returncode, p.stdout, p.stderr


def refused(args, code, *parts):
    """The command fails with `code`, writes nothing on stdout, and stderr holds each part."""
    rc, out, err = run(*args)
    line = "hexcut " + " ".join(args)
    check(rc == code, f"{line}: exit {rc}, expected {code}: {err!r}")
    check(err.strip() != "", f"{line}: no message")
    for part in parts:
        check(part in err, f"{line}: stderr lacks {part!r}: {err!r}")
    return err


def work(name):
    return os.path.join(WORK, name)


def write(name, data):
    with open(work(name), "wb") as f:
        f.write(data)
    return work(name)


def glb(doc, binary):
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


CUBE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_TRIANGLES = [(0, 3, 2), (0, 2, 1), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6),
                  (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def cube_glb(count=36, byte_length=None):
    positions = b"".join(struct.pack("<3f", *p) for p in CUBE)
    indices = b"".join(struct.pack("<3I", *t) for t in CUBE_TRIANGLES)
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 1]},
                         {"bufferView": 1, "componentType": 5125, "count": count, "type": "SCALAR"}],
           "bufferViews": [{"buffer": 0, "byteLength": 96}, {"buffer": 0, "byteOffset": 96, "byteLength": 144}],
           "buffers": [{"byteLength": byte_length or 240}]}
    return glb(doc, positions + indices)


def binary_stl(points, triangles):
    out = b"hexcut hostile test".ljust(80, b"\0") + struct.pack("<I", len(triangles))
    for t in triangles:
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *points[i]) for i in t) + b"\0\0"
    return out


def dented_cube_stl():
    """The cube with corner (1,1,1) pushed through its bottom face: closed, wound outward, and
    crossing itself."""
    points = list(CUBE)
    points[6] = (0.3, 0.3, -0.5)
    return binary_stl(points, CUBE_TRIANGLES)


def inspect():
    rng = random.Random(5)
    for name in ("noise.glb", "noise.gltf", "noise.stl", "noise"):
        for size in (1, 84, 1000):
            path = write(name, bytes(rng.randrange(256) for _ in range(size)))
            refused(["inspect", path], 1, name + ": ")
    path = write("empty.glb", b"")
    refused(["inspect", path], 1, "empty.glb: empty file")
    # Truncated copies of the shared models.
    for model in ("sphere.glb", "sphere.stl", "wavy_sheet.glb"):
        with open(os.path.join(MODELS, model), "rb") as f:
            data = f.read()
        for cut in (12, 20, len(data) // 3, len(data) - 1):
            name = f"cut{cut}_{model}"
            refused(["inspect", write(name, data[:cut])], 1, name + ": ")
    # Absurd declared counts.
    refused(["inspect", write("count.glb", cube_glb(count=1 << 31))], 1, "count.glb: ", "2147483648")
    refused(["inspect", write("buffer.glb", cube_glb(byte_length=1 << 40))], 1, "buffer.glb: ",
            "1099511627776")
    stl = bytearray(binary_stl(CUBE, CUBE_TRIANGLES))
    stl[80:84] = struct.pack("<I", 0xFFFFFFFF)
    refused(["inspect", write("many.stl", bytes(stl))], 1, "many.stl: ", "4294967295")
    # A self-intersecting closed cutter loads, with the problem reported.
    path = write("dented.stl", dented_cube_stl())
    rc, out, _ = run("inspect", path, "--json")
    check(rc == 0, f"inspect dented.stl: exit {rc}")
    if rc == 0:
        part = json.loads(out)["parts"][0]
        check(part["closed"] is True, "dented cube: not closed")
        check(part["self_intersecting_pairs"] > 0, f"dented cube: {part['self_intersecting_pairs']} pairs")
        check(any("self-intersecting" in p for p in part["problems"]), f"dented cube: {part['problems']}")
    rc, out, _ = run("inspect", path)
    check(rc == 0 and "self-intersecting" in out, f"inspect dented.stl (text): {out!r}")
    # A clean model reports none.
    rc, out, _ = run("inspect", os.path.join(MODELS, "torus.glb"), "--json")
    check(rc == 0 and json.loads(out)["parts"][0]["self_intersecting_pairs"] == 0, "torus: self-intersecting")


def grid():
    out = work("g.vtk")
    box = "0,0,0,1,1,1"
    for cells in ("0", "-1", "abc", "1e3", "3.0", "", "99999999999999", "100001", "0x10", "3,,3"):
        refused(["grid", "--box", box, "--cells", cells, "-o", out], 2, "cells")
    for bad_box, part in [("nan,0,0,1,1,1", "'nan'"), ("0,0,0,-1,1,1", "axis x"),
                          ("0,0,0,1,1,0", "axis z"), ("0,0,0,1,1,1,1", "expected 6"),
                          ("-1e308,0,0,1e308,1,1", "box"), ("0,0,0,1e-320,1,1", "box"),
                          ("0,0,0,1,1,1e999", "'1e999'")]:
        refused(["grid", "--box", bad_box, "--cells", "2", "-o", out], 2, part)
    check(not os.path.exists(out), "a refused grid wrote its output")


def files():
    # Missing, unwritable and odd output and input paths: exit 1 naming the path.
    os.mkdir(work("dir.vtk"))
    write("plain", b"x")
    for target in (work("dir.vtk"), work("plain/x.vtk"), work("missing/x.vtk")):
        refused(["grid", "--box", "0,0,0,1,1,1", "--cells", "2", "-o", target], 1, target)
    for source in (work("dir.vtk"), work("missing.vtk"), write("empty.vtk", b""),
                   write("noise.vtu", bytes(random.Random(3).randrange(256) for _ in range(500)))):
        refused(["quality", source], 1, os.path.basename(source.rstrip("/")))
        refused(["convert", source, "-o", work("c.vtu")], 1, os.path.basename(source))
        refused(["inspect", source], 1, os.path.basename(source))
    # A path that is not UTF-8 (Linux paths are bytes) still gives a JSON report.
    odd = work(os.fsdecode(b"\xe9.vtk"))
    rc, _, _ = run("grid", "--box", "0,0,0,1,1,1", "--cells", "2", "-o", odd)
    rc, out, err = run("quality", odd, "--json")
    check(rc == 0 and json.loads(out)["file"].endswith("\ufffd.vtk"), f"quality of a non-UTF-8 path: {rc} {err!r}")
    grid_file = work("ok.vtk")
    run("grid", "--box", "0,0,0,1,1,1", "--cells", "2", "-o", grid_file)
    refused(["convert", grid_file, "-o", work("plain/c.vtu")], 1, "plain/c.vtu")
    check(not os.path.exists(work("c.vtu")), "a refused convert wrote its output")


def has_command(name):
    rc, out, _ = run("--help")
    return rc == 0 and any(line.split()[:1] == [name] for line in out.splitlines())


def cut():
    if not has_command("cut"):
        print("cut: hexcut has no 'cut' command yet; skipped")
        sys.exit(77)
    sphere = os.path.join(MODELS, "sphere.glb")
    out = work("c.vtk")
    for cells in ("0", "-3", "abc", "nan"):
        refused(["cut", sphere, "--cells", cells, "-o", out], 2, "--cells")
    for value in ("nan", "-1", "inf", "x"):
        refused(["cut", sphere, "--margin", value, "-o", out], 2, "--margin")
        refused(["cut", sphere, "--smooth", value, "-o", out], 2, "--smooth")
    refused(["cut", sphere, "--keep", "sideways", "-o", out], 2, "sideways")
    refused(["cut", sphere, "--box", "0,0,0,1,1,0", "-o", out], 1, "axis z")
    refused(["cut", sphere, "--box", "1,0,0,0,1,1", "-o", out], 1, "axis x")
    # Too big for the grid, or for memory: refused up front, quickly, with the estimate.
    refused(["cut", sphere, "--cells", "2000", "-o", out], 1, "cells", "limit")
    refused(["cut", sphere, "--cells", "500", "-o", out], 1, "cells", "would need about")
    refused(["cut", write("noise.glb", bytes(range(256)) * 4), "-o", out], 1, "noise.glb")
    refused(["cut", work("nothing.glb"), "-o", out], 1, "nothing.glb")
    # An output that cannot be written is refused before the cut, not after it.
    os.mkdir(work("dir.vtk"))
    for target in (work("missing/c.vtk"), work("dir.vtk")):
        refused(["cut", sphere, "--cells", "8", "-o", target], 1, target, "cannot open for writing")
    check(not os.path.exists(out), "a refused cut wrote its output")
    odd = work(os.fsdecode(b"\xe9.vtk"))
    rc, text, err = run("cut", sphere, "--cells", "8", "-o", odd, "--json")
    check(rc == 0 and json.loads(text)["output"].endswith("\ufffd.vtk"), f"cut to a non-UTF-8 path: {rc} {err!r}")
    # A self-intersecting closed cutter: refused where its inside decides (the note of the loader
    # first), meshed with a warning for keep all.
    dented = write("dented.stl", dented_cube_stl())
    crossing = "cutter 'dented' is self-intersecting: its triangles 0 and 3 cross near ("
    for keep in ("outside", "inside"):
        refused(["cut", dented, "--keep", keep, "--cells", "8", "-o", out], 1,
                "part 'dented': self-intersecting", crossing, "no well-defined inside", "keep all")
    rc, text, err = run("cut", dented, "--keep", "all", "--cells", "8", "-o", work("all.vtk"), "--json")
    check(rc in (0, 3) and any(w.startswith(crossing) for w in json.loads(text)["warnings"]),
          f"cut dented.stl --keep all: exit {rc}, no warning of the crossing: {text[-500:]!r} {err!r}")
    # Cutters that miss the box: refused when none meets it, a warning for each one that does not.
    torus = os.path.join(MODELS, "torus.glb")
    refused(["cut", sphere, torus, "--box", "5,5,5,6,6,6", "-o", out], 1,
            "no cutter meets the box (5, 5, 5)..(6, 6, 6)",
            "cutter 'sphere' does not intersect the box (it lies entirely outside)",
            "cutter 'torus' does not intersect the box (it lies entirely outside)")
    refused(["cut", sphere, "--box", "-0.1,-0.1,-0.1,0.1,0.1,0.1", "-o", out], 1,
            "cutter 'sphere' does not intersect the box (the box lies inside it)")
    rc, text, err = run("cut", sphere, write("far.stl", binary_stl([(p[0] + 5, p[1], p[2]) for p in CUBE], CUBE_TRIANGLES)),
                        "--box", "-0.5,-0.5,-0.5,0.5,0.5,0.5", "--cells", "8", "-o", work("far.vtk"), "--json")
    check(rc == 0 and json.loads(text)["warnings"] == ["cutter 'far' does not intersect the box (it lies entirely outside); it is ignored"],
          f"cut sphere + far cube: exit {rc}: {text[-500:]!r} {err!r}")


def determinism():
    """The same input and options give byte-identical files, run after run."""
    def same_twice(args_of, name):
        paths = [work(f"{i}_{name}") for i in (1, 2)]
        for p in paths:
            rc, _, err = run(*args_of(p))
            check(rc == 0, f"{name}: exit {rc}: {err}")
        with open(paths[0], "rb") as a, open(paths[1], "rb") as b:
            check(a.read() == b.read(), f"{name}: two runs wrote different bytes")
    for ext in ("vtk", "vtu"):
        same_twice(lambda p: ["grid", "--box", "-1,-2,-3,4,5,6", "--cells", "7", "-o", p], "grid." + ext)
    run("grid", "--box", "0,0,0,1,2,3", "--cells", "5", "-o", work("src.vtk"))
    same_twice(lambda p: ["convert", work("src.vtk"), "-o", p], "convert.vtu")
    outs = [run("inspect", os.path.join(MODELS, "two_cylinders.glb"), "--json")[1] for _ in range(2)]
    check(outs[0] == outs[1] and outs[0], "inspect --json differs between runs")
    if has_command("cut"):
        same_twice(lambda p: ["cut", os.path.join(MODELS, "sphere.glb"), "--cells", "12", "-o", p], "cut.vtk")
    else:
        print("determinism: no 'cut' command yet; grid, convert and inspect checked")


try:
    {"inspect": inspect, "grid": grid, "files": files, "cut": cut,
     "determinism": determinism}[GROUP]()
finally:
    shutil.rmtree(WORK)
print(f"hostile {GROUP}: {len(failures)} failures")
sys.exit(1 if failures else 0)
