#!/usr/bin/python3
"""Measures a `hexcut cut --keep inside` result against the closed model it was cut from.

usage: measure.py MODEL.glb MESH.vtu REPORT.json [--row NAME]

Prints one JSON object (or, with --row, one row of the README's table): hexes, validity, min/avg scaled Jacobian and shape, time (from the
report of `hexcut cut --json`); the model's enclosed volume (divergence theorem over its
triangles) and the mesh volume (exact trilinear, from the report) with the relative error;
the two-sided Hausdorff distance between the mesh boundary and the model, absolute and in
% of the model's bounding-box diagonal, and where the worst point lies.

The Hausdorff distance is estimated by sampling: every vertex of both surfaces plus
SAMPLES area-weighted random points on each (fixed seed), each measured to the exact closest
point of the other surface (VTK's vtkImplicitPolyDataDistance). The mesh boundary quads are
split into two triangles each (their bilinear bulge is far below the distances measured).
"""

import json
import struct
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

SAMPLES = 200000


def read_glb_triangles(path):
    """Triangles (n, 3, 3) of the single indexed primitive written by make_models.py."""
    data = open(path, "rb").read()
    json_len = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_len])
    binary = data[20 + json_len + 8:]
    views, accessors = doc["bufferViews"], doc["accessors"]
    primitive = doc["meshes"][0]["primitives"][0]

    def array(accessor, dtype, width):
        a = accessors[accessor]
        view = views[a["bufferView"]]
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        return np.frombuffer(binary, dtype, a["count"] * width, start).reshape(-1, width)

    vertices = array(primitive["attributes"]["POSITION"], "<f4", 3).astype(np.float64)
    indices = array(primitive["indices"], "<u4", 1).reshape(-1, 3)
    return vertices[indices]


def enclosed_volume(triangles):
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def mesh_boundary_triangles(vtu_path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu_path)
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(reader.GetOutputPort())
    tris = vtk.vtkTriangleFilter()
    tris.SetInputConnection(surface.GetOutputPort())
    tris.Update()
    poly = tris.GetOutput()
    points = numpy_support.vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    cells = numpy_support.vtk_to_numpy(poly.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    return points[cells]


def to_polydata(triangles):
    points = vtk.vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(triangles.reshape(-1, 3), deep=True))
    ids = np.hstack([np.full((len(triangles), 1), 3), np.arange(3 * len(triangles)).reshape(-1, 3)])
    cells = vtk.vtkCellArray()
    cells.SetCells(len(triangles), numpy_support.numpy_to_vtkIdTypeArray(ids.ravel(), deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(cells)
    return poly


def sample_points(triangles, rng):
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    pick = rng.choice(len(triangles), SAMPLES, p=area / area.sum())
    u, v = rng.random(SAMPLES), rng.random(SAMPLES)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    random = a[pick] + u[:, None] * (b[pick] - a[pick]) + v[:, None] * (c[pick] - a[pick])
    return np.vstack([triangles.reshape(-1, 3), random])


def one_sided(from_triangles, to_triangles, rng):
    """Largest distance from sample points of one surface to the other, and where."""
    distance = vtk.vtkImplicitPolyDataDistance()
    distance.SetInput(to_polydata(to_triangles))
    points = sample_points(from_triangles, rng)
    d = np.array([abs(distance.EvaluateFunction(p)) for p in points])
    worst = int(np.argmax(d))
    return float(d[worst]), points[worst].tolist()


def main():
    model_path, vtu_path, report_path = sys.argv[1:4]
    report = json.load(open(report_path))
    model = read_glb_triangles(model_path)
    boundary = mesh_boundary_triangles(vtu_path)
    rng = np.random.default_rng(8)
    to_model, at_mesh = one_sided(boundary, model, rng)
    to_mesh, at_model = one_sided(model, boundary, rng)
    lo, hi = model.reshape(-1, 3).min(axis=0), model.reshape(-1, 3).max(axis=0)
    diagonal = float(np.linalg.norm(hi - lo))
    model_volume = enclosed_volume(model)
    mesh_volume = sum(report["region_volumes"].values())
    metrics = report["quality"]["metrics"]
    result = {
        "cells": report["options"]["cells"],
        "hexes": report["check"]["hexes"],
        "valid": report["valid"],
        "sj_min": metrics["scaled_jacobian"]["min"],
        "sj_avg": metrics["scaled_jacobian"]["average"],
        "shape_min": metrics["shape"]["min"],
        "shape_avg": metrics["shape"]["average"],
        "seconds": report["total_seconds"],
        "model_volume": model_volume,
        "mesh_volume": mesh_volume,
        "volume_error_pct": 100.0 * (mesh_volume - model_volume) / model_volume,
        "hausdorff": max(to_model, to_mesh),
        "hausdorff_pct_diagonal": 100.0 * max(to_model, to_mesh) / diagonal,
        "mesh_to_model": to_model,
        "mesh_to_model_at": at_mesh,
        "model_to_mesh": to_mesh,
        "model_to_mesh_at": at_model,
        "diagonal": diagonal,
        "cell_size": report["grid"]["cell_size"],
    }
    if "--row" in sys.argv:
        print(table_row(sys.argv[sys.argv.index("--row") + 1], result))
    else:
        print(json.dumps(result))


def table_row(name, r):
    cells = [name, r["cells"], r["hexes"], "yes" if r["valid"] else "**no**",
             f"{r['sj_min']:.3f}", f"{r['sj_avg']:.3f}", f"{r['shape_min']:.3f}",
             f"{r['shape_avg']:.3f}", f"{r['volume_error_pct']:+.2f}",
             f"{r['hausdorff_pct_diagonal']:.2f}", f"{r['seconds']:.2f}"]
    return "| " + " | ".join(str(c) for c in cells) + " |"


if __name__ == "__main__":
    main()
