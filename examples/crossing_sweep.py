#!/usr/bin/env python3
"""The README's sweep of crossing cutters: cutters that cross each other in the paper's block
(four regions meet along their curve), each cut at several resolutions; one Markdown row per
set of cutters and --keep: valid results, median min scaled Jacobian, total time.

The cutters: coarse rippled sheets of 8 x 8 quads over [-0.8, 0.8]^2 about z = 0.03 and
x = -0.02 (and y = 0.07 for the third), two tilted planes, and the shared wavy sheet through
the shared solids. The sheets and planes are written to a temporary folder as binary STL.

Usage: python3 examples/crossing_sweep.py [--cells 16,20,24,28,33]
Needs the native build (HEXCUT_BUILD_DIR, default build) and ../shared/models.
"""
import argparse
import math
import os
import statistics
import struct
import tempfile
import time

from resolution_sweep import MODELS, cut, hexcut_binary


def write_sheet(path, position, quads=8, half=0.8):
    """A sheet position(u, v) over [-half, half]^2, two triangles per quad, its normal along
    d/du x d/dv."""
    grid = [[position(-half + 2 * half * i / quads, -half + 2 * half * j / quads)
             for i in range(quads + 1)] for j in range(quads + 1)]
    triangles = []
    for i in range(quads):
        for j in range(quads):
            a, b, c, d = grid[j][i], grid[j][i + 1], grid[j + 1][i + 1], grid[j + 1][i]
            triangles += [(a, b, c), (a, c, d)]
    with open(path, 'wb') as out:
        out.write(b'\0' * 80 + struct.pack('<I', len(triangles)))
        for triangle in triangles:
            out.write(struct.pack('<3f', 0, 0, 0))
            for point in triangle:
                out.write(struct.pack('<3f', *point))
            out.write(b'\0\0')


def ripple(v):
    return 0.05 * math.sin(3 * v)


SHEETS = {
    'sheet_z': lambda u, v: (u, v, 0.03 + 0.1 * u + ripple(v)),
    'sheet_x': lambda u, v: (-0.02 + 0.15 * u + ripple(v), u, v),
    'sheet_y': lambda u, v: (u, 0.07 - 0.2 * u + ripple(v), v),
    'plane_z': lambda u, v: (u, v, 0.03 + 0.1 * u + 0.07 * v),
    'plane_x': lambda u, v: (-0.02 + 0.15 * u + 0.05 * v, u, v),
}

# (name, keep, cutters: sheets above or shared models)
CASES = [
    ('two rippled sheets', 'all', ['sheet_z', 'sheet_x']),
    ('two rippled sheets', 'inside', ['sheet_z', 'sheet_x']),
    ('two rippled sheets', 'outside', ['sheet_z', 'sheet_x']),
    ('three rippled sheets', 'all', ['sheet_z', 'sheet_x', 'sheet_y']),
    ('two tilted planes', 'all', ['plane_z', 'plane_x']),
    ('wavy sheet and sphere', 'all', ['wavy_sheet.glb', 'sphere.glb']),
    ('wavy sheet and sphere', 'inside', ['wavy_sheet.glb', 'sphere.glb']),
    ('wavy sheet and sphere', 'outside', ['wavy_sheet.glb', 'sphere.glb']),
    ('wavy sheet and cylinder', 'all', ['wavy_sheet.glb', 'cylinder.glb']),
    ('wavy sheet and two cylinders', 'all', ['wavy_sheet.glb', 'two_cylinders.glb']),
    ('wavy sheet and torus', 'all', ['wavy_sheet.glb', 'torus.glb']),
    ('wavy sheet and torus', 'outside', ['wavy_sheet.glb', 'torus.glb']),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--cells', default='16,20,24,28,33')
    resolutions = [int(c) for c in parser.parse_args().cells.split(',')]
    hexcut = hexcut_binary()
    print('| cutters | keep | valid | median min SJ | time (s) |')
    print('|---|---|---|---|---|')
    with tempfile.TemporaryDirectory() as tmp:
        for name, position in SHEETS.items():
            write_sheet(os.path.join(tmp, name + '.stl'), position)
        out = os.path.join(tmp, 'mesh.vtu')
        for name, keep, cutters in CASES:
            files = [os.path.join(MODELS, c) if c.endswith('.glb') else
                     os.path.join(tmp, c + '.stl') for c in cutters]
            valid, minima, start = 0, [], time.monotonic()
            for cells in resolutions:
                ok, sj = cut(hexcut, files, keep, cells, 'paper', out)
                valid += ok
                minima.append(sj)
            print(f'| {name} | {keep} | {valid} of {len(resolutions)} | '
                  f'{statistics.median(minima):.3f} | {time.monotonic() - start:.0f} |',
                  flush=True)


if __name__ == '__main__':
    main()
