// hexcut's JavaScript API: a small wrapper over the embind module (hexcut.mjs + hexcut.wasm,
// built beside this file in build-wasm/wasm/). Meshes are plain objects of typed arrays:
//   positions Float64Array (xyz per node), hexVerts Int32Array (8 node ids per hex, VTK order),
//   hexRegion Int32Array (one region id per hex).
// Results are JS-owned copies (nothing to .delete()). Every failure is thrown as a HexcutError
// carrying the core's message.
import createHexcutModule from './hexcut.mjs';

export class HexcutError extends Error {
  constructor(message) {
    super(message);
    this.name = 'HexcutError';
  }
}

function unwrap(result) {
  if (result.error !== undefined) throw new HexcutError(result.error);
  return result;
}

// "scaled_jacobian" -> "scaledJacobian": the per-hex array of a metric of the metric table.
const fieldName = (key) => key.replace(/_([a-z])/g, (_, c) => c.toUpperCase());

function perHexFields(perHex) {
  return Object.fromEntries(Object.entries(perHex).map(([key, values]) => [fieldName(key), values]));
}

function boxArray(box) {
  const values = Array.from(box ?? [], Number);
  if (values.length !== 6) throw new HexcutError('box: expected six numbers x0,y0,z0,x1,y1,z1');
  return values;
}

// `cells` along the longest side, or [nx, ny, nz].
function cellsArray(cells) {
  const values = typeof cells === 'number' ? [cells] : Array.from(cells ?? [], Number);
  // Safe integers only: the bindings convert to int64, and 1e300 is an integer to JS.
  if ((values.length !== 1 && values.length !== 3) || !values.every(Number.isSafeInteger)) {
    throw new HexcutError('cells: expected a whole number or [nx, ny, nz]');
  }
  return values;
}

// The cut options the caller gave, checked and in the form the bindings take; the rest keep
// the core's defaults.
function cutOptions({ box, margin, cells, keep, buffer, smooth }) {
  const options = {};
  if (box !== undefined && box !== null) {
    if (margin !== undefined) throw new HexcutError('box and margin exclude each other');
    options.box = boxArray(box);
  }
  if (margin !== undefined) options.margin = Number(margin);
  if (cells !== undefined) {
    if (!Number.isSafeInteger(cells)) {
      throw new HexcutError(`cells: expected a whole number of cells along the longest side (got ${cells})`);
    }
    options.cells = cells;
  }
  if (keep !== undefined) options.keep = String(keep);
  if (buffer !== undefined) options.buffer = Boolean(buffer);
  // Laplacian sweeps as for the CLI's --smooth; true keeps the default, false turns it off.
  if (smooth === false) options.smooth = 0;
  else if (smooth !== undefined && smooth !== true) {
    if (!Number.isInteger(smooth) || smooth < 0 || smooth > 1000) {
      throw new HexcutError(`smooth: expected a whole number of iterations from 0 to 1000, true or false (got ${smooth})`);
    }
    options.smooth = smooth;
  }
  return options;
}

// A cutter file's bytes: a Uint8Array (Node's Buffer is one) or an ArrayBuffer.
function bytesArg(bytes, name) {
  if (bytes instanceof ArrayBuffer) return new Uint8Array(bytes);
  if (bytes instanceof Uint8Array) return bytes;
  throw new HexcutError(`${name}: expected the file's bytes as a Uint8Array or ArrayBuffer`);
}

// The core must not unwind through a JS exception (its C++ frames would not free their
// memory): a callback handed to it answers false (stop) when `fn` throws, and rethrow() throws
// that exception once the core has returned.
function stopOnThrow(fn) {
  let caught = false;
  let thrown;
  return {
    call: (...args) => {
      try {
        return fn(...args);
      } catch (e) {
        caught = true;
        thrown = e;
        return false;
      }
    },
    rethrow() {
      if (caught) throw thrown;
    },
  };
}

function meshArg(mesh) {
  if (mesh?.positions === undefined || mesh?.hexVerts === undefined) {
    throw new HexcutError('mesh: expected {positions, hexVerts, hexRegion}');
  }
  const hexRegion = mesh.hexRegion ?? new Int32Array(Math.floor(mesh.hexVerts.length / 8));
  return { positions: mesh.positions, hexVerts: mesh.hexVerts, hexRegion };
}

// {name: Float64Array | Int32Array (written as an integer array)} -> [{name, values, integer}].
function cellFields(fields) {
  return Object.entries(fields ?? {}).map(([name, values]) => ({
    name,
    values,
    integer: values instanceof Int32Array,
  }));
}

export default async function createHexcut(options = {}) {
  const wasm = await createHexcutModule(options);
  const metrics = [];
  const table = wasm.metricTable();
  for (const m of table) metrics.push({ ...m, field: fieldName(m.key) });

  function toVTKChunks(mesh, format = 'vtu', { fields, onChunk } = {}) {
    const chunks = [];
    // Each view into the module's memory is copied at once.
    const receive = stopOnThrow((view) => {
      const chunk = view.slice();
      if (onChunk) onChunk(chunk);
      else chunks.push(chunk);
      return true;
    });
    const r = wasm.toVTK(meshArg(mesh), format, cellFields(fields), receive.call);
    receive.rethrow();
    unwrap(r);
    return onChunk ? undefined : chunks;
  }

  return {
    version: wasm.version,

    // The quality metrics in report order: {key, field, label, acceptable, full, higherIsBetter}.
    metrics,

    // The `hexcut inspect --json` report of a cutter file (.glb, .gltf or .stl bytes).
    inspectCutter: (bytes, name) =>
      JSON.parse(unwrap(wasm.inspectCutter(bytesArg(bytes, name), String(name))).report),

    // The welded triangles of every surface in the file: [{name, positions, indices}].
    cutterTriangles: (bytes, name) =>
      unwrap(wasm.cutterTriangles(bytesArg(bytes, name), String(name))).parts,

    // Cuts the grid with the cutters (each {name, bytes} of a .glb, .gltf or .stl file); the
    // options are those of `hexcut cut`: box [x0,y0,z0,x1,y1,z1] or margin (cells), cells,
    // keep 'outside'|'inside'|'all', buffer, smooth (sweeps, or false). onProgress(stage,
    // fraction) is called during the cut; returning false cancels it (HexcutError
    // 'cancelled'). Returns the mesh, its per-hex quality, the quality report (stats), the
    // check report (check), the `hexcut cut --json` report (report), timings and warnings.
    cut(params, onProgress) {
      const { cutters, ...options } = params ?? {};
      if (!Array.isArray(cutters)) throw new HexcutError('cutters: expected [{name, bytes}, ...]');
      const progress = onProgress ? stopOnThrow((stage, fraction) => onProgress(stage, fraction) !== false) : undefined;
      const files = cutters.map(({ name, bytes }) => ({ name: String(name), bytes: bytesArg(bytes, name) }));
      const r = wasm.cut(files, cutOptions(options), progress?.call);
      progress?.rethrow();
      unwrap(r);
      const report = JSON.parse(r.report);
      return {
        positions: r.positions,
        hexVerts: r.hexVerts,
        hexRegion: r.hexRegion,
        quality: perHexFields(r.quality),
        stats: report.quality,
        check: report.check,
        report,
        timings: report.timings,
        // The loaders' warnings (each names its file), then the cut's.
        warnings: [...r.loadWarnings, ...report.warnings],
      };
    },

    // The structured grid over `box` [x0,y0,z0,x1,y1,z1]: {positions, hexVerts, hexRegion}.
    grid: ({ box, cells }) => unwrap(wasm.grid(boxArray(box), cellsArray(cells))),

    // {perHex: {scaledJacobian: Float64Array, ...}, stats: the quality report (JSON)}.
    quality(mesh) {
      const r = unwrap(wasm.quality(meshArg(mesh)));
      return { perHex: perHexFields(r.perHex), stats: JSON.parse(r.stats) };
    },

    // The mesh check report (JSON): {valid, hexes, nodes, ..., findings: [...]}.
    check: (mesh) => JSON.parse(unwrap(wasm.check(meshArg(mesh))).report),

    // Outward boundary quads (4 node ids each) and the hex each belongs to; with perRegion, the
    // faces between regions are boundary of both.
    boundaryQuads(mesh, { perRegion = false } = {}) {
      const { quads, hexOfQuad } = unwrap(wasm.boundaryQuads(meshArg(mesh), perRegion));
      return { quads, hexOfQuad };
    },

    // A legacy binary .vtk or an XML .vtu file as consecutive chunks of 4 MiB (Uint8Array[]),
    // for a Blob: never the whole file in one buffer, nor in the module's heap. `fields` are
    // extra cell arrays. With onChunk(chunk), each chunk goes to it as it is made (to a
    // stream, say) and nothing is returned; what it throws stops the export and is rethrown.
    toVTKChunks,

    // The same file's bytes in one Uint8Array.
    toVTK(mesh, format = 'vtu', options = {}) {
      const chunks = toVTKChunks(mesh, format, options);
      const bytes = new Uint8Array(chunks.reduce((sum, c) => sum + c.length, 0));
      let offset = 0;
      for (const c of chunks) {
        bytes.set(c, offset);
        offset += c.length;
      }
      return bytes;
    },
  };
}
