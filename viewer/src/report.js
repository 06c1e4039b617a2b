// The report of `reproduce huang2003` (every environment on one plot, toggled from the legend,
// a zoom into the pulse, links to each run's page) and the page of a sweep (sortable results,
// interactive margin plots).
import { PlotGroup, el, ensureStyle, sortableTable } from './plots.js';

function figures(root, data, opts) {
  const group = new PlotGroup(null);
  const bar = el('div', { class: 'ff-controls' });
  root.appendChild(bar);
  bar.appendChild(el('span', { class: 'ff-legend-note', text: 'click a legend entry to hide or show it; drag to zoom' }));
  bar.appendChild(el('button', { id: 'ff-zoom-reset', text: 'full range', on: { click: () => group.reset() } }));
  if (data.pulse) {
    bar.appendChild(el('button', { id: 'ff-zoom-pulse', text: `zoom into the pulse (t = ${data.pulse[0]} s)`,
      on: { click: () => { const w = Math.max(0.2, 3 * (data.pulse[1] - data.pulse[0])); group.zoom(data.pulse[0] - w, data.pulse[1] + 2 * w); } } }));
  }
  const width = root.clientWidth || 900;
  for (const f of data.figures) {
    group.add(root, f, { width, height: 260, xLabel: f.x_label, syncKey: f.sync || 'ff', logX: !!f.log_x });
  }
  return group;
}

export function report(data) {
  ensureStyle();
  const root = document.getElementById('ff-root');
  root.appendChild(el('h1', { text: data.title }));
  root.appendChild(el('div', { class: 'ff-sub', text: data.subtitle || '' }));
  if (data.summary) root.appendChild(el('pre', { class: 'ff-pre', id: 'ff-summary', text: data.summary }));
  if (data.markdown) {
    root.appendChild(el('p', {}, 'The full report with every table: ', el('a', { href: data.markdown, text: data.markdown })));
  }
  root.appendChild(el('h2', { text: 'Figures' }));
  const group = figures(root, data);
  if (data.runs && data.runs.length) {
    root.appendChild(el('h2', { text: 'Runs' }));
    root.appendChild(sortableTable(['run', 'controller', 'environment', 'direction', 'page'],
      data.runs.map(r => [r.name, r.controller, r.environment, r.direction, r.href || '']), {
        id: 'ff-runs',
        cell: (td, c, i) => {
          if (i === 4 && c) td.appendChild(el('a', { href: c, text: 'viewer' }));
          else if (i === 4) td.textContent = '-';
          else td.textContent = c;
        },
      }));
  }
  window.ffPage = { kind: 'report', plots: group.plots.map(p => ({ id: p.spec.id, series: p.u.series.length - 1 })) };
}

export function sweep(data) {
  ensureStyle();
  const root = document.getElementById('ff-root');
  root.appendChild(el('h1', { text: data.title }));
  root.appendChild(el('div', { class: 'ff-sub', text: data.subtitle || '' }));
  let group = { plots: [] };
  if (data.figures && data.figures.length) {
    root.appendChild(el('h2', { text: 'Figures' }));
    group = figures(root, data);
  }
  root.appendChild(el('h2', { text: `Results (${data.rows.length} runs; click a header to sort)` }));
  // one column per axis and metric: wider than the window, so it scrolls in its own box
  root.appendChild(el('div', { class: 'ff-scroll' }, sortableTable(data.header, data.rows, { id: 'ff-results' })));
  window.ffPage = { kind: 'sweep', rows: data.rows.length,
    plots: group.plots.map(p => ({ id: p.spec.id, series: p.u.series.length - 1 })) };
}
