// Cutter loading in wasm against models.json and the native `hexcut inspect --json`.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';

import { HexcutError, loadHexcut, model, modelsDir, runNative } from './helpers.mjs';

const hexcut = await loadHexcut();
// models.json also describes the bad files (entries 'bad/...' without parts).
const facts = Object.fromEntries(Object.entries(JSON.parse(readFileSync(join(modelsDir, 'models.json'), 'utf8')))
  .filter(([, m]) => m.parts));
const goodFiles = Object.values(facts).flatMap((m) => m.files);
const badFiles = readdirSync(join(modelsDir, 'bad')).sort();

// The native report of `file` (relative to the models folder, so "file" reads the same).
function nativeInspect(file) {
  const r = runNative(['inspect', '--json', join(modelsDir, file)]);
  const prefix = 'hexcut inspect: ';
  const stderr = r.stderr.trim();
  return r.status === 0
    ? { report: { ...JSON.parse(r.stdout.toString()), file } }
    : { status: r.status, message: stderr.startsWith(prefix) ? stderr.slice(prefix.length) : stderr };
}

// The native CLI names the file by the path it was given; wasm by the name it is given.
function withoutPath(nativeMessage, file) {
  return nativeMessage.replaceAll(join(modelsDir, file), file.split('/').pop());
}

test('inspect of every good model matches models.json', () => {
  assert.ok(goodFiles.length >= 11);
  for (const [key, m] of Object.entries(facts)) {
    for (const file of m.files) {
      const report = hexcut.inspectCutter(model(file), file);
      assert.equal(report.file, file);
      // two_cylinders.stl is one soup of two surfaces that touch at two vertices: its parts
      // are split by edge connectivity, so they match models.json's parts in count and size.
      assert.equal(report.parts.length, m.parts.length, `${file}: parts`);
      for (const [i, part] of m.parts.entries()) {
        const got = report.parts[i];
        assert.equal(got.vertices, part.vertices, `${file} part ${i} vertices`);
        assert.equal(got.triangles, part.triangles, `${file} part ${i} triangles`);
        assert.equal(got.closed, part.watertight, `${file} part ${i} closed`);
        assert.equal(got.open_edges, part.boundary_edges, `${file} part ${i} open edges`);
        assert.ok(Math.abs(got.signed_volume - part.signed_volume_mesh) < 1e-6, `${file} part ${i} volume`);
        assert.ok(Math.abs(got.area - part.area_mesh) < 1e-6, `${file} part ${i} area`);
        for (let c = 0; c < 2; c++) {
          for (let a = 0; a < 3; a++) assert.ok(Math.abs(got.bbox[c][a] - part.bbox[c][a]) < 1e-6, `${key} bbox`);
        }
      }
    }
  }
});

test('inspect of every model, good and bad, equals the native report or error', () => {
  for (const file of [...goodFiles, ...badFiles.map((f) => `bad/${f}`)]) {
    const native = nativeInspect(file);
    const name = file.split('/').pop();
    if (native.report) {
      assert.deepEqual(hexcut.inspectCutter(model(file), file), native.report, file);
      continue;
    }
    assert.equal(native.status, 1, `${file}: native exit code`);
    const expected = withoutPath(native.message, file);
    assert.throws(() => hexcut.inspectCutter(model(file), name), (e) => {
      assert.ok(e instanceof HexcutError, `${file}: ${e}`);
      // From memory, an external glTF buffer cannot be read: the message says so after the
      // native one.
      if (name.endsWith('.gltf')) assert.ok(e.message.startsWith(expected), `${file}: ${e.message}`);
      else assert.equal(e.message, expected, file);
      return true;
    });
  }
});

test('every bad model that cannot be read throws a HexcutError naming the file', () => {
  let thrown = 0;
  for (const file of badFiles) {
    try {
      hexcut.inspectCutter(model(`bad/${file}`), file);
    } catch (e) {
      assert.ok(e instanceof HexcutError);
      assert.ok(e.message.startsWith(`${file}: `), e.message);
      thrown++;
    }
  }
  assert.equal(thrown, 9); // the other six load, and their reports name their defects
});

test('cutterTriangles: the welded surfaces of the report, indices in range', () => {
  for (const file of ['two_cylinders.glb', 'sphere.stl', 'wavy_sheet.glb']) {
    const report = hexcut.inspectCutter(model(file), file);
    const parts = hexcut.cutterTriangles(model(file), file);
    assert.deepEqual(parts.map((p) => p.name), report.parts.map((p) => p.name));
    for (const [i, p] of parts.entries()) {
      assert.ok(p.positions instanceof Float64Array && p.indices instanceof Int32Array);
      assert.equal(p.positions.length, 3 * report.parts[i].vertices);
      assert.equal(p.indices.length, 3 * report.parts[i].triangles);
      const n = report.parts[i].vertices;
      assert.ok(p.indices.every((v) => v >= 0 && v < n));
    }
  }
  const [sphere] = hexcut.cutterTriangles(model('sphere.glb'), 'sphere.glb');
  const radii = [];
  for (let v = 0; v < sphere.positions.length; v += 3) radii.push(Math.hypot(...sphere.positions.slice(v, v + 3)));
  assert.ok(radii.every((r) => Math.abs(r - 0.35) < 1e-6));
  assert.throws(() => hexcut.cutterTriangles(model('bad/truncated.glb'), 'truncated.glb'), HexcutError);
  // An ArrayBuffer is taken as well; anything else is refused by name.
  assert.equal(hexcut.cutterTriangles(model('sphere.glb').buffer, 'sphere.glb')[0].indices.length, 3 * 5120);
  assert.throws(() => hexcut.inspectCutter('sphere.glb', 'sphere.glb'), { name: 'HexcutError', message: /^sphere\.glb: expected/ });
});
