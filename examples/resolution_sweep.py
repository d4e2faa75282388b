#!/usr/bin/env python3
"""Cuts each shared model at every resolution in a range and prints, per model and --keep,
how many results are INVALID (and at which resolutions) and the spread of the min scaled
Jacobian: worst (and where), median, best. The tables of the README give three
resolutions; the minimum moves from one to the next, and this shows by how much.

Usage: python3 examples/resolution_sweep.py [--cells LO-HI] [--box paper|default]
           [--models NAME,...] [--keeps outside,inside,all]
Needs the native build (HEXCUT_BUILD_DIR, default build) and the shared models beside the
project (../shared/models). --box paper is the block [-0.5, 0.5]^3 of the paper's examples;
default is the CLI's (the cutters' bounding box with a margin of 2 cells), where the open
wavy sheet is left out (its rim lies inside that box, which the CLI refuses).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = os.path.join(os.path.dirname(ROOT), 'shared', 'models')
CLOSED = ['cylinder', 'two_cylinders', 'torus', 'sphere']


def hexcut_binary():
    return os.path.join(ROOT, os.environ.get('HEXCUT_BUILD_DIR', 'build'), 'examples', 'cli',
                        'hexcut')


def cut(hexcut, files, keep, cells, box, out):
    """(valid, min scaled Jacobian) of one cut of the cutter files."""
    args = [hexcut, 'cut', *files, '--cells', str(cells), '--keep', keep, '-o', out, '--json']
    if box == 'paper':
        args += ['--box', '-0.5,-0.5,-0.5,0.5,0.5,0.5']
    run = subprocess.run(args, capture_output=True, text=True)
    # Exit 3 is an invalid mesh, still reported; anything else is a failure.
    if run.returncode not in (0, 3):
        sys.exit(f'{" ".join(args)}: exit {run.returncode}: {run.stderr.strip()}')
    report = json.loads(run.stdout)
    return report['valid'], report['quality']['metrics']['scaled_jacobian']['min']


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--cells', default='16-48')
    parser.add_argument('--box', choices=['paper', 'default'], default='paper')
    parser.add_argument('--models', default=','.join(CLOSED + ['wavy_sheet']))
    parser.add_argument('--keeps', default='outside,inside,all')
    a = parser.parse_args()
    lo, hi = (int(x) for x in a.cells.split('-'))
    hexcut = hexcut_binary()
    print('| model | keep | cuts | invalid | min SJ worst (cells) | median | best |')
    print('|---|---|---|---|---|---|---|')
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, 'mesh.vtu')
        for model in a.models.split(','):
            # An open sheet splits the block: only --keep all keeps both of its sides; in the
            # default box its rim is inside the box.
            if model not in CLOSED and a.box == 'default':
                continue
            for keep in a.keeps.split(','):
                if model not in CLOSED and keep != 'all':
                    continue
                invalid, minima = [], []
                for cells in range(lo, hi + 1):
                    valid, sj = cut(hexcut, [os.path.join(MODELS, model + '.glb')], keep, cells,
                                    a.box, out)
                    minima.append((sj, cells))
                    if not valid:
                        invalid.append(cells)
                worst = min(minima)
                print(f'| {model} | {keep} | {len(minima)} | {len(invalid)}'
                      f'{" (" + ", ".join(map(str, invalid)) + ")" if invalid else ""} | '
                      f'{worst[0]:.3f} ({worst[1]}) | '
                      f'{statistics.median(m for m, _ in minima):.3f} | '
                      f'{max(minima)[0]:.3f} |', flush=True)


if __name__ == '__main__':
    main()
