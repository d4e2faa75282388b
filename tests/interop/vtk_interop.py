"""VTK interoperability of hexcut's mesh files, checked with VTK itself (python3-vtk9).

1. A randomly distorted (still valid) grid, written by this script as legacy ASCII, goes through
   `hexcut convert` to our .vtk and .vtu. VTK's vtkUnstructuredGridReader and
   vtkXMLUnstructuredGridReader read them back: positions bit for bit, cells, region ids; and
   vtkMeshQuality's per-cell values of every metric we export agree with our cell arrays and
   with the statistics of `hexcut quality --json` to 1e-9.
2. VTK's own writers (legacy ASCII/BINARY, XML ascii/binary/appended, UInt32/UInt64 headers)
   write the same mesh; `hexcut quality --json` reads each and reports the same figures.
   Compressed and base64-appended files are refused with a message.
3. A cut with four regions meeting along a curve: VTK's outer surface of the whole mesh is
   the block's, closed and manifold (the regions share their faces up to the curve).

Usage: vtk_interop.py HEXCUT MODELS_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

HEXCUT, MODELS = sys.argv[1], sys.argv[2]
WORK = tempfile.mkdtemp(prefix="hexcut_interop_")
failures = []

# Our metric keys and the vtkMeshQuality hex measure of each. Edge ratio is checked against
# its definition instead (see edge_ratio_check).
MEASURES = {
    "scaled_jacobian": "SetHexQualityMeasureToScaledJacobian",
    "shape": "SetHexQualityMeasureToShape",
    "jacobian": "SetHexQualityMeasureToJacobian",
    "condition": "SetHexQualityMeasureToCondition",
    "skew": "SetHexQualityMeasureToSkew",
    "volume": "SetHexQualityMeasureToVolume",
}


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def work(name):
    return os.path.join(WORK, name)


def hexcut(*args, code=0):
    p = subprocess.run([HEXCUT, *args], capture_output=True, text=True, timeout=300)
    check(p.returncode == code, f"hexcut {' '.join(args)}: exit {p.returncode}: {p.stderr}")
    return p


def distorted_grid(nx=6, ny=5, nz=4, seed=3):
    """Nodes of a grid over [0,1.2]x[0,1]x[0,0.8], each moved by up to 0.2 cell in each axis."""
    rng = np.random.default_rng(seed)
    h = np.array([1.2 / nx, 1.0 / ny, 0.8 / nz])
    k, j, i = np.meshgrid(np.arange(nz + 1), np.arange(ny + 1), np.arange(nx + 1), indexing="ij")
    points = np.stack([i, j, k], axis=-1).reshape(-1, 3) * h
    points += rng.uniform(-0.2, 0.2, points.shape) * h
    node = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    cells = [[node(i + di, j + dj, k + dk) for (di, dj, dk) in
              ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))]
             for k in range(nz) for j in range(ny) for i in range(nx)]
    region = [(c * 7) % 3 for c in range(len(cells))]
    return points, np.array(cells, dtype=np.int64), np.array(region, dtype=np.int32)


def write_ascii_vtk(path, points, cells, region):
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\ndistorted grid\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write(f"POINTS {len(points)} double\n")
        f.writelines(" ".join(repr(float(c)) for c in p) + "\n" for p in points)
        f.write(f"CELLS {len(cells)} {9 * len(cells)}\n")
        f.writelines("8 " + " ".join(map(str, c)) + "\n" for c in cells)
        f.write(f"CELL_TYPES {len(cells)}\n" + "12\n" * len(cells))
        f.write(f"CELL_DATA {len(cells)}\nSCALARS region int 1\nLOOKUP_TABLE default\n")
        f.write("\n".join(map(str, region)) + "\n")


def read_with_vtk(path):
    reader = vtk.vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    errors = []
    reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    reader.SetFileName(path)
    if not path.endswith(".vtu"):
        reader.ReadAllScalarsOn()
    reader.Update()
    check(not errors, f"VTK reported errors reading {path}")
    return reader.GetOutput()


def vtk_quality(grid, measure):
    q = vtk.vtkMeshQuality()
    q.SetInputData(grid)
    getattr(q, measure)()
    q.Update()
    out = q.GetOutput()
    per_cell = vtk_to_numpy(out.GetCellData().GetArray("Quality"))
    # Field data "Mesh Hexahedron Quality": min, average, max, unbiased variance, count.
    summary = vtk_to_numpy(out.GetFieldData().GetArray("Mesh Hexahedron Quality")).ravel()
    return per_cell, summary


HEX_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6),
             (3, 7)]


def edge_ratio_check(name, grid, points, cells, ours):
    """Verdict's hex_edge_ratio (and so vtkMeshQuality's) takes the longest of edges 0-5 only,
    over the shortest of all 12 (its maximum is recomputed over the first three pairs after
    the loop). We report the documented longest / shortest of all 12: check that definition,
    and that VTK's differs from it exactly by that slip, so the difference stays explained."""
    lengths = np.linalg.norm(points[cells[:, [a for a, _ in HEX_EDGES]]] -
                             points[cells[:, [b for _, b in HEX_EDGES]]], axis=2)
    want = lengths.max(axis=1) / lengths.min(axis=1)
    worst = np.max(np.abs(ours - want) / want)
    check(worst <= 1e-12, f"{name}: edge_ratio differs from longest/shortest edge by {worst:.3g}")
    theirs, _ = vtk_quality(grid, "SetHexQualityMeasureToEdgeRatio")
    verdict = lengths[:, :6].max(axis=1) / lengths.min(axis=1)
    check(np.max(np.abs(theirs - verdict) / verdict) <= 1e-12,
          f"{name}: vtkMeshQuality's edge ratio is no longer Verdict's first-6-edges maximum")
    check(np.any(np.abs(theirs - want) > 1e-3), f"{name}: the test mesh does not show the slip")


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(b))


def check_our_file(path, points, cells, region, stats):
    grid = read_with_vtk(path)
    name = os.path.basename(path)
    check(grid.GetNumberOfPoints() == len(points), f"{name}: {grid.GetNumberOfPoints()} points")
    check(grid.GetNumberOfCells() == len(cells), f"{name}: {grid.GetNumberOfCells()} cells")
    got = vtk_to_numpy(grid.GetPoints().GetData())
    check(got.dtype == np.float64 and np.array_equal(got.view(np.uint64), points.view(np.uint64)),
          f"{name}: positions are not bit for bit those written")
    types = {grid.GetCellType(c) for c in range(grid.GetNumberOfCells())}
    check(types == {12}, f"{name}: cell types {types}")
    ids = np.array([[grid.GetCell(c).GetPointId(k) for k in range(8)]
                    for c in range(grid.GetNumberOfCells())])
    check(np.array_equal(ids, cells), f"{name}: connectivity differs")
    cd = grid.GetCellData()
    reg = cd.GetArray("region")
    check(reg is not None and reg.GetDataType() == vtk.VTK_INT, f"{name}: region is not Int32")
    check(reg is not None and np.array_equal(vtk_to_numpy(reg), region), f"{name}: region ids")
    for key, measure in MEASURES.items():
        ours = cd.GetArray(key)
        check(ours is not None and ours.GetDataType() == vtk.VTK_DOUBLE, f"{name}: no Float64 {key}")
        if ours is None:
            continue
        ours = vtk_to_numpy(ours)
        theirs, summary = vtk_quality(grid, measure)
        worst = np.max(np.abs(ours - theirs) / np.maximum(1.0, np.abs(theirs)))
        check(worst <= 1e-9, f"{name}: {key} differs from vtkMeshQuality by {worst:.3g}")
        s = stats[key]
        for what, ours_v, vtk_v in [("min", s["min"], summary[0]), ("average", s["average"], summary[1]),
                                    ("max", s["max"], summary[2]),
                                    ("std_dev", s["std_dev"], np.sqrt(summary[3]))]:
            check(close(ours_v, vtk_v), f"{name}: {key} {what} {ours_v!r} vs VTK {vtk_v!r}")
        check(s["count"] == summary[4], f"{name}: {key} count")
    edge_ratio_check(name, grid, points, cells, vtk_to_numpy(cd.GetArray("edge_ratio")))
    return grid


def same_quality(a, b, exact):
    """Equal figures (bit for bit when `exact`, else to 1e-9) of two quality JSON objects."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same_quality(a[k], b[k], exact) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(same_quality(x, y, exact) for x, y in zip(a, b))
    if isinstance(a, float) and not exact:
        return close(a, b)
    return a == b


def vtk_writes(grid):
    """The mesh as written by VTK's own writers, in every mode hexcut reads."""
    files = {}
    for mode in ("ascii", "binary"):
        w = vtk.vtkUnstructuredGridWriter()
        w.SetInputData(grid)
        path = work(f"vtk_legacy_{mode}.vtk")
        w.SetFileName(path)
        w.SetFileTypeToASCII() if mode == "ascii" else w.SetFileTypeToBinary()
        w.Write()
        files[path] = 0
    variants = [("ascii", 64, False, "none"), ("binary", 64, False, "none"),
                ("binary", 32, False, "none"), ("appended", 64, False, "none"),
                ("appended", 32, False, "none"), ("appended", 64, True, "none"),
                ("binary", 64, False, "zlib")]
    for mode, header, encode, compressor in variants:
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetInputData(grid)
        path = work(f"vtk_xml_{mode}_{header}_{'b64' if encode else 'raw'}_{compressor}.vtu")
        w.SetFileName(path)
        {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary,
         "appended": w.SetDataModeToAppended}[mode]()
        w.SetHeaderTypeToUInt64() if header == 64 else w.SetHeaderTypeToUInt32()
        w.SetEncodeAppendedData(encode)
        w.SetCompressorTypeToZLib() if compressor == "zlib" else w.SetCompressorTypeToNone()
        w.Write()
        files[path] = 1 if (compressor != "none" or (mode == "appended" and encode)) else 0
    return files


try:
    points, cells, region = distorted_grid()
    write_ascii_vtk(work("distorted.vtk"), points, cells, region)
    ref = json.loads(hexcut("quality", work("distorted.vtk"), "--json").stdout)
    check(ref["valid"] and ref["hexes"] == len(cells), "distorted grid: not a valid mesh")
    sj_min = ref["quality"]["metrics"]["scaled_jacobian"]["min"]
    check(0 < sj_min < 0.99, f"distorted grid: scaled Jacobian min {sj_min} (not distorted or invalid)")
    stats = ref["quality"]["metrics"]
    for ext in ("vtk", "vtu"):
        ours = work(f"ours.{ext}")
        hexcut("convert", work("distorted.vtk"), "-o", ours)
        grid = check_our_file(ours, points, cells, region, stats)
        ours_stats = json.loads(hexcut("quality", ours, "--json").stdout)["quality"]
        check(ours_stats == ref["quality"], f"ours.{ext}: quality differs from the ASCII input's")

    # hexcut grid's own output, as VTK reads it.
    hexcut("grid", "--box", "-1,-2,-3,1,2,3", "--cells", "3,4,5", "-o", work("grid.vtu"))
    g = read_with_vtk(work("grid.vtu"))
    check(g.GetNumberOfCells() == 60 and g.GetNumberOfPoints() == 120, "grid.vtu: counts")
    check(np.allclose(g.GetBounds(), (-1, 1, -2, 2, -3, 3)), f"grid.vtu: bounds {g.GetBounds()}")

    # A sheet through a solid, both sides kept (four regions meeting along their curve), as
    # VTK sees it: the outer surface of the whole mesh (vtkGeometryFilter) is the block's
    # alone, area 6, with no open or non-manifold edge (vtkFeatureEdges). Regions that met at
    # the curve without sharing their faces there added those faces, and non-manifold edges.
    hexcut("cut", os.path.join(MODELS, "wavy_sheet.glb"), os.path.join(MODELS, "cylinder.glb"),
           "--box", "-0.5,-0.5,-0.5,0.5,0.5,0.5", "--cells", "16", "--keep", "all",
           "-o", work("crossing.vtu"))
    surface = vtk.vtkGeometryFilter()
    surface.SetInputData(read_with_vtk(work("crossing.vtu")))
    edges = vtk.vtkFeatureEdges()
    edges.SetInputConnection(surface.GetOutputPort())
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.Update()
    check(edges.GetOutput().GetNumberOfCells() == 0,
          f"crossing.vtu: {edges.GetOutput().GetNumberOfCells()} open or non-manifold edges on "
          "the mesh's outer surface")
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(surface.GetOutputPort())
    area = vtk.vtkMassProperties()
    area.SetInputConnection(triangles.GetOutputPort())
    area.Update()
    check(close(area.GetSurfaceArea(), 6.0), f"crossing.vtu: outer surface area {area.GetSurfaceArea()}")

    # VTK's writers, read by hexcut.
    for path, code in vtk_writes(grid).items():
        p = hexcut("quality", path, "--json", code=code)
        name = os.path.basename(path)
        if code:
            check(name in p.stderr and ("compressed" in p.stderr or "base64" in p.stderr),
                  f"{name}: refusal without a clear message: {p.stderr!r}")
            continue
        doc = json.loads(p.stdout)
        check(doc["hexes"] == len(cells) and doc["nodes"] == len(points), f"{name}: counts")
        check(doc["region_hexes"] == ref["region_hexes"], f"{name}: regions {doc['region_hexes']}")
        # VTK's ASCII writers round coordinates; its binary ones keep them exactly.
        check(same_quality(doc["quality"]["metrics"], ref["quality"]["metrics"], "ascii" not in name),
              f"{name}: quality differs from the original's")
finally:
    shutil.rmtree(WORK)

print(f"vtk interop: {len(failures)} failures")
sys.exit(1 if failures else 0)
