// cut() in wasm against `hexcut cut` natively: the native suite's cases (tests/
// test_cut_models.cpp), option variants, the bad models, progress, cancelling, memory limits.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { test } from 'node:test';

import {
  assertSameDoubles, HexcutError, loadHexcut, model, modelsDir, readLegacyVtk, repo, runNative, withTempDir,
} from './helpers.mjs';

const hexcut = await loadHexcut();
const BLOCK = [-0.5, -0.5, -0.5, 0.5, 0.5, 0.5];

// `hexcut cut` with the options of `params` (the JS API's names): its exit status and report
// and mesh, or its message. Each case runs once.
const nativeCuts = new Map();
function nativeCut(files, params) {
  const key = JSON.stringify([files, params]);
  if (!nativeCuts.has(key)) nativeCuts.set(key, runNativeCut(files, params));
  return nativeCuts.get(key);
}

function runNativeCut(files, params) {
  return withTempDir((dir) => {
    const out = join(dir, 'cut.vtk');
    const args = ['cut', ...files.map((f) => resolve(modelsDir, f)), '-o', out, '--json'];
    if (params.box) args.push('--box', params.box.join(','));
    if (params.margin !== undefined) args.push('--margin', String(params.margin));
    if (params.cells !== undefined) args.push('--cells', String(params.cells));
    if (params.keep) args.push('--keep', params.keep);
    if (params.buffer === false) args.push('--no-buffer');
    if (params.smooth !== undefined) args.push('--smooth', String(params.smooth));
    const r = runNative(args);
    if (r.status !== 0 && r.status !== 3) return { status: r.status, stderr: r.stderr.trim() };
    return { status: r.status, report: JSON.parse(r.stdout.toString()), mesh: readLegacyVtk(readFileSync(out)) };
  });
}

function wasmCut(files, params, onProgress) {
  const cutters = files.map((f) => ({ name: f.split('/').pop(), bytes: model(f) }));
  return hexcut.cut({ cutters, ...params }, onProgress);
}

// The same mesh structure: counts, options, grid, connectivity and regions exactly.
function assertSameStructure(r, native, what) {
  assert.deepEqual(r.report.counts, native.report.counts, what);
  assert.deepEqual(r.report.options, native.report.options, what);
  assert.deepEqual(r.report.grid, native.report.grid, `${what} grid`);
  assert.deepEqual(r.report.warnings, native.report.warnings, what);
  assert.ok(Buffer.from(r.hexVerts.buffer).equals(Buffer.from(native.mesh.hexVerts.buffer)), `${what}: hexVerts`);
  assert.deepEqual(r.hexRegion, native.mesh.cellArrays.region, `${what}: regions`);
  assert.equal(r.positions.length, native.mesh.positions.length, `${what}: nodes`);
}

// The same geometry, bit for bit: positions, per-hex quality, quality report and check.
function assertSameGeometry(r, native, what) {
  assertSameDoubles(r.positions, native.mesh.positions, `${what}: positions`);
  for (const m of hexcut.metrics) {
    assertSameDoubles(r.quality[m.field], native.mesh.cellArrays[m.key], `${what} ${m.key}`);
  }
  assert.deepEqual(r.stats, native.report.quality, `${what} quality`);
  assert.deepEqual(r.check, native.report.check, what);
}

// Both cuts of a case, made once for its two tests.
const cuts = new Map();
function cutBoth(files, params) {
  const key = JSON.stringify([files, params]);
  if (!cuts.has(key)) {
    const native = nativeCut(files, params);
    assert.ok(native.report, `native cut failed: ${native.stderr}`);
    cuts.set(key, { native, r: wasmCut(files, params), what: `${files.join('+')} ${JSON.stringify(params)}` });
  }
  return cuts.get(key);
}

// Two tests per case: the mesh structure (always strict) and the geometry.
function parityTests(files, params, check = () => {}) {
  const name = `cut ${files.join(' + ')} ${JSON.stringify(params)}`;
  test(`${name}: same structure as the native cut`, () => {
    const { native, r, what } = cutBoth(files, params);
    assertSameStructure(r, native, what);
    check(r);
  });
  test(`${name}: same geometry as the native cut`, () => {
    const { native, r, what } = cutBoth(files, params);
    assertSameGeometry(r, native, what);
  });
}

// The native suite's cases (tests/test_cut_models.cpp).
for (const [file, keep] of [
  ['cylinder.glb', 'outside'], ['two_cylinders.glb', 'outside'], ['torus.glb', 'outside'],
  ['sphere.glb', 'inside'], ['sphere.glb', 'outside'], ['wavy_sheet.glb', 'all'],
  ['two_cylinders_one_mesh.glb', 'outside'], ['two_cylinders.stl', 'outside'],
]) {
  parityTests([file], { box: BLOCK, cells: 20, keep }, (r) => {
    assert.equal(r.check.valid, true);
    assert.ok(r.report.counts.buffer_hexes > 0);
  });
}
// Option variants: the margin box, no buffer, no smoothing, two files.
parityTests(['sphere.stl'], { margin: 1, cells: 12, buffer: false, smooth: 0 });
parityTests(['wavy_sheet.glb'], { box: BLOCK, cells: 16, keep: 'all', smooth: 0 });
parityTests(['torus.glb', 'cylinder.stl'], { box: BLOCK, cells: 14, smooth: 5 });
// Crossing cutters, a buffer sheet per cutter (tests/test_crossing_cutters.cpp): the sheet
// through the sphere, four regions.
parityTests(['wavy_sheet.glb', 'sphere.glb'], { box: BLOCK, cells: 20, keep: 'all' }, (r) => {
  assert.equal(r.check.valid, true);
  assert.ok(r.stats.metrics.scaled_jacobian.min >= 0.6, `min ${r.stats.metrics.scaled_jacobian.min}`);
});

// The wavy sheet 0.11 cells below the box's top face (README: pinch warnings), unsmoothed: the
// pinch and the shallow contact near the invalid hexes are named, as natively.
parityTests(['wavy_sheet.glb'], { box: [-0.652, -0.299, -0.399, 0.718, 0.266, 0.104], cells: 39, keep: 'all', smooth: 0 }, (r) => {
  assert.equal(r.check.valid, false);
  const warnings = r.report.warnings.join('\n');
  assert.match(warnings, /cutter 'wavy_sheet' comes within half a cell of the box without crossing it .* at face z1 near/);
  assert.match(warnings, /\d+ of the \d+ invalid hexes lie within 2 cells of where cutter 'wavy_sheet' and the box face z1 meet at a shallow angle/);
});

// A hollow sphere: a part and its cavity (examples/models/hollow_sphere.glb).
parityTests([join(repo, 'examples/models/hollow_sphere.glb')], { cells: 16, keep: 'inside' }, (r) => {
  assert.equal(r.check.valid, true);
  // The shell, 7/8 of the sphere's 0.1792 (less what the cells cut off): no hex in the cavity.
  const volume = Object.values(r.report.region_volumes).reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(volume / (0.875 * 0.1792063) - 1) < 0.03, `volume ${volume}`);
});

// The bad models: those the native cut takes give the same mesh, the others the same message.
for (const file of readdirSync(join(modelsDir, 'bad')).sort().map((f) => `bad/${f}`)) {
  const params = { cells: 8 };
  if (nativeCut([file], params).report) {
    parityTests([file], params);
    continue;
  }
  test(`cut ${file} fails as natively, with the native message`, () => {
    const native = nativeCut([file], params);
    assert.equal(native.status, 1, `${file}: ${native.stderr}`);
    const expected = native.stderr.replace(/^hexcut cut: /, '').replaceAll(join(modelsDir, 'bad') + '/', '');
    assert.throws(() => wasmCut([file], params), (e) => {
      assert.ok(e instanceof HexcutError, `${file}: ${e}`);
      // From memory, an external glTF buffer cannot be read: the message says so after the
      // native one.
      if (file.endsWith('.gltf')) assert.ok(e.message.startsWith(expected), `${file}: ${e.message}`);
      else assert.equal(e.message, expected, file);
      return true;
    });
  });
}

test('progress: every stage reported in order with fractions in [0, 1], ending at done 1', () => {
  const calls = [];
  const r = wasmCut(['sphere.glb'], { box: BLOCK, cells: 10 }, (stage, fraction) => {
    calls.push([stage, fraction]);
  });
  assert.ok(r.hexVerts.length > 0);
  const stages = [...new Set(calls.map(([s]) => s))];
  assert.deepEqual(stages, ['classify', 'label', 'move', 'buffer', 'smooth', 'check', 'done']);
  assert.deepEqual(r.timings.map((s) => s.stage), ['classify', 'label', 'move', 'buffer', 'smooth', 'check']);
  assert.ok(calls.every(([, f]) => f >= 0 && f <= 1));
  assert.deepEqual(calls.at(-1), ['done', 1]);
  assert.ok(calls.length > stages.length, 'the long stages report more than once');
});

test('cancel: returning false throws HexcutError cancelled; a throwing callback rethrows', () => {
  assert.throws(() => wasmCut(['sphere.glb'], { cells: 10 }, (stage) => stage !== 'buffer'),
    { name: 'HexcutError', message: 'cancelled' });
  const boom = new TypeError('boom');
  assert.throws(() => wasmCut(['sphere.glb'], { cells: 10 }, (stage) => { if (stage === 'smooth') throw boom; }),
    (e) => e === boom);
  assert.ok(wasmCut(['sphere.glb'], { cells: 10 }).hexVerts.length > 0, 'the module still works');
});

test('cut errors: options, memory beyond 4 GB', () => {
  const sphere = [{ name: 'sphere.glb', bytes: model('sphere.glb') }];
  assert.throws(() => hexcut.cut({ cutters: sphere, keep: 'middle' }),
    { name: 'HexcutError', message: "--keep: expected outside, inside or all (got 'middle')" });
  assert.throws(() => hexcut.cut({ cutters: sphere, box: BLOCK, margin: 1 }), { name: 'HexcutError', message: /exclude/ });
  assert.throws(() => hexcut.cut({ cutters: sphere, cells: 2.5 }), { name: 'HexcutError', message: /whole number/ });
  assert.throws(() => hexcut.cut({ cutters: [] }), { name: 'HexcutError', message: 'cut: no cutting surfaces given' });
  // 300^3 cells would need about 7 GB: refused up front, nothing allocated.
  assert.throws(() => hexcut.cut({ cutters: sphere, box: BLOCK, cells: 300 }),
    { name: 'HexcutError', message: /^cells: 300x300x300 would need about \d+ MB, more than the limit of 4294 MB$/ });
});

// A binary STL of the unit cube's triangles over `points` (its corners, in VTK order).
const CUBE = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]];
function cubeStl(points) {
  const triangles = [[0, 3, 2], [0, 2, 1], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6],
    [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]];
  const bytes = new Uint8Array(84 + 50 * triangles.length);
  const view = new DataView(bytes.buffer);
  view.setUint32(80, triangles.length, true);
  triangles.forEach((t, i) => t.forEach((p, k) => points[p].forEach((c, a) => {
    view.setFloat32(84 + 50 * i + 12 * (k + 1) + 4 * a, c, true);
  })));
  return bytes;
}

test('cut errors: cell counts, cutters that miss the box, a self-intersecting cutter', () => {
  const sphere = { name: 'sphere.glb', bytes: model('sphere.glb') };
  // The cell count is checked before the default box, which is measured in cells.
  assert.throws(() => hexcut.cut({ cutters: [sphere], cells: 0 }),
    { name: 'HexcutError', message: 'cells: must be at least 1 (got 0)' });
  assert.throws(() => hexcut.cut({ cutters: [sphere], cells: 1e300 }), { name: 'HexcutError', message: /^cells: / });
  assert.throws(() => hexcut.cut({ cutters: [sphere], box: [5, 5, 5, 6, 6, 6] }), {
    name: 'HexcutError',
    message: "cut: no cutter meets the box (5, 5, 5)..(6, 6, 6), so nothing would be cut; cutter 'sphere' does not intersect the box (it lies entirely outside)",
  });
  // The corner (1,1,1) pushed through the bottom face: closed, outward, crossing itself.
  const dented = { name: 'dented.stl', bytes: cubeStl(CUBE.map((p, i) => (i === 6 ? [0.3, 0.3, -0.5] : p))) };
  withTempDir((dir) => {
    const path = join(dir, 'dented.stl');
    writeFileSync(path, dented.bytes);
    const native = runNative(['cut', path, '--cells', '8', '-o', join(dir, 'c.vtk')]);
    assert.equal(native.status, 1);
    const expected = native.stderr.trim().split('\n').at(-1).replace(/^hexcut cut: /, '');
    assert.match(expected, /^cutter 'dented' is self-intersecting: its triangles 0 and 3 cross near \(/);
    assert.throws(() => hexcut.cut({ cutters: [dented], cells: 8 }), { name: 'HexcutError', message: expected });
  });
  // Keep all meshes it, with a warning; a cutter beside one that meets the box is a warning.
  const all = hexcut.cut({ cutters: [dented], cells: 8, keep: 'all' });
  assert.ok(all.warnings.some((w) => w.startsWith("cutter 'dented' is self-intersecting: its triangles 0 and 3 cross near (")),
    all.warnings.join('\n'));
  const far = { name: 'far.stl', bytes: cubeStl(CUBE.map(([x, y, z]) => [x + 5, y, z])) };
  const r = hexcut.cut({ cutters: [sphere, far], box: BLOCK, cells: 8 });
  assert.deepEqual(r.warnings, ["cutter 'far' does not intersect the box (it lies entirely outside); it is ignored"]);
});
