// The module Web Worker that owns the hexcut wasm module: every call into the core runs here,
// so the page stays responsive while a cut runs and Cancel can simply terminate the worker.
import createHexcut from 'hexcut-wasm';
import { faceNeighbours } from './boundary.js';

const ready = createHexcut();

const handlers = {
  // The core's table of quality metrics: {key, field, label, acceptable, full, higherIsBetter}.
  metrics(hexcut) {
    return reply(hexcut.metrics, []);
  },

  // A cutter file: the core's report and the triangles it will cut with.
  inspect(hexcut, { name, bytes }) {
    const report = hexcut.inspectCutter(bytes, name);
    const parts = hexcut.cutterTriangles(bytes, name);
    return reply({ report, parts }, parts.flatMap((p) => [p.positions.buffer, p.indices.buffer]));
  },

  cut(hexcut, { params }, progress) {
    const mesh = hexcut.cut(params, progress);
    // The viewer's clipping needs the face neighbours; built here, off the page's thread.
    progress('view', 0);
    const neighbours = faceNeighbours(mesh.hexVerts, mesh.positions.length / 3);
    const arrays = [mesh.positions, mesh.hexVerts, mesh.hexRegion, neighbours, ...Object.values(mesh.quality)];
    return reply({ mesh, neighbours }, arrays.map((a) => a.buffer));
  },

  // A VTK legacy (.vtk) or XML (.vtu) file of the mesh, written by the core, as the chunks
  // of a Blob (a large mesh's file need not fit in one buffer); fields are per-hex cell
  // arrays {name: Float64Array} written beside it.
  exportMesh(hexcut, { mesh, format, fields }) {
    const chunks = hexcut.toVTKChunks(mesh, format, { fields });
    return reply(chunks, chunks.map((c) => c.buffer));
  },

  // The core's outward boundary quads of a mesh (the browser tests compare the view's own
  // boundary, clipped or not, with it).
  boundaryQuads(hexcut, { mesh }) {
    const quads = hexcut.boundaryQuads(mesh);
    return reply(quads, [quads.quads.buffer, quads.hexOfQuad.buffer]);
  },
};

function reply(result, transfer) {
  return { result, transfer: [...new Set(transfer)] };
}

// Test hook of the browser tests: after a 'dieOnNextRequest' request, the next one throws
// outside any request's handling, as a crash of the module does, so that the page's recovery
// from a dead worker can be tested.
let dieOnNextRequest = false;

self.onmessage = ({ data }) => {
  if (dieOnNextRequest) throw new Error('the worker was told to die (test hook)');
  if (data.type === 'dieOnNextRequest') {
    dieOnNextRequest = true;
    self.postMessage({ id: data.id, ok: true, result: null });
    return;
  }
  handle(data);
};

async function handle({ id, type, args }) {
  const progress = (stage, fraction) => self.postMessage({ id, progress: { stage, fraction } });
  try {
    const hexcut = await ready;
    const handler = handlers[type];
    if (!handler) throw new Error(`unknown request "${type}"`);
    const { result, transfer } = handler(hexcut, args, progress);
    self.postMessage({ id, ok: true, result }, transfer);
  } catch (e) {
    // A HexcutError names a problem with the input; anything else (a trap, out of memory)
    // leaves the module unusable, and the page replaces this worker.
    const fatal = e?.name !== 'HexcutError';
    const message = e instanceof Error ? e.message : `the hexcut module failed (${String(e)})`;
    self.postMessage({ id, ok: false, error: { name: e?.name ?? 'Error', message, fatal } });
  }
}
