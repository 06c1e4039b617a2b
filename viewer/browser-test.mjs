// Opens fuzzyforce's HTML pages in headless Chromium (puppeteer-core, pinned in
// package-lock.json) and checks them: no console error, the plot and canvas elements, a drawn
// (not blank) animation canvas that changes when the time slider moves, the number of plotted
// series; a screenshot of each page.
//   node browser-test.mjs NODE_MODULES OUT_DIR PAGE.json...
// each PAGE.json: {"name", "file", "kind": "run"|"report"|"sweep", "dof"?, "expect_plots"?,
//                  "expect_series"? (per plot), "sort_column"? (sweep: a header to sort by),
//                  "screenshot"? (a second, viewport-only PNG), "screenshot_frame"?,
//                  "scene3d"? (true: measure the 3-D canvas, scene3d below), "min_workpiece_share"?,
//                  "min_path_pixels"?, "phases"? (the phase names the bands' legend lists),
//                  "quick"? (true: only those, no console error or request, and a screenshot of
//                  the canvas: the generic checks ran on another page of the kind)}
// Pages open in a 1280 x 900 window; every plot and the animation must fit the window's width
// there and after the window shrinks to 1000 px.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, outDir, ...specs] = process.argv.slice(2);
const puppeteer = createRequire(path.join(path.resolve(modules), 'index.js'))('puppeteer-core');
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
fs.mkdirSync(outDir, { recursive: true });

let failures = 0;
const check = (ok, what) => {
  console.log(`  ${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
};

// the animation canvas by what its pixels show (and a checksum): the background (`background`,
// else the corner's colour), the tool path's
// colours (the force palette of src/colour.js, within 24 per channel), the workpiece's tan
// (hue 20-65 degrees, saturation >= 0.12), and anything else; `palette` is a list of [r, g, b]
const canvasClasses = (palette, background) => {
  const c = document.getElementById('ff-anim');
  const off = document.createElement('canvas');
  off.width = c.width;
  off.height = c.height;
  const g = off.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, off.width, off.height).data;
  // the colours within 24 per channel of the palette, as a table of every colour
  const near = new Uint8Array(1 << 24);
  for (const p of palette) {
    for (let r = Math.max(0, p[0] - 24); r <= Math.min(255, p[0] + 24); ++r) {
      for (let gr = Math.max(0, p[1] - 24); gr <= Math.min(255, p[1] + 24); ++gr) {
        near.fill(1, (r << 16) | (gr << 8) | Math.max(0, p[2] - 24), ((r << 16) | (gr << 8) | Math.min(255, p[2] + 24)) + 1);
      }
    }
  }
  const bg = background || [d[0], d[1], d[2]];
  let differ = 0, path = 0, work = 0, sum = 0;
  for (let i = 0; i < d.length; i += 4) {
    const r = d[i], gr = d[i + 1], b = d[i + 2];
    sum = (sum * 31 + r + 7 * gr + 13 * b) % 1000000007;
    if (r === bg[0] && gr === bg[1] && b === bg[2]) continue;
    differ += 1;
    if (near[(r << 16) | (gr << 8) | b]) { path += 1; continue; }
    const mx = Math.max(r, gr, b), mn = Math.min(r, gr, b);
    if (mx === 0 || (mx - mn) / mx < 0.12 || mx !== r) continue;
    const hue = 60 * ((gr - b) / (mx - mn));
    if (hue >= 20 && hue <= 65) work += 1;
  }
  return { total: d.length / 4, differ, path, work, sum };
};
// the force palette of viewer/src/colour.js: blue (f_min) -> green (f_dm) -> red (f_max), grey
const forcePalette = [];
for (let k = 0; k <= 50; ++k) {
  const s = k / 50, lerp = (a, b) => a.map((v, i) => Math.round(v + (b[i] - v) * s));
  forcePalette.push(lerp([40, 90, 220], [30, 170, 60]), lerp([30, 170, 60], [220, 30, 30]));
}
const pathPalette = forcePalette.concat([[150, 150, 150]]);  // and no contact's grey
const WHITE = [255, 255, 255];  // the 3-D renderer's clear colour
const pct = x => (100 * x).toFixed(1) + ' %';

// the plots and the animation canvas inside the window: none reaches past the right edge
const layoutStats = () => {
  const w = document.documentElement.clientWidth;
  const boxes = [...document.querySelectorAll('.uplot, #ff-anim')].map(e => e.getBoundingClientRect());
  return { window: w, scroll: document.documentElement.scrollWidth, n: boxes.length,
    right: Math.max(...boxes.map(b => b.right)), left: Math.min(...boxes.map(b => b.left)) };
};
const fitsWindow = async (page, what) => {
  // the plots follow the window in a ResizeObserver callback: let two frames pass
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
  const l = await page.evaluate(layoutStats);
  check(l.n > 0 && l.left >= 0 && l.right <= l.window + 0.5 && l.scroll <= l.window,
    `${what}: ${l.n} plots/canvas within the ${l.window} px window (rightmost edge ${l.right.toFixed(1)} px, page ${l.scroll} px wide)`);
};

// A 3-D page at its last frame (the whole path drawn), as framed on load: the share of the canvas
// the workpiece covers (only its layer drawn), the tool path's pixels in the force palette (only
// its layer), the whole canvas's classes, the floor below the workpiece; the relief slider and
// "frame arm" change the picture. spec: min_workpiece_share, min_path_pixels.
async function scene3d(page, spec) {
  await page.evaluate(() => window.ffPage.setFrame(window.ffPage.frames - 1));
  const whole = await page.evaluate(canvasClasses, forcePalette, WHITE);
  console.log(`  canvas at the last frame: ${pct(whole.differ / whole.total)} not background, ` +
    `${pct(whole.work / whole.total)} workpiece-coloured, ${whole.path} px in the force palette`);
  const scene = await page.evaluate(() => !!(window.ffPage.scene));
  check(scene, 'the 3-D scene answers the test (ffPage.scene)');
  if (!scene) return;
  const only = layer => page.evaluate(l => window.ffPage.scene.layers(
    { workpiece: l === 'workpiece', path: l === 'path', arm: false, floor: false, arrow: false }), layer);
  await only('workpiece');
  const wp = await page.evaluate(canvasClasses, forcePalette, WHITE);
  await only('path');
  const path = await page.evaluate(canvasClasses, pathPalette, WHITE);
  await page.evaluate(() => window.ffPage.scene.layers({ workpiece: true, path: true, arm: true, floor: true, arrow: true }));
  check(wp.differ >= spec.min_workpiece_share * wp.total,
    `the workpiece covers ${pct(wp.differ / wp.total)} of the canvas (>= ${pct(spec.min_workpiece_share)})`);
  check(path.path >= spec.min_path_pixels && path.path >= 0.5 * path.differ,
    `the tool path: ${path.path} px in the force palette (>= ${spec.min_path_pixels}), ${pct(path.path / Math.max(1, path.differ))} of its ${path.differ} drawn px`);
  const z = await page.evaluate(() => [window.ffPage.scene.floorZ(), window.ffPage.scene.workpieceMinZ()]);
  check(z[0] < z[1], `the floor (z = ${z[0].toFixed(4)} m) below the workpiece's lowest point (z = ${z[1].toFixed(4)} m)`);
  if (await page.$('#ff-relief')) {
    await page.evaluate(() => window.ffPage.scene.setRelief(10));
    const z10 = await page.evaluate(() => [window.ffPage.scene.floorZ(), window.ffPage.scene.workpieceMinZ()]);
    const r10 = await page.evaluate(canvasClasses, forcePalette, WHITE);
    await page.evaluate(() => window.ffPage.scene.setRelief(1));
    check(r10.sum !== whole.sum && z10[0] < z10[1],
      `relief x10 redraws the workpiece (checksum ${whole.sum} -> ${r10.sum}), the floor still below it (${z10[0].toFixed(4)} < ${z10[1].toFixed(4)})`);
  }
  if (spec.quick) return;
  await page.click('#ff-frame-arm');
  const arm = await page.evaluate(canvasClasses, forcePalette, WHITE);
  await page.click('#ff-frame-work');
  const back = await page.evaluate(canvasClasses, forcePalette, WHITE);
  check(arm.sum !== whole.sum && back.sum === whole.sum,
    `"frame arm" reframes (workpiece-coloured ${pct(arm.work / arm.total)}), "frame work" returns to the first view`);
}

// the legend of the phase bands names the phases of the run, in the supervisor's order
async function phaseLegend(page, spec) {
  const shown = await page.$$eval('#ff-phases [data-phase]', es => es.map(e => e.dataset.phase));
  check(JSON.stringify(shown) === JSON.stringify(spec.phases), `phase bands' legend ${JSON.stringify(shown)} = ${JSON.stringify(spec.phases)}`);
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-dev-shm-usage', '--no-first-run', '--offline'],
});
try {
  for (const specFile of specs) {
    const spec = JSON.parse(fs.readFileSync(specFile, 'utf8'));
    console.log(`${spec.name}: ${spec.file} (${(fs.statSync(spec.file).size / 1e6).toFixed(2)} MB)`);
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 900 });
    const errors = [];
    const requests = [];
    page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', e => errors.push(String(e)));
    page.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) requests.push(r.url()); });
    const t0 = Date.now();
    await page.goto(pathToFileURL(path.resolve(spec.file)).href, { waitUntil: 'load' });
    await page.waitForFunction('window.ffPage !== undefined', { timeout: 30000 });
    const loadMs = Date.now() - t0;
    console.log(`  load: ${loadMs} ms (navigation to a drawn page)`);
    const info = await page.evaluate(() => {
      const data = JSON.parse(document.getElementById('ff-data').textContent);
      const plots = [...document.querySelectorAll('.ff-plot')].map(d => ({ id: d.id, declared: Number(d.dataset.series), canvas: !!d.querySelector('canvas') }));
      const expected = (data.plots || data.figures || []).map(p => p.series.length + (p.lines || []).length);
      return { page: window.ffPage, plots, expected, kind: data.kind,
        runs: (data.runs || []).length, environments: data.environments || null };
    });
    check(info.kind === spec.kind, `page kind ${info.kind}`);
    check(info.plots.length > 0 && info.plots.every(p => p.canvas), `${info.plots.length} plots, each with its canvas`);
    const drawn = info.page.plots.map(p => p.series);
    check(JSON.stringify(drawn) === JSON.stringify(info.expected),
      `plotted series per plot ${JSON.stringify(drawn)} = the page data's ${JSON.stringify(info.expected)}`);
    if (spec.quick) {
      // a page whose generic checks another page of its kind ran: only what it is here for
      if (spec.scene3d) await scene3d(page, spec);
      if (spec.phases !== undefined) await phaseLegend(page, spec);
      check(requests.length === 0 && errors.length === 0,
        `no network request, no console error${errors.length ? ': ' + errors.join(' | ') : ''}`);
      const anim = await page.$('#ff-anim');
      await anim.screenshot({ path: path.join(outDir, `${spec.name}.png`) });
      await page.close();
      continue;
    }
    if (spec.kind === 'run') {
      const want = [5, 2, spec.dof, 2, 1];  // f_n + f_dm, f_max, f_min, 0; |e|, e_t; torques; d_m, k_m; contact
      check(JSON.stringify(drawn) === JSON.stringify(want), `series ${JSON.stringify(drawn)} = ${JSON.stringify(want)} (force, error, torques, d_m/k_m, contact)`);
      const ids = info.plots.map(p => p.id).join(',');
      check(ids === 'plot-force,plot-error,plot-torque,plot-impedance,plot-contact', `plot ids ${ids}`);
      const hasAnim = await page.$('#ff-anim');
      check(!!hasAnim, 'animation canvas #ff-anim');
      check(!!(await page.$('#ff-time')) && !!(await page.$('#ff-play')), 'time slider and play button');
      const s0 = await page.evaluate(canvasClasses, forcePalette);
      check(s0.differ > 0.01 * s0.total, `canvas drawn: ${s0.differ} of ${s0.total} pixels differ from the background`);
      await page.evaluate(() => {
        const s = document.getElementById('ff-time');
        s.value = String(Math.round(0.4 * Number(s.max)));
        s.dispatchEvent(new Event('input'));
      });
      const s1 = await page.evaluate(canvasClasses, forcePalette);
      check(s1.sum !== s0.sum, `moving the time slider redraws the arm (checksum ${s0.sum} -> ${s1.sum})`);
      // play for a moment: the slider advances
      const before = await page.$eval('#ff-time', e => Number(e.value));
      await page.click('#ff-play');
      await new Promise(r => setTimeout(r, 600));
      await page.click('#ff-play');
      const after = await page.$eval('#ff-time', e => Number(e.value));
      check(after > before, `play advances the time slider (${before} -> ${after})`);
      check(!!(await page.$('#ff-metrics')) && !!(await page.$('#ff-scenario')), 'metrics table and scenario text');
      if (spec.scene3d) await scene3d(page, spec);
      if (spec.phases !== undefined) await phaseLegend(page, spec);
    } else if (spec.kind === 'report') {
      check(info.runs > 0 && (await page.$$('#ff-runs a')).length > 0, `runs table with ${info.runs} runs and links to viewer pages`);
      if (info.environments) {
        const envs = info.environments.length;
        const force = info.page.plots.filter(p => p.id.startsWith('force_all'));
        check(force.length === 2 && force.every(p => p.series === envs + 4),
          `the every-environment force plots hold ${envs} environments + 4 lines: ${JSON.stringify(force.map(p => p.series))}`);
      }
      check(!!(await page.$('#ff-zoom-pulse')), 'zoom-into-the-pulse button');
      await page.click('#ff-zoom-pulse');
    } else if (spec.kind === 'sweep') {
      check(info.page.rows > 0 && !!(await page.$('#ff-results th')), `results table with ${info.page.rows} rows`);
      const table = () => page.evaluate(() => {
        const t = document.getElementById('ff-results');
        return { header: [...t.querySelectorAll('th')].map(h => h.textContent.replace(/ [▲▼]$/, '')),
          rows: [...t.querySelectorAll('tbody tr')].map(r => [...r.children].map(c => c.textContent)) };
      });
      const t0 = await table();
      check(t0.rows.length === info.page.rows, `the table shows ${t0.rows.length} of ${info.page.rows} rows`);
      const col = t0.header.indexOf(spec.sort_column || t0.header[0]);
      check(col >= 0, `column ${spec.sort_column} in the table`);
      const ths = await page.$$('#ff-results th');
      const sorted = (rows, sign) => rows.every((r, i) => i === 0 || sign * (Number(r[col]) - Number(rows[i - 1][col])) >= 0);
      await ths[col].click();
      const t1 = await table();
      check(sorted(t1.rows, 1) && JSON.stringify(t1.rows.map(r => r[0])) !== JSON.stringify(t0.rows.map(r => r[0])),
        `a click on "${t0.header[col]}" sorts the rows ascending (runs ${t0.rows.map(r => r[0])} -> ${t1.rows.map(r => r[0])})`);
      await ths[col].click();
      const t2 = await table();
      check(sorted(t2.rows, -1), `a second click sorts them descending (runs ${t2.rows.map(r => r[0])})`);
    }
    if (spec.expect_series !== undefined) {
      check(JSON.stringify(drawn) === JSON.stringify(spec.expect_series), `series per plot ${JSON.stringify(drawn)} = ${JSON.stringify(spec.expect_series)}`);
    }
    if (spec.expect_plots !== undefined) check(info.plots.length === spec.expect_plots, `${spec.expect_plots} plots`);
    check(requests.length === 0, `no network request${requests.length ? ': ' + requests.join(' ') : ''}`);
    await fitsWindow(page, 'at 1280 px');
    await page.screenshot({ path: path.join(outDir, `${spec.name}.png`), fullPage: true });
    await page.setViewport({ width: 1000, height: 900 });
    await fitsWindow(page, 'at 1000 px');
    check(errors.length === 0, `no console error${errors.length ? ': ' + errors.join(' | ') : ''}`);
    if (spec.screenshot) {
      if (spec.screenshot_frame !== undefined) {
        await page.evaluate(f => window.ffPage.setFrame(Math.round(f * (window.ffPage.frames - 1))), spec.screenshot_frame);
      }
      await page.setViewport({ width: 1280, height: 720 });
      await fitsWindow(page, 'the screenshot at 1280 x 720');
      const old = fs.existsSync(spec.screenshot) ? fs.readFileSync(spec.screenshot) : null;
      await page.screenshot({ path: spec.screenshot });
      const now = fs.readFileSync(spec.screenshot);
      console.log(`  screenshot ${spec.screenshot}: ${now.length} bytes, ${old === null ? 'new' : old.equals(now) ? 'the same bytes as before' : 'changed'}`);
    }
    await page.close();
  }
} finally {
  await browser.close();
}
if (failures) {
  console.log(`browser test: ${failures} check(s) failed`);
  process.exit(1);
}
console.log('browser test: all checks passed');
