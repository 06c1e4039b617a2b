// The spatial arm with three.js: the workpiece as triangles (its relief exaggerated on demand),
// the URDF's box, cylinder and sphere visuals on their link frames and a capsule from joint to
// joint for every link without one, the reference (dashed) over the tool path (a ribbon a few
// pixels wide coloured by the normal force), the contact force as an arrow beside the tool, a
// floor below everything; the camera frames the workpiece and the path (or the whole arm).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { forceColour } from './colour.js';

const FOV = 40;
const PATH_PX = 6;   // the tool path's width on screen
const REF_PX = 1.5;  // the reference's
// the force arrow: its length runs from ARROW_MIN to ARROW_MAX of the framed size as |f| goes
// from 0 to 1.5 f_max, so that it stays readable whatever the force's scale
const ARROW_MIN = 0.06, ARROW_MAX = 0.22;
const ARM_SEE_THROUGH = 0.4;  // the arm's opacity while the view frames the work

const v3 = (arr, i) => new THREE.Vector3(arr[i], arr[i + 1], arr[i + 2]);

/// The unit axis along which a vertex cloud varies least (the normal axis of a relief), from
/// its covariance by Jacobi rotations.
export function normalAxis(pos) {
  const n = pos.length / 3;
  const m = [0, 0, 0];
  for (let i = 0; i < pos.length; i += 3) for (let a = 0; a < 3; ++a) m[a] += pos[i + a] / n;
  const C = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (let i = 0; i < pos.length; i += 3) {
    for (let a = 0; a < 3; ++a) for (let b = 0; b < 3; ++b) C[a][b] += (pos[i + a] - m[a]) * (pos[i + b] - m[b]) / n;
  }
  const V = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let sweep = 0; sweep < 20; ++sweep) {
    for (const [p, q] of [[0, 1], [0, 2], [1, 2]]) {
      if (Math.abs(C[p][q]) < 1e-300) continue;
      const th = 0.5 * Math.atan2(2 * C[p][q], C[q][q] - C[p][p]);
      const c = Math.cos(th), s = Math.sin(th);
      for (let k = 0; k < 3; ++k) {  // C <- J^T C J, V <- V J
        const a = C[k][p], b = C[k][q];
        C[k][p] = c * a - s * b; C[k][q] = s * a + c * b;
      }
      for (let k = 0; k < 3; ++k) {
        const a = C[p][k], b = C[q][k];
        C[p][k] = c * a - s * b; C[q][k] = s * a + c * b;
      }
      for (let k = 0; k < 3; ++k) {
        const a = V[k][p], b = V[k][q];
        V[k][p] = c * a - s * b; V[k][q] = s * a + c * b;
      }
    }
  }
  let j = 0;
  for (let k = 1; k < 3; ++k) if (C[k][k] < C[j][j]) j = k;
  return { mean: new THREE.Vector3(m[0], m[1], m[2]), axis: new THREE.Vector3(V[0][j], V[1][j], V[2][j]).normalize() };
}

/// The camera distance along `dir` from `center` at which every point fits the view.
function fitDistance(points, center, dir, aspect) {
  const up = new THREE.Vector3(0, 0, 1);
  const right = new THREE.Vector3().crossVectors(dir.clone().negate(), up).normalize();
  const camUp = new THREE.Vector3().crossVectors(right, dir.clone().negate());
  const tv = Math.tan(THREE.MathUtils.degToRad(FOV / 2)), th = tv * aspect;
  let d = 1e-3;
  const p = new THREE.Vector3();
  for (const q of points) {
    p.subVectors(q, center);
    const along = p.dot(dir);
    d = Math.max(d, along + Math.abs(p.dot(right)) / th, along + Math.abs(p.dot(camUp)) / tv);
  }
  return 1.12 * d;
}

export function makeScene3d(parent, data, width, height, controlsBox) {
  const a = data.anim, nf = a.frame_names.length, nt = a.t.length;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height, false);  // the CSS size: #ff-anim, scaled down to its column
  renderer.domElement.style.maxWidth = width + 'px';
  renderer.setClearColor(0xffffff, 1);
  renderer.domElement.id = 'ff-anim';
  renderer.domElement.style.border = '1px solid #ccc';
  parent.appendChild(renderer.domElement);
  const resolution = new THREE.Vector2();
  renderer.getDrawingBufferSize(resolution);

  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);
  const layers = { workpiece: new THREE.Group(), path: new THREE.Group(), arm: new THREE.Group(), floor: new THREE.Group(), arrow: new THREE.Group() };
  for (const g of Object.values(layers)) scene.add(g);

  // the relief: heightfields and meshes scaled along their normal axis around the mean
  const raw = data.surface.kind === 'mesh' ? data.surface.positions : [];
  const relief = (data.surface.type === 'heightfield' || data.surface.type === 'mesh') && raw.length
    ? (data.surface.type === 'heightfield'
      ? { mean: normalAxis(raw).mean, axis: new THREE.Vector3(0, 0, 1) } : normalAxis(raw))
    : null;
  let exaggeration = 1;
  const lift = (p) => {  // a point of the exaggerated scene
    if (!relief || exaggeration === 1) return p;
    const h = p.clone().sub(relief.mean).dot(relief.axis);
    return p.add(relief.axis.clone().multiplyScalar((exaggeration - 1) * h));
  };

  // workpiece
  let wpGeom = null;
  if (raw.length) {
    wpGeom = new THREE.BufferGeometry();
    wpGeom.setAttribute('position', new THREE.Float32BufferAttribute(raw.slice(), 3));
    wpGeom.setIndex(data.surface.indices);
    wpGeom.computeVertexNormals();
    layers.workpiece.add(new THREE.Mesh(wpGeom, new THREE.MeshStandardMaterial({ color: 0xc9b98f, side: THREE.DoubleSide,
      transparent: true, opacity: 0.8, roughness: 0.9, depthWrite: false })));
  }

  // reference (dashed, drawn over the path) and tool path (a ribbon coloured by the normal
  // force, drawn up to the current frame)
  // both after the see-through workpiece (which writes no depth): the tool presses into it, so
  // its path lies just under the surface and would be tinted by it
  const pathMat = new LineMaterial({ color: 0xffffff, linewidth: PATH_PX, vertexColors: true, resolution,
    transparent: true });
  const refMat = new LineMaterial({ color: 0x333333, linewidth: REF_PX, dashed: true, resolution,
    depthTest: false, transparent: true });
  const pathGeom = new LineGeometry();
  const refGeom = new LineGeometry();
  const colours = [];
  // the palette's sRGB values as three.js's linear working colours: drawn as the 2-D page's
  const lin = new THREE.Color();
  for (let k = 0; k < nt; ++k) {
    const c = forceColour(a.fn[k], data.force);
    lin.setRGB(c[0] / 255, c[1] / 255, c[2] / 255, THREE.SRGBColorSpace);
    colours.push(lin.r, lin.g, lin.b);
  }
  const pathLine = new Line2(pathGeom, pathMat);
  const refLine = new Line2(refGeom, refMat);
  pathLine.renderOrder = 3;
  refLine.renderOrder = 4;
  layers.path.add(pathLine, refLine);

  // links: a group per frame holding its visuals; a capsule from a frame to the next for every
  // frame without a visual primitive; a line through the frames' origins
  const mat = new THREE.MeshStandardMaterial({ color: 0x4a6fa5, roughness: 0.5, metalness: 0.1 });
  const groups = [];
  for (let i = 0; i < nf; ++i) {
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    layers.arm.add(g);
    groups.push(g);
  }
  const setMatrix = (m, o) => m.set(o[0], o[1], o[2], o[9], o[3], o[4], o[5], o[10], o[6], o[7], o[8], o[11], 0, 0, 0, 1);
  const hasVisual = new Array(nf).fill(false);
  for (const v of a.visuals) {
    let geom;
    if (v.type === 'box') geom = new THREE.BoxGeometry(v.size[0], v.size[1], v.size[2]);
    else if (v.type === 'cylinder') geom = new THREE.CylinderGeometry(v.size[0], v.size[0], v.size[1], 24).rotateX(Math.PI / 2);
    else geom = new THREE.SphereGeometry(v.size[0], 20, 14);
    const mesh = new THREE.Mesh(geom, mat);
    mesh.matrixAutoUpdate = false;
    setMatrix(mesh.matrix, v.origin);
    groups[v.frame].add(mesh);
    hasVisual[v.frame] = true;
  }
  const origin = (k, i) => v3(a.frames, 12 * (nf * k + i) + 9);
  let reach = 0;
  for (let i = 0; i + 1 < nf; ++i) reach += origin(0, i + 1).distanceTo(origin(0, i));
  // the metrics' default link radius (sim/metrics.hpp): 1/60 of the reach
  const capsuleRadius = Math.max(1e-3, reach / 60);
  const capsules = [];
  const capMat = new THREE.MeshStandardMaterial({ color: 0x6f8fbf, roughness: 0.6, metalness: 0.05 });
  for (let i = 0; i + 1 < nf; ++i) {
    if (hasVisual[i] || origin(0, i + 1).distanceTo(origin(0, i)) < 1e-6) continue;
    const g = new THREE.Group();
    g.add(new THREE.Mesh(new THREE.CylinderGeometry(capsuleRadius, capsuleRadius, 1, 20, 1, true), capMat));
    const s0 = new THREE.Mesh(new THREE.SphereGeometry(capsuleRadius, 16, 10), capMat);
    const s1 = s0.clone();
    g.add(s0, s1);
    layers.arm.add(g);
    capsules.push({ i, g, s0, s1 });
  }
  const chainGeom = new THREE.BufferGeometry();
  chainGeom.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(3 * nf), 3));
  layers.arm.add(new THREE.Line(chainGeom, new THREE.LineBasicMaterial({ color: 0x111111 })));
  layers.arm.add(new THREE.Points(chainGeom, new THREE.PointsMaterial({ color: 0x111111, size: 6, sizeAttenuation: false })));

  // the force arrow: a shaft and a cone along +y, turned onto the force
  const arrowMat = new THREE.MeshBasicMaterial({ color: 0xe4007c });
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 12), arrowMat);
  const head = new THREE.Mesh(new THREE.ConeGeometry(1, 1, 16), arrowMat);
  const arrow = new THREE.Group();
  arrow.add(shaft, head);
  layers.arrow.add(arrow);

  const floor = new THREE.Group();
  layers.floor.add(floor);
  const camera = new THREE.PerspectiveCamera(FOV, width / height, 1e-3, 100);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);

  let size = 0.3, floorZ = 0, workpieceMinZ = Infinity;
  let toolPts = [], refPts = [];
  // everything that depends on the relief: the workpiece, the paths, the floor
  function rebuild() {
    if (wpGeom) {
      const pos = wpGeom.attributes.position;
      for (let i = 0; i < raw.length / 3; ++i) {
        const p = lift(v3(raw, 3 * i));
        pos.setXYZ(i, p.x, p.y, p.z);
      }
      pos.needsUpdate = true;
      wpGeom.computeVertexNormals();
      wpGeom.computeBoundingBox();
      wpGeom.computeBoundingSphere();
      workpieceMinZ = wpGeom.boundingBox.min.z;
    }
    toolPts = []; refPts = [];
    for (let k = 0; k < nt; ++k) { toolPts.push(lift(v3(a.tool, 3 * k))); refPts.push(lift(v3(a.reference, 3 * k))); }
    const flat = pts => pts.flatMap(p => [p.x, p.y, p.z]);
    pathGeom.setPositions(flat(toolPts));
    pathGeom.setColors(colours);
    refGeom.setPositions(flat(refPts));
    refLine.computeLineDistances();
    const box = new THREE.Box3().setFromPoints(toolPts.concat(refPts));
    if (wpGeom) box.union(wpGeom.boundingBox);
    const extent = Math.max(0.05, box.getSize(new THREE.Vector3()).length());
    // the floor: below the lowest point of the workpiece, the paths and the arm at any frame
    let low = Math.min(box.min.z, workpieceMinZ);
    for (let k = 0; k < nt; ++k) for (let i = 0; i < nf; ++i) low = Math.min(low, a.frames[12 * (nf * k + i) + 11]);
    const span = Math.max(2 * reach, 2 * extent);
    floorZ = low - 0.02 * span;
    floor.clear();
    const grid = new THREE.GridHelper(span, 20, 0xbbbbbb, 0xe5e5e5).rotateX(Math.PI / 2);
    const c = box.getCenter(new THREE.Vector3());
    grid.position.set(c.x, c.y, floorZ);
    floor.add(grid);
  }

  // the camera's view: from the side of the surface the contact force points to (the free
  // space), tilted toward the far side of the work as seen from the arm's base (so that the arm
  // reaches in from behind the work, not between it and the camera), turned a little sideways
  const viewDir = () => {
    const n = new THREE.Vector3();
    for (let k = 0; k < nt; ++k) if (a.fn[k] > 0) n.add(v3(a.force, 3 * k).normalize());
    if (n.length() < 1e-9) n.set(0, 0, 1);
    n.normalize();
    const away = new THREE.Vector3();
    for (let k = 0; k < nt; ++k) away.add(toolPts[k]);
    away.divideScalar(Math.max(1, nt)).sub(origin(0, 0));
    away.addScaledVector(n, -away.dot(n));  // in the surface's plane
    if (away.length() < 1e-9) away.set(1, 0, 0).addScaledVector(n, -n.x);
    away.normalize();
    const side = new THREE.Vector3().crossVectors(n, away).normalize();
    // about 35 degrees above the surface: an arm that comes down onto the work projects above it
    return n.clone().multiplyScalar(0.75).addScaledVector(away, 1.0).addScaledVector(side, 0.35).normalize();
  };
  // "work": the paths and the workpiece around them (its vertices within the paths' box widened
  // by 15 % of its diagonal, at least 2 cm); "arm": the whole workpiece and the arm over
  // the run
  function frameView(what) {
    const pts = [];
    const every = Math.max(1, Math.floor(nt / 400));
    for (let k = 0; k < nt; k += every) { pts.push(toolPts[k], refPts[k]); }
    const region = new THREE.Box3().setFromPoints(pts);
    region.expandByScalar(Math.max(0.02, 0.15 * region.getSize(new THREE.Vector3()).length()));
    if (wpGeom) {
      const pos = wpGeom.attributes.position, step = Math.max(1, Math.floor(pos.count / 20000));
      const p = new THREE.Vector3();
      for (let i = 0; i < pos.count; i += step) {
        p.set(pos.getX(i), pos.getY(i), pos.getZ(i));
        if (what === 'arm' || region.containsPoint(p)) pts.push(p.clone());
      }
    }
    if (what === 'arm') for (let k = 0; k < nt; k += Math.max(1, Math.floor(nt / 50))) for (let i = 0; i < nf; ++i) pts.push(origin(k, i));
    const framedBox = new THREE.Box3().setFromPoints(pts);
    const center = framedBox.getCenter(new THREE.Vector3());
    // the arrow's and the dashes' scale: the framed work
    if (what !== 'arm') {
      size = Math.max(0.02, framedBox.getSize(new THREE.Vector3()).length());
      refMat.dashSize = size / 60; refMat.gapSize = size / 90;
    }
    const dir = viewDir();
    const dist = fitDistance(pts, center, dir, width / height);
    camera.position.copy(center).addScaledVector(dir, dist);
    camera.near = dist / 200;
    camera.far = dist * 20 + 10 * size;
    camera.updateProjectionMatrix();
    controls.target.copy(center);
    controls.update();
    framed = what;
    // framing the work, the arm is see-through (the tool comes down onto the path it hides)
    for (const m of [mat, capMat]) {
      m.transparent = what !== 'arm';
      m.opacity = what === 'arm' ? 1 : ARM_SEE_THROUGH;
      m.depthWrite = what === 'arm';
      m.needsUpdate = true;
    }
  }
  let framed = 'work';

  let current = 0;
  function draw(k) {
    current = k;
    const pos = chainGeom.attributes.position;
    for (let i = 0; i < nf; ++i) {
      const o = a.frames.subarray ? a.frames.subarray(12 * (nf * k + i)) : a.frames.slice(12 * (nf * k + i), 12 * (nf * k + i) + 12);
      setMatrix(groups[i].matrix, o);
      groups[i].matrixWorldNeedsUpdate = true;
      pos.setXYZ(i, o[9], o[10], o[11]);
    }
    pos.needsUpdate = true;
    chainGeom.computeBoundingSphere();
    for (const c of capsules) {
      const p0 = origin(k, c.i), p1 = origin(k, c.i + 1);
      const len = p0.distanceTo(p1);
      c.g.children[0].scale.set(1, len, 1);
      c.g.children[0].position.copy(p0).add(p1).multiplyScalar(0.5);
      c.g.children[0].quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), p1.clone().sub(p0).normalize());
      c.s0.position.copy(p0);
      c.s1.position.copy(p1);
    }
    pathGeom.instanceCount = Math.max(0, k);
    // the arrow: beside the tool (off the tip, across the view), along the force
    const f = v3(a.force, 3 * k);
    const fl = f.length();
    arrow.visible = fl > 1e-9;
    if (arrow.visible) {
      const len = size * (ARROW_MIN + (ARROW_MAX - ARROW_MIN) * Math.min(1, fl / (1.5 * Math.max(1e-9, data.force.max))));
      const dir = f.clone().divideScalar(fl);
      const view = camera.position.clone().sub(controls.target).normalize();
      let side = new THREE.Vector3().crossVectors(dir, view);
      if (side.length() < 1e-6) side = new THREE.Vector3().crossVectors(dir, new THREE.Vector3(1, 0, 0));
      side.normalize().multiplyScalar(0.04 * size);
      const start = toolPts[k].clone().add(side);
      const r = 0.006 * size, hl = Math.min(0.35 * len, 0.05 * size);
      shaft.scale.set(r, len - hl, r);
      shaft.position.set(0, (len - hl) / 2, 0);
      head.scale.set(2.6 * r, hl, 2.6 * r);
      head.position.set(0, len - hl / 2, 0);
      arrow.position.copy(start);
      arrow.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir);
    }
    renderer.render(scene, camera);
  }

  rebuild();
  frameView('work');
  controls.addEventListener('change', () => draw(current));

  // the controls under the canvas: framing and the relief
  if (controlsBox) {
    const btn = (id, text, f) => { const b = document.createElement('button'); b.id = id; b.textContent = text; b.addEventListener('click', f); controlsBox.appendChild(b); return b; };
    btn('ff-frame-work', 'frame work', () => { frameView('work'); draw(current); });
    btn('ff-frame-arm', 'frame arm', () => { frameView('arm'); draw(current); });
    if (relief) {
      const label = document.createElement('label');
      label.textContent = 'relief ×';
      const out = document.createElement('span');
      out.id = 'ff-relief-label';
      out.textContent = '1';
      const s = document.createElement('input');
      Object.assign(s, { type: 'range', min: '1', max: '20', step: '1', value: '1', id: 'ff-relief', title: 'relief exaggeration along the surface normal' });
      s.style.minWidth = '80px'; s.style.flex = '0 1 120px';
      s.addEventListener('input', () => { setRelief(Number(s.value)); out.textContent = s.value; });
      label.appendChild(s);
      controlsBox.appendChild(label);
      controlsBox.appendChild(out);
    }
  }
  function setRelief(x) {
    exaggeration = Math.max(1, Math.min(20, x));
    rebuild();
    frameView(framed);
    draw(current);
  }
  // what the browser test reads and toggles
  const test = {
    layers: vis => { for (const [k, v] of Object.entries(vis)) if (layers[k]) layers[k].visible = v; draw(current); },
    floorZ: () => floorZ,
    workpieceMinZ: () => workpieceMinZ,
    relief: !!relief,
    setRelief,
    frame: w => { frameView(w); draw(current); },
    capsules: capsules.length,
  };
  return { draw, canvas: renderer.domElement, test };
}
