// hbird's 3D replay (report.html): the run's model geometry posed by its
// recorded qpos, drawn with three.js (THREE, inlined before this file).
// Reads <script id="replay-data">; writes its state into #replay-state
// after every frame it draws. User text (trial labels) goes in as text only.
const replayData = JSON.parse(document.getElementById('replay-data').textContent);
const replayState = document.getElementById('replay-state');
const replayErrors = [];

function decodeColumns(column) {
  const bytes = atob(column.data);
  const values = new Float64Array(bytes.length / 2);
  for (let i = 0; i < values.length; ++i) {
    let v = bytes.charCodeAt(2 * i) | (bytes.charCodeAt(2 * i + 1) << 8);
    if (v >= 32768) v -= 65536;
    values[i] = v * column.scale[i % column.count];
  }
  return {count: column.count, values: values};
}

const trials = replayData.trials.map(function (t) {
  return {trial: t.trial, label: t.label, samples: t.samples, t0: t.t0, dt: t.dt,
          qpos: decodeColumns(t.qpos), reference: decodeColumns(t.reference),
          force: decodeColumns(t.force)};
});
const timeStart = trials[0].t0;
const timeEnd = trials[0].t0 + trials[0].dt * (trials[0].samples - 1);

// Linear interpolation between ILC samples (clamped to the trial).
function sampleAt(trial, columns, t) {
  const x = Math.min(Math.max((t - trial.t0) / trial.dt, 0), trial.samples - 1);
  const i = Math.min(Math.floor(x), trial.samples - 2);
  const f = x - i;
  const out = new Array(columns.count);
  for (let j = 0; j < columns.count; ++j) {
    const a = columns.values[i * columns.count + j];
    const b = columns.values[(i + 1) * columns.count + j];
    out[j] = a + (b - a) * f;
  }
  return out;
}

// MuJoCo quaternions are w x y z.
function quat(q) {
  return new THREE.Quaternion(q[1], q[2], q[3], q[0]).normalize();
}
function vec(p) { return new THREE.Vector3(p[0], p[1], p[2]); }

// ZYX Euler angles (roll, pitch, yaw), as hbird's output_rad, to w x y z.
function eulerZyxToQuat(roll, pitch, yaw) {
  const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(roll, pitch, yaw, 'ZYX'));
  return [q.w, q.x, q.y, q.z];
}

const geometry = replayData.geometry;
const bodies = geometry.bodies;
// A body moves if it or an ancestor has a joint: only those get ghosts.
const moving = bodies.map(function () { return false; });
for (let b = 1; b < bodies.length; ++b) {
  moving[b] = bodies[b].joints.length > 0 || moving[bodies[b].parent];
}
let ballJoint = null;  // the stand's joint: the reference ghost poses it
bodies.forEach(function (body) {
  body.joints.forEach(function (j) { if (j.type === 'ball' && !ballJoint) ballJoint = j; });
});

// World matrices of every body for qpos (forward kinematics as MuJoCo).
function bodyMatrices(qpos) {
  const world = [new THREE.Matrix4()];
  for (let b = 1; b < bodies.length; ++b) {
    const body = bodies[b];
    const m = world[body.parent].clone();
    m.multiply(new THREE.Matrix4().compose(vec(body.pos), quat(body.quat), new THREE.Vector3(1, 1, 1)));
    body.joints.forEach(function (j) {
      const a = qpos.slice(j.qposadr);
      const anchor = vec(j.pos);
      let motion = new THREE.Matrix4();
      if (j.type === 'free') {
        m.copy(new THREE.Matrix4().compose(vec(a), quat(a.slice(3)), new THREE.Vector3(1, 1, 1)));
        return;
      } else if (j.type === 'ball') {
        motion.makeRotationFromQuaternion(quat(a));
      } else if (j.type === 'hinge') {
        motion.makeRotationAxis(vec(j.axis).normalize(), a[0]);
      } else {
        motion.makeTranslation(j.axis[0] * a[0], j.axis[1] * a[0], j.axis[2] * a[0]);
      }
      m.multiply(new THREE.Matrix4().makeTranslation(anchor.x, anchor.y, anchor.z))
       .multiply(motion)
       .multiply(new THREE.Matrix4().makeTranslation(-anchor.x, -anchor.y, -anchor.z));
    });
    world.push(m);
  }
  return world;
}

function geomMesh(geom, material) {
  const s = geom.size;
  let shape;
  if (geom.type === 'sphere') {
    shape = new THREE.SphereGeometry(s[0], 24, 16);
  } else if (geom.type === 'ellipsoid') {
    shape = new THREE.SphereGeometry(1, 24, 16);
    shape.scale(s[0], s[1], s[2]);
  } else if (geom.type === 'capsule') {
    shape = new THREE.CapsuleGeometry(s[0], 2 * s[1], 6, 16);
    shape.rotateX(Math.PI / 2);  // three's axis is y, MuJoCo's z
  } else if (geom.type === 'cylinder') {
    shape = new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 24);
    shape.rotateX(Math.PI / 2);
  } else if (geom.type === 'box') {
    shape = new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
  } else {  // plane; size 0 means infinite: draw 6 m
    shape = new THREE.PlaneGeometry(2 * (s[0] || 3), 2 * (s[1] || 3));
  }
  const mesh = new THREE.Mesh(shape, material);
  mesh.position.copy(vec(geom.pos));
  mesh.quaternion.copy(quat(geom.quat));
  return mesh;
}

const canvas = document.getElementById('replay-canvas');
const renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true, preserveDrawingBuffer: true});
renderer.setPixelRatio(1);
renderer.setSize(canvas.width, canvas.height, false);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xe8ecf0);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(1.5, -1.0, 3.0);
scene.add(sun);

// One set of body groups per pose: the trial, the ghost trial, the
// reference. Ghosts draw only moving bodies, translucent in one colour.
function bodySet(ghostColour) {
  const groups = bodies.map(function (_, b) {
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    group.visible = !ghostColour || moving[b];
    scene.add(group);
    return group;
  });
  geometry.geoms.forEach(function (geom) {
    // Ghosts skip what is translucent already (propeller discs).
    if (ghostColour && (!moving[geom.body] || geom.rgba[3] < 1)) return;
    const c = geom.rgba;
    const material = ghostColour
      ? new THREE.MeshLambertMaterial({color: ghostColour, transparent: true, opacity: 0.35, depthWrite: false})
      : new THREE.MeshLambertMaterial({color: new THREE.Color(c[0], c[1], c[2]), transparent: c[3] < 1, opacity: c[3]});
    groups[geom.body].add(geomMesh(geom, material));
  });
  return {
    groups: groups,
    pose: function (qpos) {
      const world = bodyMatrices(qpos);
      groups.forEach(function (g, b) { g.matrix.copy(world[b]); g.matrixWorldNeedsUpdate = true; });
      return world;
    },
    show: function (visible) {
      groups.forEach(function (g, b) { g.visible = visible && (!ghostColour || moving[b]); });
    }
  };
}
const mainSet = bodySet(null);
// Colours no part of the model has (its props are blue and green); the
// reference is magenta as in hbird's videos.
const ghostSet = bodySet(0x303030);
const referenceSet = bodySet(0xff26d9);
const gustArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.2, 0xff7f0e, 0.05, 0.03);
scene.add(gustArrow);

// The first MJCF camera as the starting view, orbiting the first moving
// body (z up, as MuJoCo).
const camera = new THREE.PerspectiveCamera(45, canvas.width / canvas.height, 0.01, 50);
camera.up.set(0, 0, 1);
const firstMoving = Math.max(1, moving.indexOf(true));
const target = new THREE.Vector3().setFromMatrixPosition(bodyMatrices(trials[0].qpos.values.slice(0, geometry.nq))[firstMoving]);
const orbit = {azimuth: -0.6, elevation: 0.5, distance: 1.2};
if (geometry.cameras.length > 0) {
  const offset = vec(geometry.cameras[0].pos).sub(target);
  orbit.distance = offset.length();
  orbit.azimuth = Math.atan2(offset.y, offset.x);
  orbit.elevation = Math.asin(offset.z / orbit.distance);
}
function placeCamera() {
  const e = Math.min(Math.max(orbit.elevation, -1.5), 1.5);
  camera.position.set(
    target.x + orbit.distance * Math.cos(e) * Math.cos(orbit.azimuth),
    target.y + orbit.distance * Math.cos(e) * Math.sin(orbit.azimuth),
    target.z + orbit.distance * Math.sin(e));
  camera.lookAt(target);
}
let dragging = null;
canvas.addEventListener('pointerdown', function (e) { dragging = {x: e.clientX, y: e.clientY}; canvas.setPointerCapture(e.pointerId); });
canvas.addEventListener('pointerup', function () { dragging = null; });
canvas.addEventListener('pointermove', function (e) {
  if (!dragging) return;
  orbit.azimuth -= (e.clientX - dragging.x) * 0.01;
  orbit.elevation += (e.clientY - dragging.y) * 0.01;
  dragging = {x: e.clientX, y: e.clientY};
  requestDraw();
});
canvas.addEventListener('wheel', function (e) {
  e.preventDefault();
  orbit.distance = Math.min(Math.max(orbit.distance * Math.exp(e.deltaY * 0.001), 0.2), 10);
  requestDraw();
}, {passive: false});

const controls = {
  play: document.getElementById('replay-play'),
  time: document.getElementById('replay-time'),
  clock: document.getElementById('replay-clock'),
  speed: document.getElementById('replay-speed'),
  trial: document.getElementById('replay-trial'),
  ghost: document.getElementById('replay-ghost'),
  reference: document.getElementById('replay-reference'),
  gust: document.getElementById('replay-gust')
};
controls.ghost.appendChild(new Option('none', '-1'));
trials.forEach(function (t, i) {
  controls.trial.appendChild(new Option(t.label, String(i)));  // text, never markup
  controls.ghost.appendChild(new Option(t.label, String(i)));
});
// Trial 1 against the last, the ghost being trial 1.
const view = {trial: trials.length - 1, ghost: trials.length > 1 ? 0 : -1,
              time: timeStart + 0.5 * (timeEnd - timeStart), playing: false,
              speed: 1, frames: 0, lastNow: null};
controls.trial.value = String(view.trial);
controls.ghost.value = String(view.ghost);

// Time plots of the page: a red cursor at the replay's time; a click seeks.
const timePlots = Array.prototype.map.call(document.querySelectorAll('img[data-time-axis]'), function (img) {
  const axis = img.getAttribute('data-time-axis').split(' ').map(Number);
  const figure = img.closest('figure');
  figure.classList.add('time-plot');
  const cursor = document.createElement('div');
  cursor.className = 'time-cursor';
  figure.appendChild(cursor);
  img.addEventListener('click', function (e) {
    const r = img.getBoundingClientRect();
    const fraction = ((e.clientX - r.left) / r.width - axis[2]) / (axis[3] - axis[2]);
    seek(axis[0] + fraction * (axis[1] - axis[0]));
  });
  return {img: img, axis: axis, cursor: cursor};
});
function moveCursors() {
  timePlots.forEach(function (p) {
    const fraction = (view.time - p.axis[0]) / (p.axis[1] - p.axis[0]);
    const x = p.axis[2] + Math.min(Math.max(fraction, 0), 1) * (p.axis[3] - p.axis[2]);
    p.cursor.style.left = (p.img.offsetLeft + x * p.img.clientWidth) + 'px';
    p.cursor.style.top = p.img.offsetTop + 'px';
    p.cursor.style.height = p.img.clientHeight + 'px';
  });
}

let largestForce = 0;
function measureForces() {
  largestForce = 0;
  const f = trials[view.trial].force;
  for (let i = 0; i < f.values.length; i += 3) {
    largestForce = Math.max(largestForce, Math.hypot(f.values[i], f.values[i + 1], f.values[i + 2]));
  }
}

let lastQpos = [];
function draw() {
  const trial = trials[view.trial];
  const qpos = sampleAt(trial, trial.qpos, view.time);
  lastQpos = qpos;
  const world = mainSet.pose(qpos);
  ghostSet.show(view.ghost >= 0);
  if (view.ghost >= 0) ghostSet.pose(sampleAt(trials[view.ghost], trials[view.ghost].qpos, view.time));
  referenceSet.show(controls.reference.checked && ballJoint !== null);
  if (ballJoint !== null) {
    const r = sampleAt(trial, trial.reference, view.time);
    const q = qpos.slice();
    const w = eulerZyxToQuat(r[0], r[1], r[2]);
    for (let j = 0; j < 4; ++j) q[ballJoint.qposadr + j] = w[j];
    referenceSet.pose(q);
  }
  const force = sampleAt(trial, trial.force, view.time);
  const size = Math.hypot(force[0], force[1], force[2]);
  gustArrow.visible = controls.gust.checked && size > 1e-9 && largestForce > 0;
  if (gustArrow.visible) {
    // From above the hub, so the hub never hides it; 0.3 m at the largest.
    const origin = new THREE.Vector3().setFromMatrixPosition(world[firstMoving]).add(new THREE.Vector3(0, 0, 0.08));
    gustArrow.position.copy(origin);
    gustArrow.setDirection(new THREE.Vector3(force[0], force[1], force[2]).normalize());
    gustArrow.setLength(0.05 + 0.25 * size / largestForce, 0.05, 0.03);
  }
  placeCamera();
  renderer.render(scene, camera);
  view.frames += 1;
  controls.time.value = String(Math.round(1000 * (view.time - timeStart) / (timeEnd - timeStart)));
  controls.clock.textContent = 't = ' + view.time.toFixed(2) + ' s of ' + timeEnd.toFixed(2) + ' s';
  controls.play.textContent = view.playing ? 'Pause' : 'Play';
  moveCursors();
  const bodyQuat = new THREE.Quaternion().setFromRotationMatrix(world[firstMoving]);
  replayState.textContent = JSON.stringify({
    ready: true, trial: trial.trial, ghost: view.ghost >= 0 ? trials[view.ghost].trial : null,
    time: view.time, playing: view.playing, frames: view.frames, qpos: qpos,
    bodyQuat: [bodyQuat.w, bodyQuat.x, bodyQuat.y, bodyQuat.z],
    gustVisible: gustArrow.visible, errors: replayErrors
  });
}

let drawPending = false;
function requestDraw() {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(frame);
}
function frame(now) {
  drawPending = false;
  if (view.playing) {
    if (view.lastNow !== null) {
      view.time += (now - view.lastNow) / 1000 * view.speed;
      if (view.time > timeEnd) view.time = timeStart;
    }
    view.lastNow = now;
  }
  draw();
  if (view.playing) requestDraw();
}
function seek(t) {
  view.time = Math.min(Math.max(t, timeStart), timeEnd);
  draw();
}
function selectTrial(index) {
  view.trial = index;
  controls.trial.value = String(index);
  measureForces();
  draw();
}
function setGhost(index) {
  view.ghost = index;
  controls.ghost.value = String(index);
  draw();
}
function play(on) {
  view.playing = on;
  view.lastNow = null;
  if (on) requestDraw(); else draw();
}
controls.play.addEventListener('click', function () { play(!view.playing); });
controls.time.addEventListener('input', function () {
  seek(timeStart + Number(controls.time.value) / 1000 * (timeEnd - timeStart));
});
controls.speed.addEventListener('change', function () { view.speed = Number(controls.speed.value); });
controls.trial.addEventListener('change', function () { selectTrial(Number(controls.trial.value)); });
controls.ghost.addEventListener('change', function () { setGhost(Number(controls.ghost.value)); });
controls.reference.addEventListener('change', draw);
controls.gust.addEventListener('change', draw);
window.addEventListener('resize', moveCursors);
window.addEventListener('load', moveCursors);

// For tests and for people at the console: trials by their number.
function indexOfTrial(number) {
  return trials.findIndex(function (t) { return t.trial === number; });
}
window.hbirdReplay = {
  seek: seek,
  selectTrial: function (number) { selectTrial(indexOfTrial(number)); },
  setGhost: function (number) { setGhost(number === null ? -1 : indexOfTrial(number)); },
  play: function () { play(true); },
  pause: function () { play(false); },
  state: function () { return JSON.parse(replayState.textContent); },
  timeRange: [timeStart, timeEnd],
  trials: trials.map(function (t) { return t.trial; })
};
measureForces();
draw();
