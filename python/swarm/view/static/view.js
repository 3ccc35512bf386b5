// swarm-view's page: draws the frames server.py streams on /ws with three.js.
// World frame W: ENU, metres, z up. window.swarmState mirrors what is drawn
// (agents, time, error, counts) so that a test can read the page itself.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const ROLE_COLORS = { pilot: 0xe63232, leader: 0xff9a1a, follower: 0x3a6bff, virtual: 0x4dd866, unknown: 0x999999 };
const FAILSAFE_COLOR = 0xff3cf0;
const OBSTACLE_COLOR = 0x8a7f72;
const GHOST_RADIUS_M = 0.15;   // a virtual leader has no body: a small ghost
const TRAIL_POINTS = 900;      // per agent: 30 s at the server's 30 frames/s
const TRAIL_RESET_GAP_S = 1.0; // a jump in time (seek, a new run) starts the trails again

const state = window.swarmState = {
  connected: false, run: null, frames: 0, rendered: 0, t_s: null, tick: null, error_m: null,
  status: null, agents: {}, hits: 0, beams: 0, hitPoints: [], obstacles: 0, world: null, trails: {}, errors: [],
};

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1b1f24);
const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.1, 500);
camera.up.set(0, 0, 1);
camera.position.set(-8, -10, 9);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 2);
scene.add(new THREE.HemisphereLight(0xffffff, 0x334455, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(10, -10, 20);
scene.add(sun);
const grid = new THREE.GridHelper(200, 200, 0x556070, 0x2c333b);
grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the ground is x-y
scene.add(grid);
scene.add(new THREE.AxesHelper(1.0));

const drones = {};       // id -> { mesh, trail, trailCount }
const targets = {};      // id -> mesh
let edges = [];          // [[i, j], ...]
const edgeLines = lineSegments(0x9aa4b0, 1.0);
const targetLines = lineSegments(0xd8d8d8, 0.35);
const beamLines = lineSegments(0xffd21a, 0.8);
const hitPoints = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0xffd21a, size: 0.08 }));
scene.add(edgeLines, targetLines, beamLines, hitPoints);

function lineSegments(color, opacity) {
  return new THREE.LineSegments(new THREE.BufferGeometry(),
    new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity }));
}

function setPoints(object, points) {
  object.geometry.setAttribute('position', new THREE.Float32BufferAttribute(points.flat(), 3));
  object.geometry.computeBoundingSphere();
}

function describe(run) {
  state.run = { scenario: run.scenario, agents: run.agents.length, dimension: run.dimension };
  document.getElementById('scenario').textContent = run.scenario;
  edges = run.edges;
  for (const a of run.agents) {
    const ghost = a.role === 'virtual';
    const radius = ghost ? GHOST_RADIUS_M : Math.max(a.radius_m, 0.05);
    const mesh = new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 14),
      new THREE.MeshStandardMaterial({ color: ROLE_COLORS[a.role], transparent: ghost, opacity: ghost ? 0.35 : 1.0 }));
    mesh.visible = false;
    const trail = new THREE.Line(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ color: ROLE_COLORS[a.role], transparent: true, opacity: 0.6 }));
    trail.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * TRAIL_POINTS), 3));
    trail.geometry.setDrawRange(0, 0);
    trail.frustumCulled = false;
    scene.add(mesh, trail);
    drones[a.id] = { mesh, trail, trailCount: 0, role: a.role };
    const marker = new THREE.Mesh(new THREE.OctahedronGeometry(0.12),
      new THREE.MeshBasicMaterial({ color: 0xd8d8d8, wireframe: true }));
    marker.visible = false;
    scene.add(marker);
    targets[a.id] = marker;
  }
  const world = run.obstacles;
  const boxes = boxesMesh(world.boxes);
  if (boxes) scene.add(boxes);
  for (const o of world.shapes) scene.add(obstacleMesh(o));
  // What was drawn, read back from the scene (not from the message), so a
  // test of the page fails when the drawing does.
  const drawn = scene.children.filter((o) => o.isInstancedMesh && o.userData.octomap);
  const count = drawn.reduce((n, o) => n + o.count, 0);
  let bounds = null;
  if (drawn.length) {
    const box = new THREE.Box3();
    for (const o of drawn) { o.computeBoundingBox(); box.union(o.boundingBox); }
    bounds = { min: box.min.toArray(), max: box.max.toArray() };
  }
  state.obstacles = count + world.shapes.length;
  state.world = { source: world.source, path: world.path, boxes: count, bounds, shapes: world.shapes.length,
                  error: world.error, note: world.note };
  const notes = [];
  if (world.source === 'octomap') notes.push(`obstacles: the run's OctoMap ${world.path} (${count} boxes)`);
  else if (world.source === 'yaml') notes.push(`obstacles: the world YAML ${world.path} (no world.bt)`);
  if (world.not_drawn) notes.push(`${world.not_drawn} generated obstacle(s) not drawn (seen as range hits)`);
  for (const problem of [world.note, world.error]) if (problem) notes.push(problem);
  document.getElementById('note').textContent = notes.join('; ');
}

// The run's OctoMap as merged boxes [x0, y0, z0, x1, y1, z1] (swarm-world
// --export-boxes): one instanced unit cube, thousands of boxes in one draw.
function boxesMesh(boxes) {
  if (!boxes.length) return null;
  const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1),
    new THREE.MeshStandardMaterial({ color: OBSTACLE_COLOR }), boxes.length);
  const m = new THREE.Matrix4(), q = new THREE.Quaternion(), c = new THREE.Vector3(), size = new THREE.Vector3();
  boxes.forEach((b, k) => {
    c.set((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
    size.set(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
    mesh.setMatrixAt(k, m.compose(c, q, size));
  });
  mesh.instanceMatrix.needsUpdate = true;
  mesh.userData.octomap = true;
  return mesh;
}

function obstacleMesh(o) {
  const material = new THREE.MeshStandardMaterial({ color: OBSTACLE_COLOR, transparent: true, opacity: 0.75 });
  let mesh;
  if (o.type === 'box') {
    mesh = new THREE.Mesh(new THREE.BoxGeometry(...o.size), material);
    mesh.position.set(...o.center);
    mesh.rotation.z = o.yaw_deg * Math.PI / 180;
  } else if (o.type === 'sphere') {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 24, 16), material);
    mesh.position.set(...o.center);
  } else if (o.type === 'cylinder') {
    const height = o.z[1] - o.z[0];
    mesh = new THREE.Mesh(new THREE.CylinderGeometry(o.radius, o.radius, height, 24), material);
    mesh.rotation.x = Math.PI / 2;  // three's cylinder axis is y; the world's is z
    mesh.position.set(o.center[0], o.center[1], o.z[0] + height / 2);
  } else {  // wall: from -> to on the ground, thickness across, height up from base_z
    const dx = o.to[0] - o.from[0], dy = o.to[1] - o.from[1];
    mesh = new THREE.Mesh(new THREE.BoxGeometry(Math.hypot(dx, dy), o.thickness, o.height), material);
    mesh.position.set((o.from[0] + o.to[0]) / 2, (o.from[1] + o.to[1]) / 2, o.base_z + o.height / 2);
    mesh.rotation.z = Math.atan2(dy, dx);
  }
  return mesh;
}

function show(f) {
  if (state.t_s !== null && (f.t_s < state.t_s || f.t_s - state.t_s > TRAIL_RESET_GAP_S)) {
    for (const d of Object.values(drones)) { d.trailCount = 0; d.trail.geometry.setDrawRange(0, 0); }
  }
  state.frames += 1;
  state.t_s = f.t_s;
  state.tick = f.tick;
  state.error_m = f.error_m;
  state.status = f.status;
  const p = {};
  for (const a of f.agents) {
    const d = drones[a.id];
    if (!d) continue;
    p[a.id] = a.p;
    d.mesh.position.set(...a.p);
    d.mesh.visible = true;
    d.mesh.material.color.setHex(a.failsafe ? FAILSAFE_COLOR : ROLE_COLORS[d.role]);
    d.mesh.material.emissive.setHex(a.collided ? 0xff0000 : 0x000000);
    appendTrail(d, a.p);
    state.agents[a.id] = { role: d.role, p: a.p, failsafe: a.failsafe, collided: a.collided,
                           color: d.mesh.material.color.getHexString() };
    state.trails[a.id] = d.trailCount;
  }
  setPoints(edgeLines, edges.filter(([i, j]) => p[i] && p[j]).flatMap(([i, j]) => [p[i], p[j]]));
  const t = {};
  for (const g of f.target) {
    t[g.id] = g.p;
    targets[g.id].position.set(...g.p);
    targets[g.id].visible = true;
  }
  setPoints(targetLines, edges.filter(([i, j]) => t[i] && t[j]).flatMap(([i, j]) => [t[i], t[j]]));
  const beams = [], hits = [];
  for (const b of f.beams) for (const h of b.hits) { beams.push(b.o, h); hits.push(h); }
  setPoints(beamLines, beams);
  setPoints(hitPoints, hits);
  const drawnHits = hitPoints.geometry.attributes.position;
  state.hits = drawnHits.count;
  state.beams = beamLines.geometry.attributes.position.count / 2;
  state.hitPoints = Array.from({ length: drawnHits.count }, (_, k) => [drawnHits.getX(k), drawnHits.getY(k), drawnHits.getZ(k)]);
  document.getElementById('clock').textContent = f.t_s.toFixed(2);
  document.getElementById('tick').textContent = f.tick;
  document.getElementById('error').textContent = f.error_m === null ? '-' : f.error_m.toFixed(3);
  if (document.getElementById('follow').checked && Object.keys(p).length) {
    const c = Object.values(p).reduce((s, q) => s.add(new THREE.Vector3(...q)), new THREE.Vector3())
      .divideScalar(Object.keys(p).length);
    camera.position.add(c.clone().sub(controls.target));  // keep the viewing angle, move with the swarm
    controls.target.copy(c);
  }
  showPlayback(f.status);
}

function appendTrail(d, p) {
  const pos = d.trail.geometry.attributes.position;
  if (d.trailCount === TRAIL_POINTS) {  // full: drop the oldest point
    pos.array.copyWithin(0, 3);
    d.trailCount -= 1;
  }
  pos.array.set(p, 3 * d.trailCount);
  d.trailCount += 1;
  pos.needsUpdate = true;
  d.trail.geometry.setDrawRange(0, d.trailCount);
}

let ws = null;
function showPlayback(status) {
  if (status.mode !== 'log') return;
  const box = document.getElementById('playback');
  box.hidden = false;
  document.getElementById('play').textContent = status.playing ? 'pause' : 'play';
  const speed = document.getElementById('speed');
  if (!speed.matches(':focus')) speed.value = String(status.speed);  // blank for a speed not in the list
  const seek = document.getElementById('seek');
  seek.min = status.t0_s;
  seek.max = status.t1_s;
  if (!seek.matches(':active')) seek.value = status.t_s;
}

// Playback commands (log mode), also for tests: swarmView.seek(12.5).
const send = (cmd) => ws && ws.readyState === WebSocket.OPEN && ws.send(JSON.stringify(cmd));
window.swarmView = {
  play: () => send({ cmd: 'play' }), pause: () => send({ cmd: 'pause' }),
  seek: (t_s) => send({ cmd: 'seek', t_s }), speed: (speed) => send({ cmd: 'speed', speed }),
};
document.getElementById('play').onclick = () => (state.status && state.status.playing ? swarmView.pause() : swarmView.play());
document.getElementById('speed').onchange = (e) => swarmView.speed(Number(e.target.value));
document.getElementById('seek').oninput = (e) => swarmView.seek(Number(e.target.value));

function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onopen = () => { state.connected = true; };
  ws.onclose = () => { state.connected = false; setTimeout(connect, 1000); };
  ws.onmessage = (event) => {
    const m = JSON.parse(event.data);
    if (m.type === 'run' && !state.run) describe(m);
    else if (m.type === 'frame' && state.run) show(m);
    else if (m.type === 'error') state.errors.push(m.error);
  };
}
connect();

window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});
renderer.setAnimationLoop(() => {
  controls.update();
  renderer.render(scene, camera);
  state.rendered += 1;
});
