// The spatial arm with three.js: the workpiece as triangles, the URDF's box, cylinder and
// sphere visuals on their link frames, lines between the frames' origins, the reference and the
// tool path coloured by the normal force, the force vector; orbit controls.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { forceColour } from './colour.js';

export function makeScene3d(parent, data, width, height) {
  const a = data.anim, nf = a.frame_names.length;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height, false);  // the CSS size: #ff-anim, scaled down to its column
  renderer.domElement.style.maxWidth = width + 'px';
  renderer.setClearColor(0xffffff, 1);
  renderer.domElement.id = 'ff-anim';
  renderer.domElement.style.border = '1px solid #ccc';
  parent.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);

  // bounds of everything that moves
  const box = new THREE.Box3();
  for (let i = 0; i < a.frames.length; i += 12) box.expandByPoint(new THREE.Vector3(a.frames[i + 9], a.frames[i + 10], a.frames[i + 11]));
  for (let i = 0; i < a.reference.length; i += 3) box.expandByPoint(new THREE.Vector3(a.reference[i], a.reference[i + 1], a.reference[i + 2]));
  const center = box.getCenter(new THREE.Vector3());
  const size = Math.max(0.3, box.getSize(new THREE.Vector3()).length());

  const camera = new THREE.PerspectiveCamera(40, width / height, size / 100, size * 20);
  camera.up.set(0, 0, 1);
  camera.position.copy(center).add(new THREE.Vector3(1.3, -1.6, 0.9).multiplyScalar(size));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(center);
  controls.update();

  // workpiece
  if (data.surface.kind === 'mesh' && data.surface.positions.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(data.surface.positions, 3));
    g.setIndex(data.surface.indices);
    g.computeVertexNormals();
    scene.add(new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0xc9b98f, side: THREE.DoubleSide,
      transparent: true, opacity: 0.75, roughness: 0.9 })));
  }
  scene.add(new THREE.GridHelper(2, 20, 0xbbbbbb, 0xe5e5e5).rotateX(Math.PI / 2));

  // reference (dashed) and tool path (coloured; drawn up to the current frame)
  const pts = arr => { const v = []; for (let i = 0; i < arr.length; i += 3) v.push(new THREE.Vector3(arr[i], arr[i + 1], arr[i + 2])); return v; };
  const refLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts(a.reference)),
    new THREE.LineDashedMaterial({ color: 0x555555, dashSize: size / 80, gapSize: size / 120 }));
  refLine.computeLineDistances();
  scene.add(refLine);
  const pathGeom = new THREE.BufferGeometry().setFromPoints(pts(a.tool));
  const colours = [];
  for (let k = 0; k < a.t.length; ++k) { const c = forceColour(a.fn[k], data.force); colours.push(c[0] / 255, c[1] / 255, c[2] / 255); }
  pathGeom.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
  scene.add(new THREE.Line(pathGeom, new THREE.LineBasicMaterial({ vertexColors: true })));

  // links: a group per frame holding its visuals, and the line through the frames' origins
  const mat = new THREE.MeshStandardMaterial({ color: 0x4a6fa5, roughness: 0.5, metalness: 0.1 });
  const groups = [];
  for (let i = 0; i < nf; ++i) {
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    scene.add(g);
    groups.push(g);
  }
  const setMatrix = (m, o) => m.set(o[0], o[1], o[2], o[9], o[3], o[4], o[5], o[10], o[6], o[7], o[8], o[11], 0, 0, 0, 1);
  for (const v of a.visuals) {
    let geom;
    if (v.type === 'box') geom = new THREE.BoxGeometry(v.size[0], v.size[1], v.size[2]);
    else if (v.type === 'cylinder') geom = new THREE.CylinderGeometry(v.size[0], v.size[0], v.size[1], 24).rotateX(Math.PI / 2);
    else geom = new THREE.SphereGeometry(v.size[0], 20, 14);
    const mesh = new THREE.Mesh(geom, mat);
    mesh.matrixAutoUpdate = false;
    setMatrix(mesh.matrix, v.origin);
    groups[v.frame].add(mesh);
  }
  const chainGeom = new THREE.BufferGeometry();
  chainGeom.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(3 * nf), 3));
  scene.add(new THREE.Line(chainGeom, new THREE.LineBasicMaterial({ color: 0x111111 })));
  const joints = new THREE.Points(chainGeom, new THREE.PointsMaterial({ color: 0x111111, size: 6, sizeAttenuation: false }));
  scene.add(joints);
  const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, 0xe4007c);
  scene.add(arrow);
  const fscale = 0.25 * size / Math.max(1e-9, data.force.max);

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
    pathGeom.setDrawRange(0, k + 1);
    const tool = new THREE.Vector3(a.tool[3 * k], a.tool[3 * k + 1], a.tool[3 * k + 2]);
    const f = new THREE.Vector3(a.force[3 * k], a.force[3 * k + 1], a.force[3 * k + 2]);
    const len = f.length() * fscale;
    arrow.position.copy(tool);
    arrow.visible = len > 1e-6;
    if (arrow.visible) { arrow.setDirection(f.normalize()); arrow.setLength(len, Math.min(0.3 * len, size / 40), size / 80); }
    renderer.render(scene, camera);
  }
  controls.addEventListener('change', () => draw(current));
  return { draw, canvas: renderer.domElement };
}
