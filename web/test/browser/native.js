// The native hexcut CLI, to compare the page's results with, and light readers of the counts
// in VTK headers (the full check of a file is the CLI's `quality`, which reads it with the core).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { REPO_DIR } from './harness.js';

export const CLI = process.env.HEXCUT_CLI ?? resolve(REPO_DIR, 'build/examples/cli/hexcut');

// Its JSON report; exit status 3 (the mesh is invalid) still prints one.
function cli(args) {
  if (!existsSync(CLI)) throw new Error(`native hexcut CLI not found at ${CLI} (build it, or set HEXCUT_CLI)`);
  try {
    return JSON.parse(execFileSync(CLI, args, { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'ignore'] }));
  } catch (e) {
    if (e.status === 3) return JSON.parse(e.stdout);
    throw e;
  }
}

// `hexcut cut` of a model file (or several) with the parameters the page used (state.inputs):
// its JSON report, whose `quality` has the shape of the page's mesh.stats.
export function nativeCut(models, inputs) {
  const args = ['cut', ...[models].flat(), '--cells', String(inputs.cells), '--keep', inputs.keep, '--smooth', String(inputs.smooth)];
  if (inputs.box) args.push('--box', inputs.box.join(','));
  else args.push('--margin', String(inputs.margin));
  if (!inputs.buffer) args.push('--no-buffer');
  const dir = mkdtempSync(join(tmpdir(), 'hexcut-native-'));
  try {
    return cli([...args, '-o', join(dir, 'cut.vtu'), '--json']);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

export function nativeQuality(file) {
  return cli(['quality', file, '--json']);
}

// Legacy .vtk: the counts of POINTS, CELLS and CELL_TYPES, and whether every cell type is 12.
export function parseLegacyVTK(bytes) {
  const text = bytes.toString('latin1');
  assertMatch(text, /^# vtk DataFile Version \d\.\d\n/, 'legacy VTK magic line');
  const binary = /^(BINARY|ASCII)$/m.exec(text)?.[1] === 'BINARY';
  assertMatch(text, /^DATASET UNSTRUCTURED_GRID$/m, 'DATASET UNSTRUCTURED_GRID');
  const points = Number(assertMatch(text, /^POINTS (\d+) \w+$/m, 'POINTS')[1]);
  const cells = Number(assertMatch(text, /^CELLS (\d+) \d+$/m, 'CELLS')[1]);
  const types = assertMatch(text, /^CELL_TYPES (\d+)\n/m, 'CELL_TYPES');
  const typeCount = Number(types[1]);
  const at = types.index + types[0].length;
  let allHexahedra = typeCount === cells;
  if (binary) {
    for (let i = 0; i < typeCount && allHexahedra; i++) allHexahedra = bytes.readInt32BE(at + 4 * i) === 12;
  } else {
    allHexahedra &&= text.slice(at).trim().split(/\s+/).slice(0, typeCount).every((t) => t === '12');
  }
  return { points, cells, allHexahedra };
}

// .vtu: the counts in <Piece>.
export function parseVTU(bytes) {
  const head = bytes.subarray(0, 4096).toString('latin1');
  assertMatch(head, /<VTKFile type="UnstructuredGrid"/, 'VTKFile type="UnstructuredGrid"');
  const piece = assertMatch(head, /<Piece NumberOfPoints="(\d+)" NumberOfCells="(\d+)"/, 'Piece');
  return { points: Number(piece[1]), cells: Number(piece[2]) };
}

function assertMatch(text, re, what) {
  const m = re.exec(text);
  if (!m) throw new Error(`not found in the file: ${what}`);
  return m;
}
