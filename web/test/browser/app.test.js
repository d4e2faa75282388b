// The browser tool, built (dist/) and driven in headless Chromium.
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { MODELS_DIR, nonBackgroundPixels, REPO_DIR, session } from './harness.js';
import { nativeCut, nativeQuality, parseLegacyVTK, parseVTU } from './native.js';

const browser = session();
let page;
before(async () => {
  page = await browser.ready;
});
const downloads = mkdtempSync(join(tmpdir(), 'hexcut-downloads-'));
after(() => rmSync(downloads, { recursive: true, force: true }));

// The statistics the page shows for its current mesh.
const pageStats = () => page.evaluate(() => window.hexcutApp.state.result.mesh.stats);

async function runAndWait() {
  const before = await page.evaluate(() => window.hexcutApp.state.result);
  await page.getByTestId('run').click();
  await page.waitForFunction((old) => window.hexcutApp.state.result !== old && !window.hexcutApp.worker.busy, before);
}

test('the start page shows the paper block with the cylinder hole, cut', async () => {
  const stats = page.getByTestId('stats');
  await stats.locator('table').waitFor();
  const { count, total } = await nonBackgroundPixels(page, '[data-testid="viewer"]');
  assert.ok(count > 0.1 * total, `only ${count} of ${total} viewer pixels differ from the background`);
  assert.match(await stats.textContent(), /Valid mesh/);
  // The histogram is drawn (Chart.js canvas with non-zero bars).
  const bars = await page.evaluate(() => window.hexcutApp.histogram.hist.counts.reduce((a, b) => a + b, 0));
  assert.equal(bars, (await pageStats()).hexes);
});

test('the start example has the statistics of the native CLI for the same inputs', async () => {
  const inputs = await page.evaluate(() => window.hexcutApp.state.inputs);
  const native = nativeCut(join(MODELS_DIR, 'cylinder.glb'), inputs);
  const stats = await pageStats();
  assert.equal(stats.hexes, native.quality.hexes);
  // The wasm core computes the native bits (no libm in the metrics): the whole quality report
  // is the native one, bit for bit.
  assert.deepEqual(stats, native.quality);
  // The table shows them.
  const text = await page.getByTestId('stats').textContent();
  assert.ok(text.includes(stats.hexes.toLocaleString('en-US')));
  assert.ok(text.includes(stats.metrics.scaled_jacobian.min.toFixed(4)));
});

test('the boundary the viewer draws is the core\'s boundary, also when clipped', async () => {
  const counts = await page.evaluate(async () => {
    const { viewer, worker, state } = window.hexcutApp;
    const { positions, hexVerts, hexRegion } = state.result.mesh;
    const full = await worker.request('boundaryQuads', { mesh: { positions, hexVerts, hexRegion } });
    const unclipped = viewer.quadCount;
    const nextFrame = () => new Promise(requestAnimationFrame);
    document.getElementById('clip').click();
    await nextFrame();
    // The sub-mesh of the hexes the clipped view keeps, for the core to find its boundary.
    const kept = viewer.visibleHexes();
    const subVerts = [];
    for (let h = 0; h < kept.length; h++) if (kept[h]) subVerts.push(...hexVerts.subarray(8 * h, 8 * h + 8));
    const sub = await worker.request('boundaryQuads', {
      mesh: { positions, hexVerts: Int32Array.from(subVerts), hexRegion: new Int32Array(subVerts.length / 8) },
    });
    const clipped = viewer.quadCount;
    document.getElementById('clip').click();
    await nextFrame();
    return { core: full.quads.length / 4, unclipped, coreClipped: sub.quads.length / 4, clipped, kept: subVerts.length / 8, all: hexVerts.length / 8 };
  });
  assert.equal(counts.unclipped, counts.core);
  assert.equal(counts.clipped, counts.coreClipped);
  assert.ok(counts.kept > 0 && counts.kept < counts.all, `clip keeps ${counts.kept} of ${counts.all}`);
});

test('clicking a histogram bar highlights its elements in the view', async () => {
  await page.locator('#histogram-canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#histogram-canvas').boundingBox();
  const x = await page.evaluate(() => {
    const chart = window.hexcutApp.histogram.chart;
    const last = chart.getDatasetMeta(0).data.length - 1;
    return chart.getDatasetMeta(0).data[last].x; // the best bar: always populated
  });
  await page.mouse.click(box.x + x, box.y + box.height - 40);
  await page.waitForFunction(() => window.hexcutApp.viewer.selectedQuadCount > 0);
  assert.match(await page.locator('#selection-info').textContent(), /elements with scaled jacobian in .* highlighted/);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => window.hexcutApp.viewer.selectedQuadCount === 0);
});

test('uploading torus.glb and running gives the native hex count', async () => {
  await page.getByTestId('cutter-input').setInputFiles(join(MODELS_DIR, 'torus.glb'));
  await page.locator('#cutter-list li', { hasText: 'torus.glb' }).waitFor();
  assert.equal(await page.locator('#cutter-list li').count(), 1, 'the uploaded model replaces the example');
  await runAndWait();
  const inputs = await page.evaluate(() => window.hexcutApp.state.inputs);
  assert.deepEqual(inputs.cutters, ['torus.glb']);
  assert.equal(inputs.box, undefined, 'a model of its own is meshed around its bounding box');
  const native = nativeCut(join(MODELS_DIR, 'torus.glb'), inputs);
  assert.equal((await pageStats()).hexes, native.quality.hexes);
  assert.equal(await page.getByTestId('error').isHidden(), true);
});

test('a file that is not glTF shows the core\'s error and the page stays usable', async () => {
  await page.getByTestId('cutter-input').setInputFiles(join(MODELS_DIR, 'bad/not_gltf.glb'));
  const error = page.getByTestId('error');
  await error.waitFor();
  const text = await error.textContent();
  assert.match(text, /not_gltf\.glb/);
  assert.ok(text.length > 'not_gltf.glb: '.length + 10, `an error in words: "${text}"`);
  // Still usable: the torus loaded before is still listed and cuts.
  assert.equal(await page.locator('#cutter-list li').count(), 1);
  await runAndWait();
  assert.equal(await error.isHidden(), true);
});

test('the .vtk and .vtu downloads are valid files of the mesh shown', async () => {
  const stats = await pageStats();
  const nodes = await page.evaluate(() => window.hexcutApp.state.result.mesh.positions.length / 3);
  for (const [id, parse] of [
    ['export-vtk', parseLegacyVTK],
    ['export-vtu', parseVTU],
  ]) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId(id).click()]);
    assert.match(download.suggestedFilename(), new RegExp(`^torus-hex\\.${id.slice(-3)}$`));
    const file = join(downloads, download.suggestedFilename());
    await download.saveAs(file);
    const parsed = parse(readFileSync(file));
    assert.equal(parsed.cells, stats.hexes, id);
    assert.equal(parsed.points, nodes, id);
    if (id === 'export-vtk') assert.ok(parsed.allHexahedra, 'every cell is a VTK_HEXAHEDRON');
    // Read back by the native core: the same mesh, so the same quality.
    const back = nativeQuality(file);
    assert.equal(back.quality.hexes, stats.hexes, id);
    assert.equal(back.quality.metrics.scaled_jacobian.min, stats.metrics.scaled_jacobian.min, id);
  }
});

test('the report downloads: JSON with the inputs and the quality, CSV with one row per metric', async () => {
  const stats = await pageStats();
  const read = async (button) => {
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator(button).click()]);
    const file = join(downloads, download.suggestedFilename());
    await download.saveAs(file);
    return { name: download.suggestedFilename(), text: readFileSync(file, 'utf8') };
  };
  const json = await read('#export-json');
  assert.equal(json.name, 'torus-hex-report.json');
  const report = JSON.parse(json.text);
  assert.deepEqual(report.inputs.cutters, ['torus.glb']);
  assert.equal(report.quality.hexes, stats.hexes);
  assert.equal(report.counts.hexes, stats.hexes);
  assert.equal(report.check.valid, true);
  const csv = await read('#export-csv');
  const rows = csv.text.trim().split('\n').map((r) => r.split(','));
  assert.deepEqual(rows[0], ['metric', 'average', 'std_dev', 'min', 'max', 'acceptable_min', 'acceptable_max', 'outside_acceptable']);
  const sj = rows.find((r) => r[0] === 'scaled_jacobian');
  assert.equal(Number(sj[3]), stats.metrics.scaled_jacobian.min);
  assert.equal(Number(sj[7]), stats.metrics.scaled_jacobian.outside_acceptable);
  assert.equal(rows.length, 1 + Object.keys(stats.metrics).length);
});

test('cancel stops a long cut within a second and the page can cut again', async () => {
  await page.locator('#cells').fill('160');
  await page.getByTestId('run').click();
  await page.waitForFunction(() => window.hexcutApp.worker.busy);
  await page.waitForTimeout(300);
  const t0 = Date.now();
  await page.getByTestId('cancel').click();
  await page.waitForFunction(() => !window.hexcutApp.worker.busy && !document.querySelector('[data-testid="run"]').disabled);
  assert.ok(Date.now() - t0 < 1000, `cancel took ${Date.now() - t0} ms`);
  assert.match(await page.locator('#stage').textContent(), /cancelled/);
  await page.locator('#cells').fill('12');
  await runAndWait();
  assert.ok((await pageStats()).hexes > 0);
});

test('a cut too large for the browser is refused in words, and the page goes on', async () => {
  await page.locator('#cells').fill('4000');
  await page.getByTestId('run').click();
  const error = page.getByTestId('error');
  await error.waitFor();
  assert.match(await error.textContent(), /The cut failed: .{10,}/);
  await page.locator('#cells').fill('12');
  await runAndWait();
  assert.equal(await error.isHidden(), true);
});

test('a malformed request to the worker is refused in words, and the page goes on', async () => {
  // bytes: null is no file at all: the module's wrapper refuses it by name.
  const message = await page.evaluate(() =>
    window.hexcutApp.worker.request('cut', { params: { cutters: [{ name: 'x.glb', bytes: null }], cells: 4 } }).then(
      () => 'resolved',
      (e) => e.message,
    ),
  );
  assert.match(message, /x\.glb: expected the file's bytes/);
  await page.locator('#cells').fill('12');
  await runAndWait();
  assert.equal(await page.getByTestId('error').isHidden(), true);
});

test('a file dropped on the page is loaded as a cutter and shown', async () => {
  await page.evaluate(async () => {
    const bytes = await (await fetch('examples/models/cylinder.glb')).arrayBuffer();
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], 'dropped.glb'));
    document.querySelector('[data-testid="viewer"]').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  });
  await page.locator('#cutter-list li', { hasText: 'dropped.glb' }).waitFor();
  // The mesh of the earlier cutters is gone until the next Run; the cutters are drawn.
  assert.equal(await page.evaluate(() => window.hexcutApp.state.result), null);
  assert.equal(await page.locator('#show-cutters').isChecked(), true);
  const { count, total } = await nonBackgroundPixels(page, '[data-testid="viewer"]');
  assert.ok(count > 0.02 * total, `only ${count} of ${total} pixels show the cutters`);
});

test('the hollow sphere example lists its cavity, keeps the shell inside, as natively', async () => {
  await page.locator('#example').selectOption('hollow_sphere');
  await page.locator('#cutter-list li', { hasText: 'a cavity of it' }).waitFor();
  await runAndWait();
  const inputs = await page.evaluate(() => window.hexcutApp.state.inputs);
  assert.equal(inputs.keep, 'inside');
  const native = nativeCut(join(REPO_DIR, 'examples/models/hollow_sphere.glb'), inputs);
  assert.equal((await pageStats()).hexes, native.quality.hexes);
  // The shell: 7/8 of the sphere's 0.1792 less what the cells cut off, no hex in the cavity.
  const volume = Object.values(native.region_volumes).reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(volume / (0.875 * 0.1792063) - 1) < 0.03, `volume ${volume}`);
});

test('a sheet and a solid uploaded together cut into four regions, as natively', async () => {
  // After the hollow sphere example: the upload replaces it. The crossing curve gets a buffer
  // sheet per cutter (tests/test_crossing_cutters.cpp).
  const files = [join(MODELS_DIR, 'wavy_sheet.glb'), join(MODELS_DIR, 'sphere.glb')];
  await page.getByTestId('cutter-input').setInputFiles(files);
  await page.locator('#cutter-list li', { hasText: 'sphere.glb' }).waitFor();
  await page.locator('input[name="box-mode"][value="custom"] + span').click();
  await page.locator('#box').fill('-0.5 -0.5 -0.5 0.5 0.5 0.5');
  await page.locator('input[name="keep"][value="all"] + span').click();
  await page.locator('#cells').fill('20');
  await runAndWait();
  const inputs = await page.evaluate(() => window.hexcutApp.state.inputs);
  assert.deepEqual(inputs.cutters, ['wavy_sheet.glb', 'sphere.glb']);
  assert.deepEqual(inputs.box, [-0.5, -0.5, -0.5, 0.5, 0.5, 0.5]);
  const native = nativeCut(files, inputs);
  assert.equal(native.check.valid, true);
  assert.equal(native.check.regions, 4);
  assert.ok(native.quality.metrics.scaled_jacobian.min >= 0.6);
  assert.deepEqual(await pageStats(), native.quality);
});

test('an invalid cut is shown as invalid, with the warnings naming the pinch and the shallow contact', async () => {
  // The wavy sheet 0.11 cells below the box's top face, unsmoothed (wasm/test/cut.test.mjs),
  // alone: the files of the test before are removed.
  const listed = page.locator('#cutter-list li');
  while ((await listed.count()) > 0) await listed.first().getByRole('button', { name: 'Remove' }).click();
  await page.getByTestId('cutter-input').setInputFiles(join(MODELS_DIR, 'wavy_sheet.glb'));
  await page.locator('#cutter-list li', { hasText: 'wavy_sheet.glb' }).waitFor();
  await page.locator('input[name="box-mode"][value="custom"] + span').click();
  await page.locator('#box').fill('-0.652 -0.299 -0.399 0.718 0.266 0.104');
  await page.locator('input[name="keep"][value="all"] + span').click();
  await page.locator('#cells').fill('39');
  await page.locator('#smooth').fill('0');
  await runAndWait();
  const inputs = await page.evaluate(() => window.hexcutApp.state.inputs);
  const native = nativeCut([join(MODELS_DIR, 'wavy_sheet.glb')], inputs);
  assert.equal(native.check.valid, false);
  assert.deepEqual(await pageStats(), native.quality);
  const text = await page.getByTestId('stats').textContent();
  assert.match(text, /Invalid mesh: /);
  assert.match(text, /cutter 'wavy_sheet' comes within half a cell of the box without crossing it/);
  assert.match(text, /\d+ of the \d+ invalid hexes lie within 2 cells of where cutter 'wavy_sheet' and the box face z1 meet at a shallow angle/);
});

test('no console errors on the page', () => {
  assert.deepEqual(browser.errors, []);
});
