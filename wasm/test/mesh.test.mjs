// The mesh functions of the JS API: grid, quality, check, boundaryQuads, toVTK(Chunks), and how errors
// and memory exhaustion come back.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { HexcutError, loadHexcut } from './helpers.mjs';

const hexcut = await loadHexcut();
const UNIT = [-0.5, -0.5, -0.5, 0.5, 0.5, 0.5];

// One hex from its 8 corners.
function hexMesh(corners) {
  return { positions: Float64Array.from(corners.flat()), hexVerts: Int32Array.from([0, 1, 2, 3, 4, 5, 6, 7]) };
}

test('grid: counts, exact end nodes, JS-owned typed arrays', () => {
  const g = hexcut.grid({ box: [0, 0, 0, 2, 1, 0.5], cells: 8 });
  assert.ok(g.positions instanceof Float64Array);
  assert.ok(g.hexVerts instanceof Int32Array && g.hexRegion instanceof Int32Array);
  assert.equal(g.hexVerts.length / 8, 8 * 4 * 2);
  assert.equal(g.positions.length / 3, 9 * 5 * 3);
  assert.deepEqual(Array.from(g.positions.slice(-3)), [2, 1, 0.5]);
  assert.ok(g.hexRegion.every((r) => r === 0));
  // Hex 0 is the corner cell in VTK order: its node 6 is the cell's far corner.
  const n6 = g.hexVerts[6];
  assert.deepEqual(Array.from(g.positions.slice(3 * n6, 3 * n6 + 3)), [0.25, 0.25, 0.25]);
  assert.deepEqual(Array.from(hexcut.grid({ box: UNIT, cells: [3, 1, 2] }).hexVerts.slice(0, 8)),
    [0, 1, 5, 4, 8, 9, 13, 12]);
});

test('grid: results survive the growth of wasm memory', () => {
  const small = hexcut.grid({ box: UNIT, cells: 2 });
  const before = Array.from(small.positions);
  const big = hexcut.grid({ box: UNIT, cells: 120 }); // ~14 MB of hex ids: memory grows
  assert.equal(big.hexVerts.length / 8, 120 ** 3);
  assert.deepEqual(Array.from(small.positions), before);
});

test('errors come back as HexcutError with the core message', () => {
  assert.throws(() => hexcut.grid({ box: [0, 0, 0, 1, 1, 0], cells: 4 }), (e) => e instanceof HexcutError &&
    e.message === 'box: the maximum must exceed the minimum on every axis (axis z has zero or negative extent)');
  assert.throws(() => hexcut.grid({ box: UNIT, cells: 0 }), { name: 'HexcutError', message: 'cells: must be at least 1 (got 0)' });
  assert.throws(() => hexcut.grid({ box: UNIT, cells: [600, 600, 600] }), { name: 'HexcutError', message: /exceed the limit/ });
  assert.throws(() => hexcut.grid({ box: [1, 2, 3], cells: 4 }), { name: 'HexcutError', message: /six numbers/ });
});

test('memory beyond 4 GB is a HexcutError and the module keeps working', () => {
  // 520^3 cells: the node positions alone need 3.4 GB (malloc fails: std::bad_alloc); 584^3:
  // more doubles than a 32-bit size_t can count (std::length_error).
  for (const cells of [520, 584]) {
    assert.throws(() => hexcut.grid({ box: UNIT, cells }), { name: 'HexcutError', message: /^out of memory: .* 4 GB/ });
  }
  assert.equal(hexcut.grid({ box: UNIT, cells: 3 }).hexVerts.length, 8 * 27);
});

test('quality: the unit grid is perfect, the Verdict reference hex matches Verdict 1.4.5', () => {
  const q = hexcut.quality(hexcut.grid({ box: UNIT, cells: 4 }));
  assert.deepEqual(hexcut.metrics.map((m) => m.field).sort(), Object.keys(q.perHex).sort());
  assert.ok(q.perHex.scaledJacobian.every((v) => v === 1));
  assert.ok(q.perHex.shape.every((v) => Math.abs(v - 1) < 1e-15));
  assert.equal(q.stats.hexes, 64);
  assert.equal(q.stats.metrics.scaled_jacobian.min, 1);
  assert.equal(q.stats.metrics.scaled_jacobian.outside_acceptable, 0);
  assert.deepEqual(q.stats.histograms.scaled_jacobian.counts.at(-1), 64);

  const ref = hexcut.quality(hexMesh([[-0.2, -0.7, -0.3], [-0.7, 0.4, -0.6], [-0.5, 0.5, 0.3], [-0.3, -0.5, 0.5],
    [0.5, -0.8, -0.2], [0.4, 0.4, -0.6], [0.2, 0.5, 0.2], [0.5, -0.3, 0.8]])).perHex;
  assert.ok(Math.abs(ref.scaledJacobian[0] - 0.77784951012) < 1e-10);
  assert.ok(Math.abs(ref.shape[0] - 0.78978528102) < 1e-10);
  assert.ok(Math.abs(ref.skew[0] - 0.24588970374) < 1e-10);
  assert.ok(Math.abs(ref.condition[0] - 1.2730598257) < 1e-9);
});

test('check: a grid is valid, an inside-out hex is not', () => {
  const ok = hexcut.check(hexcut.grid({ box: UNIT, cells: 3 }));
  assert.equal(ok.valid, true);
  assert.equal(ok.hexes, 27);
  assert.equal(ok.boundary_quads, 6 * 9);
  assert.deepEqual(ok.findings, []);
  const cube = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]];
  const bad = hexcut.check(hexMesh([...cube.slice(4), ...cube.slice(0, 4)]));
  assert.equal(bad.valid, false);
  assert.equal(bad.inverted_hexes, 1);
  assert.ok(bad.findings.some((f) => f.severity === 'error' && f.message.length > 0));
});

test('boundaryQuads: 6n^2 outward quads; perRegion adds the interface on both sides', () => {
  const g = hexcut.grid({ box: UNIT, cells: 3 });
  const { quads, hexOfQuad } = hexcut.boundaryQuads(g);
  assert.ok(quads instanceof Int32Array && hexOfQuad instanceof Int32Array);
  assert.equal(hexOfQuad.length, 54);
  assert.equal(quads.length, 4 * 54);
  // Every boundary quad lies in one face plane of the box, on a face of its own hex.
  for (let q = 0; q < hexOfQuad.length; q++) {
    const nodes = Array.from(quads.slice(4 * q, 4 * q + 4));
    const own = new Set(g.hexVerts.slice(8 * hexOfQuad[q], 8 * hexOfQuad[q] + 8));
    assert.ok(nodes.every((n) => own.has(n)));
    const onPlane = [0, 1, 2].some((a) => nodes.every((n) => Math.abs(g.positions[3 * n + a]) === 0.5) &&
      new Set(nodes.map((n) => g.positions[3 * n + a])).size === 1);
    assert.ok(onPlane, `quad ${q} is not on a face of the box`);
  }
  const two = { ...hexcut.grid({ box: [0, 0, 0, 2, 1, 1], cells: [2, 1, 1] }), hexRegion: Int32Array.from([0, 1]) };
  assert.equal(hexcut.boundaryQuads(two).hexOfQuad.length, 10);
  assert.equal(hexcut.boundaryQuads(two, { perRegion: true }).hexOfQuad.length, 12);
});

test('toVTK: legacy and XML bytes; bad input is a HexcutError', () => {
  const g = hexcut.grid({ box: UNIT, cells: 2 });
  const text = (bytes, n) => new TextDecoder('latin1').decode(bytes.slice(0, n));
  const vtk = hexcut.toVTK(g, 'vtk');
  assert.ok(vtk instanceof Uint8Array);
  assert.match(text(vtk, 200), /^# vtk DataFile Version 4\.2\n[^\n]*\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 27 double\n/);
  const sj = hexcut.quality(g).perHex.scaledJacobian;
  const vtu = text(hexcut.toVTK(g, 'vtu', { fields: { scaled_jacobian: sj } }), 2000);
  assert.match(vtu, /NumberOfPoints="27" NumberOfCells="8"/);
  assert.match(vtu, /Name="region"/);
  assert.match(vtu, /type="Float64" Name="scaled_jacobian"/);
  assert.throws(() => hexcut.toVTK(g, 'obj'), { name: 'HexcutError', message: /format 'obj'/ });
  assert.throws(() => hexcut.toVTK({ positions: g.positions, hexVerts: Int32Array.from([0, 1, 2, 3, 4, 5, 6, 99]) }, 'vtk'),
    { name: 'HexcutError', message: 'mesh: hex 0 refers to node 99 of 27' });
});

test('toVTKChunks: the file of toVTK in chunks of 4 MiB, the last one shorter', () => {
  const g = hexcut.grid({ box: UNIT, cells: 48 });
  const fields = { scaled_jacobian: hexcut.quality(g).perHex.scaledJacobian };
  for (const format of ['vtk', 'vtu']) {
    const chunks = hexcut.toVTKChunks(g, format, { fields });
    const whole = hexcut.toVTK(g, format, { fields });
    assert.ok(chunks.length >= 2, `${format}: ${chunks.length} chunk(s) of ${whole.length} bytes`);
    chunks.slice(0, -1).forEach((c) => assert.equal(c.length, 4 << 20));
    assert.ok(chunks.at(-1).length > 0 && chunks.at(-1).length <= 4 << 20);
    assert.equal(chunks.reduce((sum, c) => sum + c.length, 0), whole.length);
    let offset = 0;
    for (const c of chunks) {
      assert.deepEqual(c, whole.subarray(offset, offset + c.length));
      offset += c.length;
    }
  }
  assert.throws(() => hexcut.toVTKChunks(g, 'obj'), { name: 'HexcutError', message: /format 'obj'/ });
});

test('toVTKChunks with onChunk: the chunks as they are made; its exception stops the export', () => {
  const g = hexcut.grid({ box: UNIT, cells: 48 });
  const whole = hexcut.toVTK(g, 'vtu');
  const seen = [];
  assert.equal(hexcut.toVTKChunks(g, 'vtu', { onChunk: (c) => seen.push(c) }), undefined);
  assert.ok(seen.length >= 2);
  assert.deepEqual(Buffer.concat(seen), Buffer.from(whole));
  let calls = 0;
  const full = new Error('disk full');
  assert.throws(() => hexcut.toVTKChunks(g, 'vtu', {
    onChunk: () => {
      if (++calls === 2) throw full;
    },
  }), (e) => e === full);
  assert.equal(calls, 2);
  // The module cleaned up and goes on.
  assert.deepEqual(hexcut.toVTK(g, 'vtu'), whole);
});
