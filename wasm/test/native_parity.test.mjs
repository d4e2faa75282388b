// The wasm module gives what the native CLI gives: VTK bytes of the grid, quality and check
// reports of a perturbed mesh read back by the native tool.
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';

import { assertSameDoubles, loadHexcut, runNative, withTempDir } from './helpers.mjs';

const hexcut = await loadHexcut();


// The cell array `name` (SCALARS name double 1) of a legacy binary .vtk: big-endian doubles.
function legacyCellArray(bytes, name, count) {
  const buffer = Buffer.from(bytes);
  const header = `SCALARS ${name} double 1\nLOOKUP_TABLE default\n`;
  const at = buffer.indexOf(header, 0, 'latin1');
  assert.ok(at >= 0, `no cell array ${name}`);
  const view = new DataView(buffer.buffer, buffer.byteOffset + at + header.length, 8 * count);
  return Float64Array.from({ length: count }, (_, i) => view.getFloat64(8 * i, false));
}

function nativeGrid(dir, box, cells, file) {
  const out = join(dir, file);
  const r = runNative(['grid', '--box', box.join(','), '--cells', cells.join(','), '-o', out]);
  assert.equal(r.status, 0, r.stderr);
  return new Uint8Array(readFileSync(out));
}

// The grid and its file: toVTK with the native quality arrays must give the native bytes
// exactly (header, points, cells, region, layout), and its quality arrays are the native ones.
test('toVTK of the grid equals `hexcut grid -o` byte for byte (.vtk and .vtu)', () => {
  withTempDir((dir) => {
    for (const [box, cells] of [[[-0.5, -0.5, -0.5, 0.5, 0.5, 0.5], [6]], [[0, -1, 2, 3.5, 0.25, 2.7], [7, 3, 2]]]) {
      const mesh = hexcut.grid({ box, cells: cells.length === 1 ? cells[0] : cells });
      const nHex = mesh.hexVerts.length / 8;
      const legacy = nativeGrid(dir, box, cells, 'grid.vtk');
      const { perHex } = hexcut.quality(mesh);
      const fields = {};
      for (const m of hexcut.metrics) {
        fields[m.key] = legacyCellArray(legacy, m.key, nHex);
        assertSameDoubles(perHex[m.field], fields[m.key], `${cells} ${m.key}`);
      }
      for (const format of ['vtk', 'vtu']) {
        const native = format === 'vtk' ? legacy : nativeGrid(dir, box, cells, 'grid.vtu');
        const bytes = hexcut.toVTK(mesh, format, { fields });
        assert.equal(bytes.length, native.length, `${format} ${cells}: size`);
        assert.ok(Buffer.from(bytes).equals(Buffer.from(native)), `${format} ${cells}: bytes differ`);
      }
    }
  });
});

// A grid with every interior node moved by a deterministic pseudo-random offset, and one hex
// turned inside out, so that every metric and some check findings have something to say.
function perturbedMesh() {
  const mesh = hexcut.grid({ box: [0, 0, 0, 1, 1, 1], cells: 6 });
  let seed = 12345;
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5);
  const h = 1 / 6;
  for (let i = 0; i < mesh.positions.length; i++) {
    const x = mesh.positions[i];
    if (x > 0 && x < 1) mesh.positions[i] = x + 0.3 * h * random();
  }
  const hex = mesh.hexVerts.slice(0, 8);
  mesh.hexVerts.set([...hex.slice(4), ...hex.slice(0, 4)], 0);
  return mesh;
}

test('quality and check of a perturbed mesh equal `hexcut quality --json` of its file', () => {
  const mesh = perturbedMesh();
  withTempDir((dir) => {
    const file = join(dir, 'perturbed.vtu');
    writeFileSync(file, hexcut.toVTK(mesh, 'vtu'));
    const r = runNative(['quality', '--json', file]);
    assert.equal(r.status, 3, 'the inside-out hex makes the mesh invalid'); // exit code 3
    const native = JSON.parse(r.stdout.toString());
    const { stats } = hexcut.quality(mesh);
    assert.deepEqual(stats, native.quality, 'quality');
    const check = hexcut.check(mesh);
    assert.deepEqual(check, native.check);
    assert.equal(check.valid, false);
    assert.equal(check.inverted_hexes, 1);
  });
});
