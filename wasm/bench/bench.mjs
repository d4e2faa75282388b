// The benchmark of examples/bench/hexcut_bench.cpp through the JS API under Node: the same
// cases, resolutions and table, each run in a fresh Node process. With --native-bench PATH
// (the native hexcut_bench) each row is also run natively just before, and the native table
// and the wasm/native time ratios of those pairs are printed too: the shared machine's speed
// drifts over minutes, so the two runs of a ratio are made back to back.
//
//   node wasm/bench/bench.mjs [--cells 20,40,80] [--cases NAME,...] [--box X0,...,Z1]
//                             [--smooth K] [--json] [--native-bench PATH]
// --json prints the runs as an array, or {native, wasm} with --native-bench.
// HEXCUT_WASM_DIR: the module to run (default build-wasm/wasm).
//
// Stages as natively: the core's timings (wall clock), export = toVTKChunks('vtu') with the
// quality fields, as the page exports. CPU seconds are split at the progress reports
// (process.cpuUsage).
// Memory: the wasm heap's size after the run (it only grows, so it is the heap's peak).
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { model, wasmDir } from '../test/helpers.mjs';
import { BLOCK, CASES } from './cases.mjs';

const STAGES = ['classify', 'label', 'move', 'buffer', 'smooth', 'check', 'export'];

// --smooth unset: the core's default number of sweeps (reported back in each run's options).
function parseArgs(argv) {
  const a = { cells: [20, 40, 80], cases: Object.keys(CASES), box: BLOCK };
  for (let i = 0; i < argv.length; i++) {
    const value = () => {
      if (i + 1 >= argv.length) throw new Error(`${argv[i]} needs a value`);
      return argv[++i];
    };
    const numbers = (text) => text.split(',').map(Number);
    switch (argv[i]) {
      case '--cells': a.cells = numbers(value()); break;
      case '--cases': a.cases = value().split(','); break;
      case '--box': a.box = numbers(value()); break;
      case '--smooth': a.smooth = Number(value()); break;
      case '--json': a.json = true; break;
      case '--native-bench': a.nativeBench = value(); break;
      case '--one': a.one = value(); break;
      default: throw new Error(`unknown option '${argv[i]}'`);
    }
  }
  for (const c of a.cases) if (!CASES[c]) throw new Error(`--cases: unknown case '${c}'`);
  if (a.box.length !== 6 || !a.box.every(Number.isFinite)) throw new Error('--box: expected six numbers');
  if (!a.cells.every((n) => Number.isInteger(n) && n > 0)) throw new Error('--cells: expected positive whole numbers');
  if (a.smooth !== undefined && !(Number.isInteger(a.smooth) && a.smooth >= 0)) throw new Error('--smooth: expected a whole number of sweeps');
  return a;
}

const cpuSeconds = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1e6;
};

// A module instance whose memory we can see: the glue keeps it to itself.
async function loadHexcut() {
  const bytes = readFileSync(join(wasmDir, 'hexcut.wasm'));
  let memory;
  const { default: createHexcut } = await import(pathToFileURL(join(wasmDir, 'hexcut.js')).href);
  const hexcut = await createHexcut({
    instantiateWasm(imports, receive) {
      WebAssembly.instantiate(bytes, imports).then(({ instance, module }) => {
        memory = Object.values(instance.exports).find((e) => e instanceof WebAssembly.Memory);
        receive(instance, module);
      });
      return {};
    },
  });
  return { hexcut, heapBytes: () => memory.buffer.byteLength };
}

// One cut in this process: its record, with the fields of the native benchmark's.
async function runOne(name, cells, smooth, box) {
  const { hexcut, heapBytes } = await loadHexcut();
  const { file, keep } = CASES[name];
  const cpu = {};
  let stage = null;
  let stageStart = cpuSeconds();
  const enter = (next) => {
    if (next === stage) return;
    const now = cpuSeconds();
    if (stage !== null) cpu[stage] = (cpu[stage] ?? 0) + now - stageStart;
    stage = next;
    stageStart = now;
  };
  const start = performance.now();
  const mesh = hexcut.cut({ cutters: [{ name: file, bytes: model(file) }], box, cells, keep, smooth }, (s) => {
    enter(s);
    return true;
  });
  enter('export');
  const exportStart = performance.now();
  const fields = Object.fromEntries(hexcut.metrics.map((m) => [m.key, mesh.quality[m.field]]));
  const vtuBytes = hexcut.toVTKChunks(mesh, 'vtu', { fields }).reduce((sum, c) => sum + c.length, 0);
  const exportSeconds = (performance.now() - exportStart) / 1000;
  enter(null);
  delete cpu.done;

  const { report } = mesh;
  const stages = Object.fromEntries(report.timings.map((t) => [t.stage, t.seconds]));
  stages.export = exportSeconds;
  const total = Object.values(stages).reduce((s, t) => s + t, 0);
  const gridHexes = report.counts.grid_hexes;
  const peak = heapBytes();
  return {
    case: name,
    keep,
    cells,
    smooth: report.options.smooth,
    grid: report.grid.cells,
    grid_hexes: gridHexes,
    hexes: report.counts.hexes,
    nodes: report.counts.nodes,
    valid: report.valid,
    vtu_bytes: vtuBytes,
    stages,
    total_seconds: total,
    cpu_stages: cpu,
    cpu_seconds: Object.values(cpu).reduce((s, t) => s + t, 0),
    wall_seconds: (performance.now() - start) / 1000,
    hexes_per_second: gridHexes / total,
    peak_bytes: peak,
    bytes_per_hex: peak / gridHexes,
    node_max_rss_bytes: process.resourceUsage().maxRSS * 1024,
  };
}

// One run in a fresh process of `command` (node with this script, or the native benchmark).
function runChild(command, script, name, cells, smooth, box) {
  const args = [...script, '--one', name, '--cells', String(cells), '--box', box.join(',')];
  if (smooth !== undefined) args.push('--smooth', String(smooth));
  const r = spawnSync(command, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
  if (r.status !== 0) throw new Error(`${name} at ${cells} cells failed (${command}):\n${r.stderr}`);
  return JSON.parse(r.stdout);
}

const pad = (text, width, left = false) => (left ? String(text).padEnd(width) : String(text).padStart(width));
const fixed = (x, digits) => x.toFixed(digits);

// The native benchmark's table, column for column.
function printTable(runs, footer) {
  const head = [pad('case', 14, true), pad('keep', 7, true), pad('cells', 5), pad('smooth', 6), pad('grid hex', 9), pad('hexes', 9),
    ...STAGES.map((s) => pad(s, 8)), pad('total s', 8), pad('cpu s', 8), pad('Mhex/s', 8), pad('peak MB', 8), pad('B/hex', 7)];
  console.log(head.join(' '));
  for (const r of runs) {
    const row = [pad(r.case, 14, true), pad(r.keep, 7, true), pad(r.cells, 5), pad(r.smooth, 6), pad(r.grid_hexes, 9), pad(r.hexes, 9),
      ...STAGES.map((s) => pad(fixed(r.stages[s] ?? 0, 3), 8)), pad(fixed(r.total_seconds, 3), 8), pad(fixed(r.cpu_seconds, 3), 8),
      pad(fixed(r.hexes_per_second / 1e6, 3), 8), pad(fixed(r.peak_bytes / 1e6, 1), 8), pad(fixed(r.bytes_per_hex, 0), 7)];
    console.log(row.join(' ') + (r.valid ? '' : '  INVALID'));
  }
  console.log(footer);
}

// wasm/native time per row (native[i] ran just before runs[i]) and their geometric means.
function printRatios(runs, native) {
  const logs = { wall: [], cpu: [] };
  runs.forEach((r, i) => {
    const n = native[i];
    const wall = r.total_seconds / n.total_seconds;
    const cpu = r.cpu_seconds / n.cpu_seconds;
    logs.wall.push(Math.log(wall));
    logs.cpu.push(Math.log(cpu));
    console.log(`wasm/native ${pad(r.case, 14, true)} ${pad(r.cells, 4)} cells smooth ${pad(r.smooth, 2)}: ` +
      `total ${fixed(wall, 2)}x, cpu ${fixed(cpu, 2)}x`);
  });
  const mean = (xs) => Math.exp(xs.reduce((s, x) => s + x, 0) / xs.length);
  if (logs.wall.length > 0) {
    console.log(`wasm/native geometric mean over ${logs.wall.length} runs: total ${fixed(mean(logs.wall), 2)}x, ` +
      `cpu ${fixed(mean(logs.cpu), 2)}x`);
  }
}

const args = parseArgs(process.argv.slice(2));
if (args.one) {
  console.log(JSON.stringify(await runOne(args.one, args.cells[0], args.smooth, args.box)));
} else {
  const runs = [];
  const native = [];
  const self = fileURLToPath(import.meta.url);
  const smooths = args.smooth === 0 ? [0] : [args.smooth, 0];
  for (const name of args.cases) {
    for (const cells of args.cells) {
      for (const smooth of smooths) {
        if (args.nativeBench) native.push(runChild(args.nativeBench, [], name, cells, smooth, args.box));
        runs.push(runChild(process.execPath, [self], name, cells, smooth, args.box));
      }
    }
  }
  if (args.json) {
    console.log(JSON.stringify(args.nativeBench ? { native, wasm: runs } : runs, null, 2));
  } else {
    if (args.nativeBench) {
      console.log('== native');
      printTable(native, '(native, 1 thread; hex = grid cell; peak = VmHWM; one process per row)');
      console.log(`\n== wasm under Node ${process.version}`);
    }
    printTable(runs, '(wasm under Node; hex = grid cell; peak = the wasm heap; one process per row)');
  }
  if (args.nativeBench) {
    console.log('\n(each wasm row ran right after its native twin)');
    printRatios(runs, native);
  }
}
