// Linked uPlot charts: zoom (drag) shared along t, a cursor line at the animation's time, a
// click sets the time. Used by the run, report and sweep pages.
import uPlot from 'uplot';
import uPlotCss from 'uplot/dist/uPlot.min.css';

export const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b',
  '#e377c2', '#17becf', '#7f7f7f', '#bcbd22', '#393b79', '#637939'];

let styled = false;
export function addStyle(css) {
  const s = document.createElement('style');
  s.textContent = css;
  document.head.appendChild(s);
}
export function ensureStyle() {
  if (styled) return;
  styled = true;
  addStyle(uPlotCss);
  addStyle(`
body { font: 14px/1.4 system-ui, sans-serif; margin: 0 1.5em 2em; color: #222; background: #fff; }
h1 { font-size: 1.4em; margin: .6em 0 .1em; } h2 { font-size: 1.15em; margin: 1.2em 0 .4em; }
.ff-sub { color: #555; margin-bottom: .8em; }
.ff-controls { display: flex; gap: .6em; align-items: center; flex-wrap: wrap; margin: .4em 0; }
.ff-controls input[type=range] { flex: 1; min-width: 200px; }
.ff-plot { margin: .3em 0 .8em; position: relative; }
.ff-plot .ff-cursor { position: absolute; top: 0; bottom: 0; width: 0; border-left: 2px solid #e4007c; pointer-events: none; }
.ff-grid { display: grid; grid-template-columns: minmax(360px, 1fr) minmax(360px, 1.2fr); gap: 1.2em; }
.ff-grid > * { min-width: 0; }
#ff-anim { display: block; width: 100%; height: auto; }
@media (max-width: 900px) { .ff-grid { grid-template-columns: 1fr; } }
table.ff-table { border-collapse: collapse; font-size: 13px; }
.ff-scroll { overflow-x: auto; max-width: 100%; }
table.ff-table td, table.ff-table th { border: 1px solid #ddd; padding: 2px 8px; text-align: left; }
table.ff-table th { background: #f3f3f3; cursor: pointer; user-select: none; }
pre.ff-pre { background: #f7f7f7; border: 1px solid #ddd; padding: .6em; overflow: auto; max-height: 30em; font-size: 12px; }
.ff-legend-note { color: #666; font-size: 12px; }
button { font: inherit; padding: 2px 10px; }
`);
}

/// The unit a plot shows a quantity in: positions and errors in mm, angles in deg, the rest as
/// given; a plot without a unit takes it from its title's suffix (a metric's name: _m, _rad, _N).
/// Returns {unit, factor}: the values are multiplied by factor.
export function displayUnit(unit, title) {
  let u = unit || '';
  if (!u && title) {
    const m = /_(m|rad|N|s|J|Nm)$/.exec(title);
    if (m) u = m[1] === 'Nm' ? 'N m' : m[1];
  }
  if (u === 'm') return { unit: 'mm', factor: 1e3 };
  if (u === 'rad') return { unit: 'deg', factor: 180 / Math.PI };
  return { unit: u, factor: 1 };
}

/// Tick labels with the fewest decimals that keep every label of the axis distinct and each
/// within 1e-6 of the tick spacing of its value (0.25 never prints as 0.3).
export function distinctLabels(splits) {
  const vals = splits.filter(v => v != null);
  let step = Infinity;
  for (let i = 1; i < vals.length; ++i) step = Math.min(step, Math.abs(vals[i] - vals[i - 1]) || Infinity);
  if (!Number.isFinite(step)) step = Math.abs(vals[0] || 1);
  for (let d = 0; d <= 12; ++d) {
    const labels = splits.map(v => (v == null ? '' : (Math.abs(v) < 1e-9 * step ? 0 : v).toFixed(d)));
    const exact = splits.every((v, i) => v == null || Math.abs(Number(labels[i]) - v) <= 1e-6 * step);
    if (exact && new Set(labels).size === labels.length) return labels;
  }
  return splits.map(v => (v == null ? '' : v.toPrecision(12)));
}

/// Indices j of the series (arrays) that coincide on screen with an earlier one on the same
/// scale: every finite pair within 1 % of the scale's range.
export function coincidingSeries(values, scaleOf) {
  const range = {};
  values.forEach((v, i) => {
    const r = range[scaleOf[i]] || (range[scaleOf[i]] = [Infinity, -Infinity]);
    for (const x of v) if (Number.isFinite(x)) { r[0] = Math.min(r[0], x); r[1] = Math.max(r[1], x); }
  });
  // each series on its own scale's range, 0..1
  const norm = values.map((v, i) => {
    const [lo, hi] = range[scaleOf[i]];
    const w = hi > lo ? hi - lo : 1;
    return { lo, w };
  });
  const out = new Set();
  for (let j = 1; j < values.length; ++j) {
    for (let i = 0; i < j; ++i) {
      let same = true, any = false;
      const a = values[i], b = values[j];
      for (let k = 0; k < a.length && same; ++k) {
        if (!Number.isFinite(a[k]) || !Number.isFinite(b[k])) continue;
        any = true;
        same = Math.abs((a[k] - norm[i].lo) / norm[i].w - (b[k] - norm[j].lo) / norm[j].w) < 0.01;
      }
      if (same && any) { out.add(j); break; }
    }
  }
  return out;
}

// the supervisor's phases (sim/supervisor.hpp), as bands behind the plots
export const phaseColours = { approach: '#9ecae1', ramp: '#fdae6b', track: '#a1d99b', brake: '#fc9272',
  retract: '#bcbddc', hold: '#d9d9d9', stop: '#e34a33' };

/// A group of plots sharing the t axis. onPick(t): a click on a plot at time t. Each plot is as
/// wide as its container (a ResizeObserver follows the window), never wider.
export class PlotGroup {
  constructor(onPick) {
    this.plots = [];
    this.onPick = onPick;
    this.syncing = false;
    this.time = null;
  }

  /// spec: {id, title, unit, t, series: [{label, values, scale}], lines: [{label, value}]}
  add(parent, spec, opts = {}) {
    const div = document.createElement('div');
    div.className = 'ff-plot';
    div.id = 'plot-' + spec.id;
    div.dataset.series = String(spec.series.length + (spec.lines || []).length);
    parent.appendChild(div);
    const fit = () => Math.max(240, (div.clientWidth || opts.width || 800) - 10);
    const width = fit();
    const data = [spec.t];
    const shown = displayUnit(spec.unit, spec.title);
    const scaled = v => (shown.factor === 1 ? v : v.map(x => (x == null ? x : x * shown.factor)));
    const series = [{ label: opts.xLabel || 't (s)' }];
    const scales = { x: { time: false, distr: opts.logX ? 3 : 1 } };
    const axes = [{ label: opts.xLabel || 't (s)', values: (u, splits) => distinctLabels(splits) }];
    const values = spec.series.map(s => ((s.scale || 'y') === 'y' ? scaled(s.values) : s.values));
    // a series that coincides with an earlier one is dashed and marked, so both stay visible
    const twins = coincidingSeries(values, spec.series.map(s => s.scale || 'y'));
    spec.series.forEach((s, i) => {
      data.push(values[i]);
      const colour = palette[i % palette.length];
      const twin = twins.has(i);
      const n = spec.t.length, every = Math.max(1, Math.floor(n / 16));
      const marks = twin ? Array.from({ length: Math.ceil(n / every) }, (_, k) => Math.min(n - 1, k * every + Math.floor(every / 2))) : null;
      series.push({ label: s.label, stroke: colour, width: twin ? 2.5 : 1.5, dash: twin ? [10, 6] : undefined,
        scale: s.scale || 'y', spanGaps: true,
        points: twin ? { show: true, size: 7, stroke: colour, fill: '#fff', filter: () => marks } : { show: n < 200 } });
    });
    (spec.lines || []).forEach((l, i) => {
      data.push(spec.t.map(() => l.value * shown.factor));
      series.push({ label: l.label, stroke: ['#444', '#d62728', '#ff7f0e', '#999'][i % 4],
        width: 1, dash: [6, 4], scale: 'y', points: { show: false } });
    });
    // one y axis per scale: the first on the left, the others on the right
    const scaleList = [];
    series.slice(1).forEach(s => { if (!scaleList.includes(s.scale)) scaleList.push(s.scale); });
    scaleList.forEach((sc, k) => {
      scales[sc] = { auto: true };
      const named = spec.series.find(s => (s.scale || 'y') === sc);
      axes.push({ scale: sc, side: k === 0 ? 3 : 1, grid: { show: k === 0 },
        values: (u, splits) => distinctLabels(splits),
        label: sc === 'y' ? shown.unit : (named ? named.label : sc) });
    });
    const group = this;
    const u = new uPlot({
      title: spec.title,
      width,
      height: opts.height || 200,
      series,
      scales,
      axes,
      cursor: { sync: { key: opts.syncKey || 'ff' }, drag: { x: true, y: false } },
      legend: { live: true },
      hooks: {
        // without the mouse over a plot its legend shows the values at the animation's time
        setCursor: [self => { if (self.cursor.idx == null && group.time !== null) group.legendAt(self); }],
        drawClear: [self => group.drawBands(self, opts.bands)],
        setScale: [(self, key) => {
          if (key !== 'x' || group.syncing) return;
          group.syncing = true;
          const { min, max } = self.scales.x;
          for (const p of group.plots) if (p.u !== self) p.u.setScale('x', { min, max });
          group.syncing = false;
          group.placeCursors();
        }],
      },
    }, data, div);
    const line = document.createElement('div');
    line.className = 'ff-cursor';
    u.over.appendChild(line);
    u.over.addEventListener('click', () => {
      if (u.select.width > 2 || !group.onPick) return;
      const t = u.posToVal(u.cursor.left, 'x');
      if (Number.isFinite(t)) group.onPick(t);
    });
    const entry = { u, line, spec, div };
    if (typeof ResizeObserver !== 'undefined') {
      new ResizeObserver(() => {
        const w = fit();
        if (w !== u.width) { u.setSize({ width: w, height: u.height }); group.placeCursors(); }
      }).observe(div);
    }
    this.plots.push(entry);
    this.placeCursors();
    return entry;
  }

  /// Moves every plot's time line to t (null: hidden); the legends show the values there.
  setTime(t) {
    this.time = t;
    this.placeCursors();
    for (const p of this.plots) if (p.u.cursor.idx == null) this.legendAt(p.u);
  }

  /// The legend of plot u at the row nearest to the group's time.
  legendAt(u) {
    const t = u.data[0];
    if (this.time === null || !t.length) return;
    let lo = 0, hi = t.length - 1;
    while (lo < hi) { const m = (lo + hi) >> 1; if (t[m] < this.time) lo = m + 1; else hi = m; }
    if (lo > 0 && Math.abs(t[lo - 1] - this.time) < Math.abs(t[lo] - this.time)) lo -= 1;
    u.setLegend({ idx: lo }, false);
  }

  /// bands: {runs: [[t0, t1, phase]...], names: [...]}: coloured bands behind the plot.
  drawBands(u, bands) {
    if (!bands || !bands.runs.length) return;
    const ctx = u.ctx, { top, height } = u.bbox;
    ctx.save();
    ctx.globalAlpha = 0.28;
    for (const [t0, t1, ph] of bands.runs) {
      const colour = phaseColours[bands.names[ph]];
      if (!colour) continue;
      const x0 = u.valToPos(t0, 'x', true), x1 = u.valToPos(t1, 'x', true);
      const l = Math.max(u.bbox.left, Math.min(x0, x1)), r = Math.min(u.bbox.left + u.bbox.width, Math.max(x0, x1));
      if (r <= l) continue;
      ctx.fillStyle = colour;
      ctx.fillRect(l, top, r - l, height);
    }
    ctx.restore();
  }

  placeCursors() {
    for (const p of this.plots) {
      if (this.time === null) { p.line.style.display = 'none'; continue; }
      const x = p.u.valToPos(this.time, 'x');
      const inside = x >= 0 && x <= p.u.over.clientWidth;
      p.line.style.display = inside ? 'block' : 'none';
      p.line.style.left = x + 'px';
    }
  }

  /// Zooms every plot to [min, max] along t.
  zoom(min, max) {
    if (this.plots.length) this.plots[0].u.setScale('x', { min, max });
  }

  reset() {
    for (const p of this.plots) {
      const t = p.spec.t;
      if (t.length) { this.zoom(t[0], t[t.length - 1]); break; }
    }
  }
}

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') e.textContent = v;
    else if (k === 'on') for (const [ev, f] of Object.entries(v)) e.addEventListener(ev, f);
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c) e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  return e;
}

/// A table whose columns sort on a click on their header (numbers numerically).
export function sortableTable(header, rows, opts = {}) {
  const table = el('table', { class: 'ff-table', id: opts.id || '' });
  const thead = el('thead');
  const tr = el('tr');
  const tbody = el('tbody');
  let sortCol = -1, asc = true;
  const render = () => {
    tbody.textContent = '';
    for (const r of rows) {
      const row = el('tr');
      r.forEach((c, i) => {
        const td = el('td');
        if (opts.cell) opts.cell(td, c, i, r); else td.textContent = c;
        row.appendChild(td);
      });
      tbody.appendChild(row);
    }
  };
  header.forEach((h, i) => {
    const th = el('th', { text: h, title: 'sort' });
    th.addEventListener('click', () => {
      asc = sortCol === i ? !asc : true;
      sortCol = i;
      const num = rows.every(r => r[i] === '' || !isNaN(Number(r[i])));
      rows.sort((a, b) => {
        const x = num ? Number(a[i]) : a[i], y = num ? Number(b[i]) : b[i];
        return (x < y ? -1 : x > y ? 1 : 0) * (asc ? 1 : -1);
      });
      for (const t of tr.children) t.textContent = t.textContent.replace(/ [▲▼]$/, '');
      th.textContent = h + (asc ? ' ▲' : ' ▼');
      render();
    });
    tr.appendChild(th);
  });
  thead.appendChild(tr);
  table.appendChild(thead);
  table.appendChild(tbody);
  render();
  return table;
}
