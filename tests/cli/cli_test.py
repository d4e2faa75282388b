"""Tests of the hexcut command line: exit codes, messages and figures of each subcommand.

Usage: cli_test.py HEXCUT MODELS_DIR GROUP  (GROUP: general, grid, quality, inspect, convert)
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

HEXCUT, MODELS, GROUP = sys.argv[1], sys.argv[2], sys.argv[3]
WORK = tempfile.mkdtemp(prefix="hexcut_cli_")
failures = []


def run(*args):
    p = subprocess.run([HEXCUT, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def expect(args, code, stderr_has=(), stdout_has=()):
    rc, out, err = run(*args)
    check(rc == code, f"hexcut {' '.join(args)}: exit {rc}, expected {code}\n{err}")
    for s in stderr_has:
        check(s in err, f"hexcut {' '.join(args)}: stderr lacks {s!r}: {err!r}")
    for s in stdout_has:
        check(s in out, f"hexcut {' '.join(args)}: stdout lacks {s!r}")
    return out, err


def work(name):
    return os.path.join(WORK, name)


def json_of(args, code=0):
    out, _ = expect(args, code)
    return json.loads(out)  # the whole of stdout must be one JSON document


def write_ascii_vtk(path, points, cells, types=None):
    types = types or [12] * len(cells)
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\ntest\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write(f"POINTS {len(points)} double\n")
        f.writelines(" ".join(repr(float(c)) for c in p) + "\n" for p in points)
        f.write(f"CELLS {len(cells)} {sum(len(c) + 1 for c in cells)}\n")
        f.writelines(f"{len(c)} " + " ".join(map(str, c)) + "\n" for c in cells)
        f.write(f"CELL_TYPES {len(cells)}\n" + "\n".join(map(str, types)) + "\n")


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(b))


UNIT_HEX = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def general():
    out, _ = expect(["--help"], 0, stdout_has=["Commands:", "grid", "quality", "inspect"])
    expect(["--version"], 0, stdout_has=["hexcut "])
    expect([], 2, stderr_has=["Usage: hexcut"])
    expect(["frobnicate"], 2, stderr_has=["unknown command 'frobnicate'"])
    for cmd in ("grid", "quality", "inspect", "convert"):
        expect([cmd, "--help"], 0, stdout_has=[f"Usage: hexcut {cmd}"])
        expect([cmd, "-h"], 0, stdout_has=[f"Usage: hexcut {cmd}"])
    expect(["quality"], 2, stderr_has=["missing argument"])
    expect(["quality", "a.vtk", "b.vtk"], 2, stderr_has=["unexpected argument 'b.vtk'"])
    expect(["quality", "--bogus", "a.vtk"], 2, stderr_has=["unknown option '--bogus'"])


def grid():
    box = "0,0,0,2,1,1"
    for ext in ("vtk", "vtu"):
        path = work(f"g.{ext}")
        expect(["grid", "--box", box, "--cells", "4", "-o", path], 0, stdout_has=["16 hexes"])
        doc = json_of(["quality", path, "--json"])
        check(doc["hexes"] == 16 and doc["nodes"] == 45, f"grid {ext}: counts {doc['hexes']}")
        check(doc["valid"] is True, f"grid {ext}: not valid")
        check(doc["region_hexes"] == {"0": 16}, f"grid {ext}: regions {doc['region_hexes']}")
        m = doc["quality"]["metrics"]
        check(close(m["scaled_jacobian"]["min"], 1) and close(m["shape"]["min"], 1), f"grid: SJ/shape {m}")
        check(close(m["volume"]["average"], 0.125), f"grid: volume {m['volume']['average']}")
    path = work("g345.vtu")
    expect(["grid", "--box=-1,-1,-1,2,3,4", "--cells=3,4,5", "--output", path], 0,
           stdout_has=["3 x 4 x 5 = 60 hexes"])
    doc = json_of(["quality", path, "--json"])
    check(doc["hexes"] == 60 and doc["nodes"] == 120, "grid 3,4,5: counts")
    check(close(doc["quality"]["metrics"]["volume"]["average"], 1.0), "grid 3,4,5: volume")
    # Bad values are usage errors (2) naming the option; an unwritable output is bad input (1).
    out = work("x.vtk")
    for box_value, message in [("0,0,0,1,1,nan", "--box: 'nan'"), ("0,0,0,1,1,abc", "'abc'"),
                               ("0,0,0,1,1", "expected 6"), ("0,0,0,1,1,0", "axis z"),
                               ("0,0,0,1,1,inf", "'inf'")]:
        expect(["grid", "--box", box_value, "--cells", "3", "-o", out], 2, stderr_has=[message])
    for cells, message in [("-3", "'-3' is not a positive"), ("0", "'0'"), ("2.5", "'2.5'"),
                           ("x", "'x'"), ("3,4", "expected 1 or 3"), ("100000000", "cells")]:
        expect(["grid", "--box", box, "--cells", cells, "-o", out], 2, stderr_has=[message])
    expect(["grid", "--box", box, "--cells"], 2, stderr_has=["--cells needs a value"])
    expect(["grid", "--cells", "3", "-o", out], 2, stderr_has=["--box and --cells are required"])
    expect(["grid", "--box", box, "--cells", "3"], 2, stderr_has=["-o OUT.vtk|OUT.vtu is required"])
    expect(["grid", "--box", box, "--cells", "3", "-o", work("x.obj")], 2, stderr_has=[".vtk or .vtu"])
    expect(["grid", "--box", box, "--cells", "3", "-o", "/nonexistent-dir/x.vtk"], 1,
           stderr_has=["/nonexistent-dir/x.vtk: cannot open for writing"])
    check(not os.path.exists(out), "a failed grid command wrote a file")


def quality():
    # A 2 x 1 x 0.5 box: hand-computed metrics.
    box = [(x * 2, y, z * 0.5) for (x, y, z) in UNIT_HEX]
    write_ascii_vtk(work("box.vtk"), box, [list(range(8))])
    out, _ = expect(["quality", work("box.vtk")], 0,
                    stdout_has=["Avg.", "Std. Dev.", "Min.", "Max.", "Shape", "Scaled Jac.", "valid"])
    check(out.index("Shape") < out.index("Scaled Jac.") < out.index("Jacobian "), "row order")
    m = json_of(["quality", work("box.vtk"), "--json"])["quality"]["metrics"]
    for key, want in [("scaled_jacobian", 1.0), ("shape", 3 / 5.25), ("jacobian", 1.0),
                      ("condition", 1.75), ("skew", 0.0), ("edge_ratio", 4.0), ("volume", 1.0)]:
        check(close(m[key]["min"], want) and close(m[key]["max"], want), f"box {key}: {m[key]}")
    # Verdict 1.4.5's reference hex (DESIGN.md section 4).
    ref = [(-.2, -.7, -.3), (-.7, .4, -.6), (-.5, .5, .3), (-.3, -.5, .5), (.5, -.8, -.2),
           (.4, .4, -.6), (.2, .5, .2), (.5, -.3, .8)]
    write_ascii_vtk(work("ref.vtk"), ref, [list(range(8))])
    m = json_of(["quality", work("ref.vtk"), "--json"])["quality"]["metrics"]
    for key, want in [("scaled_jacobian", 0.77784951012), ("shape", 0.78978528102),
                      ("skew", 0.24588970374), ("condition", 1.2730598257)]:
        check(close(m[key]["average"], want, 1e-10), f"reference hex {key}: {m[key]['average']}")
    # Two stacked hexes, the upper one inside out: invalid, exit 3, said loudly.
    pts = UNIT_HEX + [(x, y, z + 1) for (x, y, z) in UNIT_HEX[4:]]
    write_ascii_vtk(work("inv.vtk"), pts, [list(range(8)), [8, 9, 10, 11, 4, 5, 6, 7]])
    expect(["quality", work("inv.vtk")], 3, stderr_has=["inv.vtk", "INVALID"],
           stdout_has=["INVALID MESH", "inverted"])
    doc = json_of(["quality", work("inv.vtk"), "--json"], 3)
    check(doc["valid"] is False and doc["check"]["inverted_hexes"] == 1, "inverted: json")
    # A hex and a quad: the quad is skipped with a note; the hex is measured.
    write_ascii_vtk(work("mixed.vtk"), UNIT_HEX, [list(range(8)), [0, 1, 2, 3]], [12, 9])
    expect(["quality", work("mixed.vtk")], 0, stderr_has=["note", "quad (VTK type 9)"])
    doc = json_of(["quality", work("mixed.vtk"), "--json"])
    check(doc["skipped_cells"] == 1 and doc["hexes"] == 1, "mixed: counts")
    # Unreadable or malformed files: exit 1 and a message naming the file.
    expect(["quality", work("missing.vtu")], 1, stderr_has=["missing.vtu: cannot open"])
    expect(["quality", os.path.join(MODELS, "sphere.glb")], 1,
           stderr_has=["sphere.glb: not a VTK file"])
    expect(["grid", "--box", "0,0,0,1,1,1", "--cells", "3", "-o", work("t.vtk")], 0)
    with open(work("t.vtk"), "rb") as f:
        data = f.read()
    for name, blob in [("cut.vtk", data[:len(data) // 2]), ("cut.vtu", b"<VTKFile"),
                       ("nan.vtk", open(work("box.vtk"), "rb").read().replace(b"0.5", b"nan", 1))]:
        with open(work(name), "wb") as f:
            f.write(blob)
        expect(["quality", work(name)], 1, stderr_has=[name + ": "])


def inspect():
    doc = json_of(["inspect", os.path.join(MODELS, "sphere.glb"), "--json"])
    check(doc["totals"]["parts"] == 1 and doc["totals"]["triangles"] == 5120, "sphere: totals")
    expect(["inspect", os.path.join(MODELS, "two_cylinders.stl")], 0, stdout_has=["8448"])
    # Every bad model is refused (1, naming the file) or loaded with its problem reported.
    bad = os.path.join(MODELS, "bad")
    refused = set()
    for name in sorted(os.listdir(bad)):
        rc, out, err = run("inspect", os.path.join(bad, name), "--json")
        check(rc in (0, 1), f"inspect {name}: exit {rc}")
        if rc == 1:
            refused.add(name)
            check(name in err and out == "", f"inspect {name}: message {err!r}")
        else:
            problems = [p for part in json.loads(out)["parts"] for p in part["problems"]]
            check(problems, f"inspect {name}: loaded without a reported problem")
    must_refuse = {"truncated.glb", "bad_indices.glb", "nan_positions.glb", "nan_positions.stl",
                   "not_gltf.glb", "no_mesh.glb", "empty.stl", "empty_mesh.glb",
                   "missing_buffer.gltf"}
    check(must_refuse <= refused, f"inspect: not refused: {sorted(must_refuse - refused)}")
    # Those that load are cut (within run()'s timeout: the mixed-winding sphere, taken for a
    # sheet without a rim, once did not end): a mesh, or a refusal naming the cutter.
    for name in sorted(set(os.listdir(bad)) - refused):
        rc, out, err = run("cut", os.path.join(bad, name), "--cells", "20", "-o", work("bad.vtu"))
        check(rc in (0, 1), f"cut {name}: exit {rc}\n{err}")
        check(rc == 0 or "cutter '" in err, f"cut {name}: message {err!r}")
    # Its reversed half turned back, it is the sphere.
    sphere = json_of(["cut", os.path.join(MODELS, "sphere.glb"), "--cells", "20",
                      "-o", work("s.vtu"), "--json"])
    out, _ = expect(["cut", os.path.join(bad, "mixed_winding_sphere.glb"), "--cells", "20",
                     "-o", work("m.vtu"), "--json"], 0,
                    stderr_has=["2528 triangles wound against their neighbours reversed"])
    mixed = json.loads(out)
    check(mixed["valid"] and mixed["counts"]["hexes"] == sphere["counts"]["hexes"],
          f"cut mixed_winding_sphere: {mixed['counts']} against {sphere['counts']}")
    expect(["inspect", work("nothing.glb")], 1, stderr_has=["nothing.glb"])


def convert():
    # A distorted grid written by python; converting through .vtu and back is exact.
    pts = [(x + 0.1 * math.sin(7 * y + z), y + 0.05 * x * z, z + 1 / 3 * 0.1 * x)
           for z in range(3) for y in range(3) for x in range(3)]
    cells = [[i + 3 * j + 9 * k + d for d in (0, 1, 4, 3, 9, 10, 13, 12)]
             for k in range(2) for j in range(2) for i in range(2)]
    write_ascii_vtk(work("d.vtk"), pts, cells)
    expect(["convert", work("d.vtk"), "-o", work("d.vtu")], 0, stdout_has=["8 hexes, 27 nodes"])
    expect(["convert", work("d.vtu"), "-o", work("d2.vtk")], 0)
    expect(["convert", work("d.vtk"), "-o", work("d1.vtk")], 0)
    with open(work("d1.vtk"), "rb") as a, open(work("d2.vtk"), "rb") as b:
        check(a.read() == b.read(), "convert: vtk -> vtu -> vtk differs from vtk -> vtk")
    q1 = json_of(["quality", work("d.vtk"), "--json"])["quality"]
    q2 = json_of(["quality", work("d2.vtk"), "--json"])["quality"]
    check(q1 == q2, "convert: quality changed")
    expect(["convert", work("d.vtk")], 2, stderr_has=["-o OUT.vtk|OUT.vtu is required"])
    expect(["convert", work("nope.vtk"), "-o", work("e.vtk")], 1, stderr_has=["nope.vtk"])


try:
    {"general": general, "grid": grid, "quality": quality, "inspect": inspect,
     "convert": convert}[GROUP]()
finally:
    shutil.rmtree(WORK)
print(f"{GROUP}: {len(failures)} failures")
sys.exit(1 if failures else 0)
