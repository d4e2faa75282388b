// The quality panel's text: counts of the cut, the check's verdict, and the paper-style table
// (Avg / Std Dev / Min / Max per metric) with the number of elements outside the acceptable range.
// Counts with thousands separators; other values with four decimals, or in exponent form when
// large or small (a double from 2^53 up is an integer too: an inverted hex's condition number
// of 3.7e34 is not a count).
export function formatValue(v) {
  if (typeof v !== 'number') return v ?? '';
  if (!Number.isFinite(v)) return String(v);
  if (Number.isSafeInteger(v)) return v.toLocaleString('en-US');
  return Math.abs(v) >= 1e4 || Math.abs(v) < 1e-3 ? v.toExponential(2) : v.toFixed(4);
}

function words(key) {
  const s = key.replace(/_/g, ' ');
  return s[0].toUpperCase() + s.slice(1);
}

function el(tag, props = {}, children = []) {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
}

// metrics: the core's metric table, whose order the table follows.
// result.report is the core's cut report (what `hexcut cut --json` prints).
export function renderStats(container, result, metrics) {
  const { stats, check, report } = result;
  const { grid, counts: cut } = report;
  // The mesh first, then how the cut got there; counts the core adds later go at the end.
  const order = ['hexes', 'nodes', 'grid_hexes', 'removed_hexes', 'buffer_hexes', 'moved_nodes', 'smoothed_nodes', 'relabelled_cells'];
  const keys = [...order.filter((k) => k in cut), ...Object.keys(cut).filter((k) => !order.includes(k))];
  const counts = [
    ...keys.map((k) => [words(k), cut[k]]),
    ['Grid', `${grid.cells.join('×')}, h ${formatValue(grid.cell_size)}`],
    ['Time', `${report.total_seconds.toFixed(2)} s`],
  ];
  const countGrid = el('div', { className: 'counts' }, counts.flatMap(([k, v]) => [el('span', { textContent: k }), el('span', { textContent: formatValue(v) })]));

  const verdict = check.valid
    ? el('p', { className: 'valid', textContent: 'Valid mesh: every check passed.' })
    : el('p', { className: 'invalid', textContent: `Invalid mesh: ${check.findings.map(findingText).join('; ')}` });

  const head = el('tr', {}, ['', 'Avg.', 'Std. Dev.', 'Min.', 'Max.', 'Outside'].map((t) => el('th', { textContent: t })));
  const rows = metrics.filter((m) => stats.metrics[m.key]).map((m) => {
    const s = stats.metrics[m.key];
    const range = `acceptable ${formatValue(m.acceptable[0] ?? -Infinity)} – ${formatValue(m.acceptable[1] ?? Infinity)}`;
    const outside = el('td', { textContent: formatValue(s.outside_acceptable ?? ''), title: range, className: s.outside_acceptable > 0 ? 'bad' : '' });
    return el('tr', { className: m.key === 'shape' || m.key === 'scaled_jacobian' ? 'paper' : '' }, [
      el('td', { textContent: m.shortLabel ?? m.label.replace(/ \(.*\)$/, ''), title: `${m.label}, ${range}` }),
      ...[s.average, s.std_dev, s.min, s.max].map((v) => el('td', { textContent: formatValue(v) })),
      outside,
    ]);
  });
  const table = el('table', {}, [el('thead', {}, [head]), el('tbody', {}, rows)]);
  const warnings = (result.warnings ?? []).map((w) => el('p', { className: 'warn', textContent: `⚠ ${w}` }));
  container.replaceChildren(countGrid, verdict, ...warnings, table);
}

function findingText(f) {
  return typeof f === 'string' ? f : f.message ?? JSON.stringify(f);
}
