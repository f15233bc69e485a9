// The page of `asymov view`: reads the scene data embedded in the page (docs/viewer.md), shows
// the world, replays the timed trajectories when there are some, and offers the controls of
// the side panel. window.asymovViewer is a small hook for tests and for the still renderer.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { absentAt, activeSteps, currentActionPerRobot, trackPosesAt, validateReplay } from './replay.js';
import { applyPose, buildPath, buildRoadmap, buildWorld, paletteColor } from './scene.js';

const SUPPORTED_VERSION = 1;

function readData() {
  const text = document.getElementById('asymov-scene').textContent;
  const data = JSON.parse(text);
  if (data.format !== 'asymov-view') throw new Error('the page holds no asymov scene data');
  if (data.version !== SUPPORTED_VERSION) {
    throw new Error(`scene data version ${data.version}; this page reads version ${SUPPORTED_VERSION}`);
  }
  if (data.replay) validateReplay(data.replay, data.robots);
  return data;
}

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function formatTime(t) {
  return `${t.toFixed(2)} s`;
}

function start() {
  const data = readData();
  document.title = `${data.title} — asymov`;
  document.getElementById('title').textContent = data.title;

  // Renderer, camera, lights. z is up everywhere in asymov.
  const viewport = document.getElementById('viewport');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7);
  viewport.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-0.4, -0.7, 1.0);
  scene.add(sun);

  const world = buildWorld(data);
  scene.add(world.root);

  // Frame what is drawn (the workspace when nothing is), seen from the south-west and above.
  const ws = data.world.workspace;
  const bounds = new THREE.Box3().setFromObject(world.root);
  if (bounds.isEmpty()) bounds.set(new THREE.Vector3(...ws.min), new THREE.Vector3(...ws.max));
  const centre = bounds.getCenter(new THREE.Vector3());
  const extent = Math.max(bounds.getSize(new THREE.Vector3()).length(), 1e-3);
  const camera = new THREE.PerspectiveCamera(45, 1, extent / 1000, extent * 20);
  camera.up.set(0, 0, 1);
  const distance = (0.8 * extent / 2) / Math.sin((camera.fov * Math.PI) / 360);
  camera.position.copy(centre).add(new THREE.Vector3(-0.3, -0.75, 1.0).normalize().multiplyScalar(distance));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  // Roadmaps and paths, each behind a toggle.
  const toggles = document.getElementById('toggles');
  let dirty = true;
  const requestRender = () => { dirty = true; };
  function addToggle(label, object, checked) {
    const input = el('input', { type: 'checkbox' });
    input.checked = checked;
    object.visible = checked;
    input.addEventListener('change', () => { object.visible = input.checked; requestRender(); });
    const row = el('label', { class: 'toggle' });
    row.append(input, document.createTextNode(` ${label}`));
    toggles.append(row);
    return input;
  }
  const nodeSize = extent / 300;
  const roadmapObjects = data.roadmaps.map((roadmap, k) => {
    const object = buildRoadmap(roadmap, paletteColor(k, data.roadmaps.length), nodeSize);
    scene.add(object);
    const nodes = roadmap.nodes.length / 3;
    const edges = roadmap.edges.length / 2;
    const input = addToggle(`roadmap ${roadmap.name} (${nodes} nodes, ${edges} edges)`, object, false);
    input.dataset.roadmap = roadmap.name;
    return object;
  });
  const replay = data.replay;
  const pathObjects = [];
  if (replay) {
    replay.tracks.forEach((track, k) => {
      const robot = data.robots[track.robot];
      if (robot.object) return;
      const path = buildPath(track, paletteColor(k + 0.5, replay.tracks.length));
      scene.add(path);
      const input = addToggle(`path of ${robot.name}`, path, true);
      input.dataset.path = robot.name;
      pathObjects.push(path);
    });
  }
  if (toggles.children.length === 0) toggles.parentElement.hidden = true;

  // Replay state.
  const timeline = document.getElementById('timeline');
  const slider = document.getElementById('slider');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const timeLabel = document.getElementById('time');
  const stepList = document.getElementById('steps');
  const actions = document.getElementById('actions');
  let time = 0;
  let playing = false;
  let speed = 1;
  const duration = replay ? replay.duration : 0;
  const scratch = replay ? replay.tracks.map((t) => new Float64Array(t.poses[0].length)) : [];
  const stepItems = [];
  const actionCells = [];
  let shownStep = -1;

  function setTime(t) {
    time = Math.min(Math.max(t, 0), duration);
    replay.tracks.forEach((track, k) => {
      const poses = trackPosesAt(track, time, scratch[k]);
      const links = world.robots[track.robot].links;
      for (let i = 0; i < links.length; ++i) applyPose(links[i], poses, i * 7);
    });
    // Objects that are not there for a while (a door opened) are hidden meanwhile.
    const absent = absentAt(replay.absences, world.robots.length, time);
    for (const a of replay.absences || []) {
      for (const link of world.robots[a.robot].links) link.visible = !absent[a.robot];
    }
    slider.value = String(time);
    timeLabel.textContent = `${formatTime(time)} / ${formatTime(duration)}`;
    const activeList = activeSteps(replay.steps, time, duration);
    const active = new Set(activeList);
    stepItems.forEach((item, i) => item.classList.toggle('current', active.has(i)));
    // Keep the first current step in sight in a long list.
    const first = activeList.length ? activeList[0] : -1;
    if (first !== shownStep) {
      shownStep = first;
      if (first >= 0) stepItems[first].scrollIntoView({ block: 'nearest' });
    }
    const current = currentActionPerRobot(replay.steps, data.robots.length, time, duration);
    for (const { robot, cell } of actionCells) {
      cell.textContent = current[robot] >= 0 ? replay.steps[current[robot]].label : '—';
    }
    requestRender();
  }
  function setPlaying(p) {
    playing = p && duration > 0;
    if (playing && time >= duration) setTime(0);
    playButton.textContent = playing ? 'Pause' : 'Play';
  }

  if (replay) {
    timeline.hidden = false;
    document.getElementById('plan').hidden = false;
    slider.max = String(duration);
    slider.step = String(Math.max(duration / 2000, 1e-4));
    slider.addEventListener('input', () => { setPlaying(false); setTime(Number(slider.value)); });
    playButton.addEventListener('click', () => setPlaying(!playing));
    // Space plays and pauses, unless a control has the focus (it has its own use of the key).
    document.addEventListener('keydown', (e) => {
      if (e.code !== 'Space' || ['BUTTON', 'SELECT', 'INPUT'].includes(e.target.tagName)) return;
      e.preventDefault();
      setPlaying(!playing);
    });
    speedSelect.addEventListener('change', () => { speed = Number(speedSelect.value); });
    replay.steps.forEach((step, i) => {
      const names = step.robots.map((r) => data.robots[r].name).join(', ');
      const item = el('li', { title: `${formatTime(step.start)} – ${formatTime(step.end)}${names ? ` · ${names}` : ''}` });
      item.append(el('span', { class: 'label' }, step.label),
        el('span', { class: 'when' }, formatTime(step.start)));
      item.addEventListener('click', () => { setPlaying(false); setTime(step.start); });
      stepList.append(item);
      stepItems.push(item);
    });
    data.robots.forEach((robot, r) => {
      if (robot.object) return;
      const row = el('tr');
      const cell = el('td', { class: 'action' });
      row.append(el('th', {}, robot.name), cell);
      actions.append(row);
      actionCells.push({ robot: r, cell });
    });
    setTime(0);
  }

  // Names on hover.
  const tooltip = document.getElementById('tooltip');
  const raycaster = new THREE.Raycaster();
  const pointer = new THREE.Vector2();
  let hoverEvent = null;
  renderer.domElement.addEventListener('pointermove', (e) => { hoverEvent = e; });
  renderer.domElement.addEventListener('pointerleave', () => { hoverEvent = null; tooltip.hidden = true; });
  function updateHover() {
    if (!hoverEvent) return;
    const e = hoverEvent;
    hoverEvent = null;
    const rect = renderer.domElement.getBoundingClientRect();
    pointer.set(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    const hit = raycaster.intersectObjects(world.pickables, false)[0];
    if (hit) {
      tooltip.textContent = hit.object.userData.label;
      tooltip.style.left = `${e.clientX - rect.left + 14}px`;
      tooltip.style.top = `${e.clientY - rect.top + 14}px`;
      tooltip.hidden = false;
    } else {
      tooltip.hidden = true;
    }
  }

  function resize() {
    const w = viewport.clientWidth;
    const h = viewport.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    requestRender();
  }
  new ResizeObserver(resize).observe(viewport);
  resize();
  controls.addEventListener('change', requestRender);

  // The loop renders only when something changed; while playing that is every frame.
  const frameTimes = [];
  let last = performance.now();
  let frames = 0;
  function renderNow() {
    renderer.render(scene, camera);
    frames += 1;
    dirty = false;
  }
  function loop(now) {
    const dt = (now - last) / 1000;
    last = now;
    if (playing) {
      frameTimes.push(dt * 1000);
      if (frameTimes.length > 600) frameTimes.shift();
      setTime(time + dt * speed);
      if (time >= duration) setPlaying(false);
    }
    updateHover();
    if (dirty) renderNow();
    requestAnimationFrame(loop);
  }
  renderNow();
  requestAnimationFrame(loop);

  // The hook for tests and the still renderer.
  const project = new THREE.Vector3();
  window.asymovViewer = {
    ready: true,
    data,
    duration,
    time: () => time,
    setTime: (t) => {
      if (!replay) throw new Error('this page has no replay');
      setPlaying(false);
      setTime(t);
      renderNow();
    },
    play: () => setPlaying(true),
    playing: () => playing,
    pause: () => setPlaying(false),
    setSpeed: (s) => { speed = s; speedSelect.value = String(s); },
    render: () => { renderNow(); return { ...renderer.info.render }; },
    frames: () => frames,
    // Milliseconds between the last animation frames of playback (at most 600).
    frameTimes: () => frameTimes.slice(),
    clearFrameTimes: () => { frameTimes.length = 0; },
    setRoadmapsVisible: (v) => {
      roadmapObjects.forEach((o) => { o.visible = v; });
      toggles.querySelectorAll('input[data-roadmap]').forEach((i) => { i.checked = v; });
      renderNow();
    },
    // The box on the canvas, in CSS pixels, that a robot or object covers now.
    screenBox: (name) => {
      const robot = world.robots.find((r) => r.name === name);
      if (!robot) throw new Error(`no robot or object '${name}'`);
      const box = new THREE.Box3().setFromObject(robot.group);
      const rect = renderer.domElement.getBoundingClientRect();
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      for (let c = 0; c < 8; ++c) {
        project.set(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z);
        project.project(camera);
        const x = rect.left + ((project.x + 1) / 2) * rect.width;
        const y = rect.top + ((1 - project.y) / 2) * rect.height;
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
      return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
    },
    canvasBox: () => {
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.left, y: r.top, width: r.width, height: r.height };
    },
    stepLabels: () => stepItems.map((i) => i.querySelector('.label').textContent),
    currentSteps: () => stepItems.flatMap((item, i) => (item.classList.contains('current') ? [i] : [])),
  };
}

try {
  start();
} catch (error) {
  const box = document.getElementById('error');
  box.textContent = `This page cannot show its scene: ${error.message}`;
  box.hidden = false;
  throw error;
}
