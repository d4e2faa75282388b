// The browser tool: load cutting surfaces, cut in the worker, view and export the mesh.
import { formatBox, PAPER_BLOCK, parseBox } from './box.js';
import { elementColors, regionColors } from './colormap.js';
import { selectBins } from './binning.js';
import { QualityHistogram } from './histogram.js';
import { Legend } from './legend.js';
import { findMetric } from './metric_table.js';
import { reportCSV, reportJSON } from './report.js';
import { renderStats } from './stats_view.js';
import { Viewer } from './viewer.js';
import { CancelledError, WorkerClient } from './worker_client.js';

const $ = (id) => document.getElementById(id);
const radio = (name) => document.querySelector(`input[name="${name}"]:checked`).value;

const worker = new WorkerClient();
const viewer = new Viewer($('viewer'));
const state = {
  cutters: [], // {name, bytes: Uint8Array, report, parts}
  example: false, // the cutters are a built-in example, which files loaded later replace
  result: null, // the worker's cut result: {mesh, neighbours}
  inputs: null, // the parameters of that result
  metrics: [], // the core's metric table
  metric: null, // the entry shown
};
const histogram = new QualityHistogram($('histogram-canvas'), onHistogramSelect);
const legend = new Legend($('legend'));
const SELECTION_HINT = 'Click a bar, or drag across bars, to highlight those elements.';

// ---- errors ----------------------------------------------------------------------------

function showError(message) {
  const box = $('error');
  if (box.hidden) {
    const close = Object.assign(document.createElement('button'), { textContent: '×', title: 'Dismiss' });
    close.onclick = clearErrors;
    box.replaceChildren(close);
    box.hidden = false;
  }
  box.append(Object.assign(document.createElement('p'), { textContent: message }));
}

function clearErrors() {
  $('error').hidden = true;
  $('error').replaceChildren();
}

// ---- cutters ---------------------------------------------------------------------------

async function addCutter(name, bytes) {
  const { report, parts } = await worker.request('inspect', { name, bytes: bytes.slice() });
  state.cutters.push({ name, bytes, report, parts });
}

async function loadFiles(files) {
  clearErrors();
  if (state.example) {
    // The user's own model, in its own units: drop the example and mesh around the model.
    state.cutters = [];
    state.example = false;
    $('example').value = '';
    document.querySelector('input[name="box-mode"][value="auto"]').checked = true;
    boxModeChanged();
  }
  const before = state.cutters.length;
  for (const file of files) {
    try {
      await addCutter(file.name, new Uint8Array(await file.arrayBuffer()));
    } catch (e) {
      // The core's messages name the file already, mostly.
      showError(e.message.includes(file.name) ? e.message : `${file.name}: ${e.message}`);
    }
  }
  if (state.cutters.length > before) showNewCutters();
}

// The mesh on screen no longer belongs to the cutters: show the cutters until the next Run.
function showNewCutters() {
  clearResult();
  $('show-cutters').checked = true;
  viewer.setCuttersVisible(true);
  cuttersChanged();
  viewer.fitView();
}

// An example whose option has data-keep (the hollow sphere: its solid is the shell) sets Keep.
async function loadExample(name) {
  clearErrors();
  const keep = document.querySelector(`#example option[value="${name}"]`)?.dataset.keep;
  if (keep) document.querySelector(`input[name="keep"][value="${keep}"]`).checked = true;
  const url = `examples/models/${name}.glb`;
  try {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`could not fetch ${url} (HTTP ${response.status})`);
    state.cutters = [];
    await addCutter(`${name}.glb`, new Uint8Array(await response.arrayBuffer()));
    state.example = true;
  } catch (e) {
    showError(`Example ${name}: ${e.message}`);
    return;
  }
  setBox(PAPER_BLOCK);
  cuttersChanged();
  await run();
}

function cuttersChanged() {
  $('cutter-list').replaceChildren(...state.cutters.map(cutterItem));
  viewer.setCutters(state.cutters.flatMap((c) => c.parts));
}

function cutterItem(cutter, index) {
  const li = document.createElement('li');
  const name = Object.assign(document.createElement('span'), { className: 'name', textContent: cutter.name });
  const remove = Object.assign(document.createElement('button'), { className: 'link', textContent: 'Remove' });
  remove.onclick = () => {
    state.cutters.splice(index, 1);
    showNewCutters();
  };
  li.append(name, remove);
  for (const part of cutter.report.parts ?? []) {
    const facts = [`${part.triangles.toLocaleString('en-US')} triangles`, part.closed ? 'closed' : 'open'];
    if (part.closed && Number.isFinite(part.volume)) facts.push(`volume ${part.volume.toPrecision(5)}`);
    li.append(Object.assign(document.createElement('span'), { className: 'facts', textContent: `${part.name}: ${facts.join(', ')}` }));
    for (const p of part.problems ?? []) li.append(Object.assign(document.createElement('span'), { className: 'warn', textContent: `⚠ ${problemText(p)}` }));
  }
  for (const w of cutter.report.warnings ?? []) li.append(Object.assign(document.createElement('span'), { className: 'warn', textContent: `⚠ ${problemText(w)}` }));
  return li;
}

function problemText(p) {
  return typeof p === 'string' ? p : p.message ?? JSON.stringify(p);
}

// ---- parameters ------------------------------------------------------------------------

function setBox(box) {
  $('box').value = formatBox(box);
  document.querySelector('input[name="box-mode"][value="custom"]').checked = true;
  boxModeChanged();
}

function boxModeChanged() {
  const custom = radio('box-mode') === 'custom';
  $('box-row').hidden = !custom;
  $('margin-row').hidden = custom;
}

function readParams() {
  const params = {
    cells: Number($('cells').value),
    keep: radio('keep'),
    buffer: $('buffer').checked,
    smooth: Number($('smooth').value),
  };
  if (radio('box-mode') === 'custom') params.box = parseBox($('box').value);
  else params.margin = Number($('margin').value);
  return params;
}

// ---- the cut ---------------------------------------------------------------------------

function setBusy(busy) {
  $('run').disabled = busy;
  $('cancel').disabled = !busy;
}

function showProgress(stage, fraction) {
  $('progress').value = fraction;
  $('stage').textContent = stage;
}

async function run() {
  clearErrors();
  if (state.cutters.length === 0) {
    showError('Load a cutting surface first (a .glb, .gltf or .stl file), or pick an example.');
    return;
  }
  let params;
  try {
    params = readParams();
  } catch (e) {
    showError(e.message);
    return;
  }
  const cutters = state.cutters.map(({ name, bytes }) => ({ name, bytes: bytes.slice() }));
  setBusy(true);
  showProgress('starting', 0);
  const started = performance.now();
  try {
    const onProgress = (stage, fraction) => showProgress(`${stage} ${Math.round(100 * fraction)} %`, fraction);
    const result = await worker.request('cut', { params: { ...params, cutters } }, { onProgress });
    state.inputs = { cutters: cutters.map((c) => c.name), ...params };
    showResult(result);
    showProgress(`done in ${((performance.now() - started) / 1000).toFixed(1)} s`, 1);
  } catch (e) {
    showProgress(e instanceof CancelledError ? 'cancelled' : 'failed', 0);
    if (!(e instanceof CancelledError)) showError(`The cut failed: ${e.message}`);
  } finally {
    setBusy(false);
  }
}

function clearResult() {
  state.result = null;
  viewer.clearMesh();
  histogram.clear();
  $('stats').replaceChildren(Object.assign(document.createElement('p'), { className: 'muted', textContent: 'No mesh yet: press Run.' }));
  for (const id of ['export-vtk', 'export-vtu', 'export-json', 'export-csv']) $(id).disabled = true;
  $('summary').textContent = '';
  legend.hide();
  $('histogram').hidden = true;
  showProgress('', 0);
}

function showResult(result) {
  state.result = result;
  const { mesh } = result;
  renderStats($('stats'), mesh, state.metrics);
  for (const id of ['export-vtk', 'export-vtu', 'export-json', 'export-csv']) $(id).disabled = false;
  $('summary').textContent = `${mesh.stats.hexes.toLocaleString('en-US')} hexes · ${(mesh.positions.length / 3).toLocaleString('en-US')} nodes`;
  const firstMesh = !viewer.hasMesh;
  applyMetric(result.neighbours);
  if (firstMesh) viewer.fitView();
}

// Colours the view and draws the histogram for the chosen metric; with `neighbours` the mesh
// itself is new.
function applyMetric(neighbours) {
  const { mesh } = state.result;
  const metric = state.metric;
  const values = mesh.quality[metric.field];
  $('histogram').hidden = false;
  histogram.show(values, metric);
  const { lo, hi } = histogram.hist;
  const byRegion = $('color-regions').checked;
  const colors = byRegion ? regionColors(mesh.hexRegion) : elementColors(values, lo, hi, metric.higherIsBetter);
  if (neighbours) viewer.setMesh(mesh, neighbours, colors);
  else viewer.setHexColors(colors);
  viewer.setSelection(null);
  $('selection-info').textContent = SELECTION_HINT;
  if (byRegion) legend.showRegions(mesh.hexRegion);
  else legend.showMetric(metric, lo, hi);
}

function onHistogramSelect(selection) {
  if (!selection) {
    viewer.setSelection(null);
    $('selection-info').textContent = SELECTION_HINT;
    return;
  }
  const values = state.result.mesh.quality[state.metric.field];
  const { mask, count } = selectBins(values, histogram.hist, selection.first, selection.last);
  viewer.setSelection(mask);
  const range = `${Number(selection.lo.toPrecision(4))} – ${Number(selection.hi.toPrecision(4))}`;
  $('selection-info').textContent = `${count.toLocaleString('en-US')} elements with ${state.metric.label.toLowerCase()} in ${range} highlighted. Click again or press Esc to clear.`;
}

// ---- export ----------------------------------------------------------------------------

// parts: the Blob's parts (strings or byte arrays), in order.
function download(parts, filename, type) {
  const url = URL.createObjectURL(new Blob(parts, { type }));
  const a = Object.assign(document.createElement('a'), { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function baseName() {
  const first = state.inputs?.cutters[0] ?? 'mesh';
  return `${first.replace(/\.[^.]+$/, '')}-hex`;
}

async function exportMesh(format) {
  const { positions, hexVerts, hexRegion, quality } = state.result.mesh;
  // The quality of every hex goes along as cell arrays, for colouring in ParaView.
  const fields = Object.fromEntries(state.metrics.map((m) => [m.key, quality[m.field]]));
  try {
    const chunks = await worker.request('exportMesh', { mesh: { positions, hexVerts, hexRegion }, format, fields });
    download(chunks, `${baseName()}.${format}`, format === 'vtu' ? 'application/xml' : 'text/plain');
  } catch (e) {
    if (!(e instanceof CancelledError)) showError(`Export failed: ${e.message}`);
  }
}

// ---- wiring ----------------------------------------------------------------------------

function setupControls() {
  $('cutter-input').addEventListener('change', (e) => {
    loadFiles([...e.target.files]);
    e.target.value = '';
  });
  $('example').addEventListener('change', (e) => e.target.value && loadExample(e.target.value));
  for (const input of document.querySelectorAll('input[name="box-mode"]')) input.addEventListener('change', boxModeChanged);
  $('paper-block').onclick = () => setBox(PAPER_BLOCK);
  $('run').onclick = run;
  $('cancel').onclick = () => worker.cancel();

  $('log-scale').onchange = (e) => histogram.setLogScale(e.target.checked);
  $('metric').onchange = (e) => {
    state.metric = findMetric(state.metrics, e.target.value);
    if (state.result) applyMetric(null);
  };

  // One rebuild per frame however fast the slider moves (each is a pass over all hexes).
  let clipFrame = 0;
  let clipUpdate = {};
  const clip = (update) => {
    Object.assign(clipUpdate, update);
    clipFrame ||= requestAnimationFrame(() => {
      clipFrame = 0;
      viewer.setClip(clipUpdate);
      clipUpdate = {};
    });
  };
  $('clip').addEventListener('input', (e) => clip({ enabled: e.target.checked }));
  $('clip-at').addEventListener('input', (e) => clip({ fraction: Number(e.target.value) }));
  $('clip-flip').addEventListener('input', (e) => clip({ flip: e.target.checked }));
  for (const input of document.querySelectorAll('input[name="clip-axis"]')) input.addEventListener('change', (e) => clip({ axis: Number(e.target.value) }));
  $('show-cutters').onchange = (e) => viewer.setCuttersVisible(e.target.checked);
  $('color-regions').onchange = () => state.result && applyMetric(null);
  $('show-edges').onchange = (e) => viewer.setEdgesVisible(e.target.checked);
  $('fit').onclick = () => viewer.fitView();
  viewer.setCuttersVisible($('show-cutters').checked);

  $('export-vtk').onclick = () => exportMesh('vtk');
  $('export-vtu').onclick = () => exportMesh('vtu');
  $('export-json').onclick = () => download([reportJSON(state.result.mesh, state.inputs)], `${baseName()}-report.json`, 'application/json');
  $('export-csv').onclick = () => download([reportCSV(state.result.mesh.stats, state.metrics)], `${baseName()}-quality.csv`, 'text/csv');

  document.addEventListener('keydown', (e) => e.key === 'Escape' && state.result && histogram.select(null));

  // Files dropped anywhere on the page are loaded as cutters.
  let depth = 0;
  document.addEventListener('dragenter', (e) => {
    e.preventDefault();
    if (depth++ === 0) document.body.classList.add('dragging');
  });
  document.addEventListener('dragleave', () => {
    if (--depth === 0) document.body.classList.remove('dragging');
  });
  document.addEventListener('dragover', (e) => e.preventDefault());
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    document.body.classList.remove('dragging');
    if (e.dataTransfer?.files.length) loadFiles([...e.dataTransfer.files]);
  });
}

async function start() {
  setupControls();
  boxModeChanged();
  try {
    state.metrics = await worker.request('metrics');
  } catch (e) {
    showError(`The hexcut module could not be loaded: ${e.message}`);
    return;
  }
  state.metric = findMetric(state.metrics, 'scaled_jacobian');
  $('metric').replaceChildren(...state.metrics.map((m) => new Option(m.label, m.key, false, m === state.metric)));
  $('example').value = 'cylinder';
  await loadExample('cylinder');
}

// For the browser console and the tests.
window.hexcutApp = { worker, viewer, histogram, state, ready: start() };
