// Shared by the JS API tests: the built module (HEXCUT_WASM_DIR, default build-wasm/wasm), the
// shared test models, and the native CLI (HEXCUT_NATIVE_BUILD, default build) whose output is
// the reference the wasm results must equal.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
export const repo = resolve(here, '../..');
export const wasmDir = resolve(process.env.HEXCUT_WASM_DIR ?? join(repo, 'build-wasm/wasm'));
export const modelsDir = resolve(repo, '../shared/models');
const nativeBuild = resolve(process.env.HEXCUT_NATIVE_BUILD ?? join(repo, 'build'));
export const nativeCliPath = join(nativeBuild, 'examples/cli/hexcut');

const wrapper = await import(pathToFileURL(join(wasmDir, 'hexcut.js')).href);
export const { HexcutError } = wrapper;

// A fresh module instance, loaded from bytes (Node's fetch cannot load file URLs).
export function loadHexcut() {
  return wrapper.default({ wasmBinary: readFileSync(join(wasmDir, 'hexcut.wasm')) });
}

// A model by its name in the shared folder, or by an absolute path.
export function model(name) {
  return new Uint8Array(readFileSync(resolve(modelsDir, name)));
}

// Runs the native CLI; throws unless it exists (the reference is not optional).
export function runNative(args) {
  if (!existsSync(nativeCliPath)) {
    throw new Error(`native CLI not found at ${nativeCliPath}: build natively first (HEXCUT_NATIVE_BUILD)`);
  }
  const r = spawnSync(nativeCliPath, args, { encoding: 'buffer', maxBuffer: 1 << 30 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr.toString() };
}

// Calls fn(dir) with a temporary directory, removed afterwards.
export function withTempDir(fn) {
  const dir = mkdtempSync(join(tmpdir(), 'hexcut-wasm-test-'));
  try {
    return fn(dir);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

// Native and wasm compute the same bits: the core uses IEEE arithmetic only (its own cube root
// and atan2, no libm ones; Eigen without SSE paths; BVH ties ordered by triangle index), so
// results are compared exactly. Float64Arrays with the same bits (as Object.is: -0 is not 0),
// else the number of differences and the first of them.
export function assertSameDoubles(actual, expected, what) {
  assert.equal(actual.length, expected.length, `${what}: length`);
  let differing = 0;
  let first = -1;
  for (let i = 0; i < expected.length; i++) {
    if (!Object.is(actual[i], expected[i])) {
      differing++;
      if (first < 0) first = i;
    }
  }
  assert.equal(differing, 0,
    `${what}: ${differing} of ${expected.length} values differ, the first [${first}] ${actual[first]} vs ${expected[first]}`);
}

// A legacy binary .vtk as hexcut writes it (big-endian; CELLS n size layout; scalar cell
// arrays): {positions, hexVerts, cellArrays: {name: Float64Array | Int32Array}}.
export function readLegacyVtk(bytes) {
  const buf = Buffer.from(bytes);
  let at = 0;
  const line = () => {
    const end = buf.indexOf(0x0a, at);
    const text = buf.toString('latin1', at, end);
    at = end + 1;
    return text;
  };
  const values = (count, size, get) => {
    const view = new DataView(buf.buffer, buf.byteOffset + at, count * size);
    at += count * size + 1; // the payload, then its newline
    return Array.from({ length: count }, (_, i) => get.call(view, i * size, false));
  };
  const doubles = (n) => Float64Array.from(values(n, 8, DataView.prototype.getFloat64));
  const ints = (n) => Int32Array.from(values(n, 4, DataView.prototype.getInt32));
  for (let i = 0; i < 4; i++) line(); // version, title, BINARY, DATASET
  const mesh = { cellArrays: {} };
  let nCells = 0;
  while (at < buf.length) {
    const [keyword, a, b] = line().split(' ');
    if (keyword === 'POINTS') mesh.positions = doubles(3 * Number(a));
    else if (keyword === 'CELLS') {
      const cells = ints(Number(b));
      nCells = Number(a);
      mesh.hexVerts = Int32Array.from({ length: 8 * nCells }, (_, i) => cells[9 * Math.floor(i / 8) + 1 + (i % 8)]);
    } else if (keyword === 'CELL_TYPES') ints(Number(a));
    else if (keyword === 'SCALARS') {
      line(); // LOOKUP_TABLE default
      mesh.cellArrays[a] = b === 'double' ? doubles(nCells) : ints(nCells);
    }
  }
  return mesh;
}
