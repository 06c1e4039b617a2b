// The planar arm on a canvas: workpiece curve, reference path, tool path coloured by the
// normal force, the links through the frames' origins, the force vector.
import { forceColour } from './colour.js';

export function makeScene2d(parent, data, width, height) {
  const a = data.anim, nf = a.frame_names.length;
  const dpr = window.devicePixelRatio || 1;
  const canvas = document.createElement('canvas');
  canvas.id = 'ff-anim';
  canvas.width = width * dpr;
  canvas.height = height * dpr;
  // drawn at width x height CSS pixels, shown scaled down when its column is narrower
  canvas.style.maxWidth = width + 'px';
  canvas.style.border = '1px solid #ccc';
  parent.appendChild(canvas);
  const ctx = canvas.getContext('2d');

  // view box: the arm over all frames, the paths (the surface only near them)
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  const grow = (x, y) => { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); };
  for (let i = 0; i < a.frames.length; i += 2) grow(a.frames[i], a.frames[i + 1]);
  for (let i = 0; i < a.reference.length; i += 2) grow(a.reference[i], a.reference[i + 1]);
  if (data.surface.closed) for (let i = 0; i < data.surface.points.length; i += 2) grow(data.surface.points[i], data.surface.points[i + 1]);
  const pad = 0.08 * Math.max(x1 - x0, y1 - y0);
  x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
  const s = Math.min(width / (x1 - x0), height / (y1 - y0));
  const ox = (width - s * (x1 - x0)) / 2, oy = (height - s * (y1 - y0)) / 2;
  const P = (x, y) => [ox + (x - x0) * s, height - oy - (y - y0) * s];
  const fscale = 0.08 * Math.max(x1 - x0, y1 - y0) / Math.max(1e-9, data.force.max);

  function draw(k) {
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, width, height);
    // workpiece
    const sp = data.surface.points;
    ctx.beginPath();
    for (let i = 0; i < sp.length; i += 2) { const [u, v] = P(sp[i], sp[i + 1]); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); }
    if (data.surface.closed) {
      ctx.closePath();
      if (data.surface.solid === 'inside') { ctx.fillStyle = '#e8e2d4'; ctx.fill(); }
    }
    ctx.strokeStyle = '#8a7a55'; ctx.lineWidth = 1; ctx.stroke();
    // reference
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    for (let i = 0; i < a.reference.length; i += 2) { const [u, v] = P(a.reference[i], a.reference[i + 1]); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); }
    ctx.strokeStyle = '#555'; ctx.lineWidth = 1; ctx.stroke();
    ctx.setLineDash([]);
    // tool path up to frame k, coloured by the normal force
    ctx.lineWidth = 4;
    for (let j = 1; j <= k; ++j) {
      const [u0, v0] = P(a.tool[2 * j - 2], a.tool[2 * j - 1]), [u1, v1] = P(a.tool[2 * j], a.tool[2 * j + 1]);
      const c = forceColour(a.fn[j], data.force);
      ctx.strokeStyle = `rgb(${c[0]},${c[1]},${c[2]})`;
      ctx.beginPath(); ctx.moveTo(u0, v0); ctx.lineTo(u1, v1); ctx.stroke();
    }
    // arm
    const base = 2 * nf * k;
    ctx.lineCap = 'round';
    ctx.strokeStyle = '#2b4a7a'; ctx.lineWidth = 9;
    ctx.beginPath();
    for (let i = 0; i < nf; ++i) { const [u, v] = P(a.frames[base + 2 * i], a.frames[base + 2 * i + 1]); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); }
    ctx.stroke();
    ctx.fillStyle = '#ffffff'; ctx.strokeStyle = '#111'; ctx.lineWidth = 2;
    for (let i = 0; i < nf - 1; ++i) {
      const [u, v] = P(a.frames[base + 2 * i], a.frames[base + 2 * i + 1]);
      ctx.beginPath(); ctx.arc(u, v, 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    }
    // force vector at the tool
    const [tu, tv] = P(a.tool[2 * k], a.tool[2 * k + 1]);
    const fx = a.force[2 * k] * fscale, fy = a.force[2 * k + 1] * fscale;
    const [hu, hv] = P(a.tool[2 * k] + fx, a.tool[2 * k + 1] + fy);
    ctx.strokeStyle = '#e4007c'; ctx.fillStyle = '#e4007c'; ctx.lineWidth = 2.5;
    ctx.beginPath(); ctx.moveTo(tu, tv); ctx.lineTo(hu, hv); ctx.stroke();
    const ang = Math.atan2(hv - tv, hu - tu);
    if (Math.hypot(hu - tu, hv - tv) > 3) {
      ctx.beginPath(); ctx.moveTo(hu, hv);
      ctx.lineTo(hu - 9 * Math.cos(ang - 0.4), hv - 9 * Math.sin(ang - 0.4));
      ctx.lineTo(hu - 9 * Math.cos(ang + 0.4), hv - 9 * Math.sin(ang + 0.4));
      ctx.closePath(); ctx.fill();
    }
    ctx.fillStyle = '#111'; ctx.font = '13px system-ui, sans-serif';
    ctx.fillText(`t = ${a.t[k].toFixed(3)} s   f_n = ${a.fn[k].toFixed(2)} N`, 10, 18);
  }
  return { draw, canvas };
}
