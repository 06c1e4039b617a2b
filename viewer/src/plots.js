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
    const series = [{ label: opts.xLabel || 't (s)' }];
    const scales = { x: { time: false, distr: opts.logX ? 3 : 1 } };
    const axes = [{ label: opts.xLabel || 't (s)' }];
    spec.series.forEach((s, i) => {
      data.push(s.values);
      series.push({ label: s.label, stroke: palette[i % palette.length], width: 1.5,
        scale: s.scale || 'y', spanGaps: true, points: { show: spec.t.length < 200 } });
    });
    (spec.lines || []).forEach((l, i) => {
      data.push(spec.t.map(() => l.value));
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
        label: sc === 'y' ? (spec.unit || '') : (named ? named.label : sc) });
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

  /// Moves every plot's time line to t (null: hidden).
  setTime(t) {
    this.time = t;
    this.placeCursors();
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
