// One benchmark case in headless Chromium, run in the web page's own worker (the path a user's
// cut takes), and its timings: the core's stages, the page's wall time of the cut request
// (with the transfers and the viewer's face neighbours) and of the .vtu export request.
//
//   node wasm/bench/browser.mjs [--case two_cylinders] [--cells 40] [--smooth K]
// Needs the built site: web/dist (`cd web && npm ci && npx vite build`, or web/build_and_test.sh),
// or HEXCUT_DIST_DIR. The server and browser are the web tests' (web/test/browser/harness.js).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import { MODELS_DIR, start } from '../../web/test/browser/harness.js';
import { BLOCK, CASES } from './cases.mjs';


const options = { case: 'two_cylinders', cells: 40 };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i += 2) {
  const [name, value] = [argv[i].replace(/^--/, ''), argv[i + 1]];
  if (!['case', 'cells', 'smooth'].includes(name) || value === undefined) {
    throw new Error(`usage: browser.mjs [--case NAME] [--cells N] [--smooth K] (got '${argv[i]}')`);
  }
  options[name] = name === 'case' ? value : Number(value);
}
const chosen = CASES[options.case];
if (!chosen) throw new Error(`--case: unknown case '${options.case}'`);

const params = { box: BLOCK, cells: options.cells, keep: chosen.keep };
if (options.smooth !== undefined) params.smooth = options.smooth;
const bytes = [...readFileSync(join(MODELS_DIR, chosen.file))];

const h = await start();
try {
  const page = await h.newPage();
  await page.goto(h.url);
  await page.evaluate(() => window.hexcutApp.ready);
  const r = await page.evaluate(
    async ({ params, name, bytes }) => {
      const { worker } = window.hexcutApp;
      const t0 = performance.now();
      const { mesh } = await worker.request('cut', { params: { ...params, cutters: [{ name, bytes: new Uint8Array(bytes) }] } });
      const cut = (performance.now() - t0) / 1000;
      // As the page's own export: the metrics' per-hex arrays under their keys.
      const fields = Object.fromEntries(window.hexcutApp.state.metrics.map((m) => [m.key, mesh.quality[m.field]]));
      const t1 = performance.now();
      const chunks = await worker.request('exportMesh', {
        mesh: { positions: mesh.positions, hexVerts: mesh.hexVerts, hexRegion: mesh.hexRegion },
        format: 'vtu',
        fields,
      });
      const exportSeconds = (performance.now() - t1) / 1000;
      return { report: mesh.report, cut, exportSeconds, vtuBytes: chunks.reduce((sum, c) => sum + c.length, 0), agent: navigator.userAgent };
    },
    { params, name: chosen.file, bytes },
  );
  const { counts, timings, valid, options: used } = r.report;
  console.log(`${r.agent.match(/Chrome\/[\d.]+/)?.[0] ?? 'Chromium'}, page worker: ${options.case} (keep ${chosen.keep}), ` +
    `${options.cells} cells, smooth ${used.smooth}: ${counts.hexes} hexes of ${counts.grid_hexes}, ${valid ? 'valid' : 'INVALID'}`);
  for (const t of timings) console.log(`  ${t.stage.padEnd(9)} ${t.seconds.toFixed(3)} s`);
  const core = timings.reduce((s, t) => s + t.seconds, 0);
  console.log(`  core stages      ${core.toFixed(3)} s`);
  console.log(`  cut request      ${r.cut.toFixed(3)} s (page wall time: loading, stages, per-hex quality, transfers, face neighbours)`);
  console.log(`  export request   ${r.exportSeconds.toFixed(3)} s (.vtu of ${r.vtuBytes} bytes with the quality fields)`);
  if (h.errors.length > 0) throw new Error(`page errors:\n${h.errors.join('\n')}`);
} finally {
  await h.close();
}
