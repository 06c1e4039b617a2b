// The page of one run: the animated arm and workpiece (2-D canvas or three.js), the linked
// plots, the metrics and the scenario file. The C++ side gives every link frame per displayed
// sample, so nothing here computes kinematics.
import { PlotGroup, el, ensureStyle, phaseColours, sortableTable } from './plots.js';
import { makeScene2d } from './scene2d.js';
import { makeScene3d } from './scene3d.js';


export function run(data) {
  ensureStyle();
  const root = document.getElementById('ff-root');
  const a = data.anim;
  root.appendChild(el('h1', { text: data.title }));
  root.appendChild(el('div', { class: 'ff-sub', text:
    `${data.controller} controller, ${data.contact} contact, ${data.rows} samples` +
    (data.space === 3 ? ' (3-D: drag to orbit, scroll to zoom)' : '') }));
  const grid = el('div', { class: 'ff-grid' });
  const left = el('div');
  const right = el('div', { id: 'ff-plots' });
  grid.appendChild(left);
  grid.appendChild(right);
  root.appendChild(grid);

  const play = el('button', { id: 'ff-play', text: '▶ play' });
  const speed = el('select', { id: 'ff-speed', title: 'playback speed' });
  for (const s of [0.1, 0.25, 0.5, 1, 2, 5]) {
    const o = el('option', { value: String(s), text: s + '×' });
    if (s === 1) o.selected = true;
    speed.appendChild(o);
  }
  const slider = el('input', { id: 'ff-time', type: 'range', min: '0', max: String(a.t.length - 1), value: '0', step: '1' });
  const label = el('span', { id: 'ff-time-label', text: 't = 0.000 s' });
  const sceneBox = el('div', { id: 'ff-scene' });
  left.appendChild(sceneBox);
  left.appendChild(el('div', { class: 'ff-controls' }, play, speed, slider, label));
  left.appendChild(el('div', { class: 'ff-legend-note', text:
    'tool path coloured by the normal force: grey no contact, blue f_min, green f_dm, red f_max; ' +
    'arrow: contact force on the tool' + (data.space === 3 ? ' (beside it, its length scaled to stay readable)' : '') +
    '; dashed: reference path' }));

  const width = Math.min(640, Math.max(360, left.clientWidth || 560));
  const view3d = el('div', { class: 'ff-controls', id: 'ff-view3d' });
  if (data.space === 3) left.insertBefore(view3d, left.children[2]);  // below play and the slider
  const scene = data.space === 3 ? makeScene3d(sceneBox, data, width, Math.round(width * 0.8), view3d)
    : makeScene2d(sceneBox, data, width, Math.round(width * 0.8));

  let frame = 0;
  const group = new PlotGroup(t => { setFrame(frameAt(t)); });
  const frameAt = t => {
    let lo = 0, hi = a.t.length - 1;
    while (lo < hi) { const m = (lo + hi) >> 1; if (a.t[m] < t) lo = m + 1; else hi = m; }
    if (lo > 0 && Math.abs(a.t[lo - 1] - t) < Math.abs(a.t[lo] - t)) lo -= 1;
    return lo;
  };
  function setFrame(k) {
    frame = Math.max(0, Math.min(a.t.length - 1, k));
    slider.value = String(frame);
    label.textContent = `t = ${a.t[frame].toFixed(3)} s`;
    scene.draw(frame);
    group.setTime(a.t[frame]);
  }
  slider.addEventListener('input', () => setFrame(Number(slider.value)));

  let playing = false, last = 0, simTime = 0;
  const tick = now => {
    if (!playing) return;
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    simTime += dt * Number(speed.value);
    if (simTime >= a.t[a.t.length - 1]) { simTime = a.t[a.t.length - 1]; playing = false; play.textContent = '▶ play'; }
    setFrame(frameAt(simTime));
    if (playing) requestAnimationFrame(tick);
  };
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? '❚❚ pause' : '▶ play';
    if (playing) {
      if (frame >= a.t.length - 1) frame = 0;
      simTime = a.t[frame];
      last = performance.now();
      requestAnimationFrame(tick);
    }
  });

  const zoomBar = el('div', { class: 'ff-controls' });
  right.appendChild(zoomBar);
  zoomBar.appendChild(el('span', { class: 'ff-legend-note', text: 'drag on a plot to zoom, click to set the time' }));
  zoomBar.appendChild(el('button', { id: 'ff-zoom-reset', text: 'full range', on: { click: () => group.reset() } }));
  for (const [i, d] of (data.disturbances || []).entries()) {
    zoomBar.appendChild(el('button', { class: 'ff-zoom-pulse', text: `pulse ${i + 1} (t = ${d[0]} s)`,
      on: { click: () => { const w = Math.max(0.2, 3 * (d[1] - d[0])); group.zoom(d[0] - w, d[1] + 2 * w); } } }));
  }
  const pw = right.clientWidth || 700;
  // the supervisor's phases: bands on the time axis, with their legend
  const bands = data.phases && data.phases.length ? { runs: data.phases, names: data.phase_names } : null;
  if (bands) {
    const legend = el('div', { class: 'ff-controls ff-legend-note', id: 'ff-phases' }, 'task phases:');
    const seen = new Set(bands.runs.map(r => bands.names[r[2]]));
    for (const name of bands.names) {
      if (!seen.has(name) || !phaseColours[name]) continue;
      const swatch = el('span', { class: 'ff-swatch' });
      swatch.style.cssText = `display:inline-block;width:12px;height:12px;background:${phaseColours[name]};opacity:.6;margin-right:3px;vertical-align:middle`;
      legend.appendChild(el('span', { 'data-phase': name }, swatch, name));
    }
    right.appendChild(legend);
  }
  for (const p of data.plots) group.add(right, p, { width: pw, height: 190, bands });

  root.appendChild(el('h2', { text: 'Metrics' }));
  root.appendChild(sortableTable(['metric', 'value'], data.metrics.map(r => [r[0], r[1]]), { id: 'ff-metrics' }));
  root.appendChild(el('h2', { text: 'Scenario' + (data.scenario_source ? ` (${data.scenario_source})` : '') }));
  root.appendChild(el('pre', { class: 'ff-pre', id: 'ff-scenario', text: data.scenario || '(built in memory; no file)' }));

  setFrame(0);
  window.ffPage = { kind: 'run', setFrame, frames: a.t.length, scene: scene.test || null,
    plots: group.plots.map(p => ({ id: p.spec.id, series: p.u.series.length - 1 })) };
}
