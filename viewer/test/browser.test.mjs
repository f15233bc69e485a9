// Browser tests of the `asymov view` page, in Debian's headless Chromium (registered with ctest
// in tests/viewer/CMakeLists.txt):
//
//   node browser.test.mjs SCENARIO --asymov BIN --source DIR --work DIR
//
//   world   the page of examples/worlds/forklift-room.yaml: no console error, no network
//           request, a canvas that is not blank, no timeline, names on hover
//   replay  a synthetic replay (the forklift drives along a straight line, then lifts): the step
//           list equals the steps of the replay file and highlights the current one; moving the
//           slider moves the robot (screenshots differ where the robot is and are equal
//           elsewhere); the roadmap toggle adds draw calls and points
//   big     10 robots, 10,000 roadmap nodes, 100 steps: plays it and reports frame times
//
// Exits 77 (ctest: skipped) when Chromium is absent, unless CI=true, where that fails.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

import { chromiumAvailable, chromiumPath, launch, openViewer, requireModule } from '../tools/browser.mjs';

const [scenario, ...rest] = process.argv.slice(2);
const opt = (name) => {
  const i = rest.indexOf(name);
  if (i < 0 || i + 1 >= rest.length) throw new Error(`missing ${name}`);
  return rest[i + 1];
};
const asymov = opt('--asymov');
const source = opt('--source');
const work = path.resolve(opt('--work'));
fs.mkdirSync(work, { recursive: true });

if (!chromiumAvailable()) {
  if (process.env.CI === 'true') {
    console.error(`FAILED: ${chromiumPath} is missing, and CI=true requires the browser tests to run`);
    process.exit(1);
  }
  console.log(`SKIPPED: ${chromiumPath} not found; install Debian's chromium (scripts/packages.txt) to run the browser tests`);
  process.exit(77);
}
const { PNG } = requireModule('pngjs');

function view(world, out, replay) {
  const args = ['view', world, '-o', out];
  if (replay) args.push('--replay', replay);
  execFileSync(asymov, args, { stdio: 'inherit' });
  return out;
}

async function canvasShot(page) {
  const box = await page.evaluate(() => window.asymovViewer.canvasBox());
  const png = PNG.sync.read(await page.screenshot({ clip: box }));
  return { png, box };
}

// Counts pixels of two same-sized screenshots that differ, inside and outside the rectangles.
function compare(a, b, rects) {
  assert.equal(a.width, b.width);
  assert.equal(a.height, b.height);
  let inside = 0;
  let outside = 0;
  let outsideTotal = 0;
  for (let y = 0; y < a.height; ++y) {
    for (let x = 0; x < a.width; ++x) {
      const i = (y * a.width + x) * 4;
      const differs = a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2];
      const inRect = rects.some((r) => x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height);
      if (inRect) inside += differs;
      else { outside += differs; outsideTotal += 1; }
    }
  }
  return { inside, outside, outsideTotal };
}

// Rectangle of a robot on the canvas screenshot, grown by `margin` pixels.
async function robotRect(page, name, canvas, margin) {
  const b = await page.evaluate((n) => window.asymovViewer.screenBox(n), name);
  return { x: Math.floor(b.x - canvas.x - margin), y: Math.floor(b.y - canvas.y - margin),
    width: Math.ceil(b.width + 2 * margin), height: Math.ceil(b.height + 2 * margin) };
}

function distinctColours(png) {
  const colours = new Set();
  for (let i = 0; i < png.data.length; i += 4 * 7) colours.add((png.data[i] << 16) | (png.data[i + 1] << 8) | png.data[i + 2]);
  return colours.size;
}

const checks = [];
function check(name, fn) { checks.push({ name, fn }); }

async function run() {
  const browser = await launch();
  let failed = 0;
  try {
    for (const { name, fn } of checks) {
      try {
        await fn(browser.context);
        console.log(`ok   ${scenario}: ${name}`);
      } catch (e) {
        failed += 1;
        console.log(`FAIL ${scenario}: ${name}\n${e.stack ?? e}`);
      }
    }
  } finally {
    await browser.close();
  }
  console.log(`${checks.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

const forkliftRoom = path.join(source, 'examples', 'worlds', 'forklift-room.yaml');

if (scenario === 'world') {
  check('the forklift-room page shows the static world', async (context) => {
    const file = view(forkliftRoom, path.join(work, 'forklift-room.html'));
    const { page, errors } = await openViewer(context, file);
    assert.equal(await page.evaluate(() => document.getElementById('error').hidden), true, 'the page shows an error');
    assert.equal(await page.evaluate(() => document.getElementById('timeline').hidden), true, 'a world alone has no timeline');
    assert.equal(await page.evaluate(() => window.asymovViewer.duration), 0);
    const info = await page.evaluate(() => window.asymovViewer.render());
    // floor 1 + outer walls 4 + wall 6 + shelf 3 + forklift 6 + box 4 shapes
    assert.equal(info.calls, 24, `draw calls of the static world: ${JSON.stringify(info)}`);
    const { png } = await canvasShot(page);
    const colours = distinctColours(png);
    assert.ok(colours > 20, `the canvas looks blank: ${colours} distinct colours`);
    // Names on hover: the pointer over the forklift shows its name.
    const canvas = await page.evaluate(() => window.asymovViewer.canvasBox());
    const b = await page.evaluate(() => window.asymovViewer.screenBox('forklift-1'));
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
    await page.waitForFunction(() => !document.getElementById('tooltip').hidden, null, { timeout: 5000 });
    const tip = await page.evaluate(() => document.getElementById('tooltip').textContent);
    assert.match(tip, /^forklift-1\//, `tooltip '${tip}'`);
    await page.mouse.move(canvas.x + 2, canvas.y + 2);  // the wall-free corner: background
    await page.waitForFunction(() => document.getElementById('tooltip').hidden, null, { timeout: 5000 });
    assert.deepEqual(errors, []);
  });
  check('every shape kind is drawn, a translucent colour too', async (context) => {
    const stl = ['solid tetra',
      ...[[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [0, 0, 1], [1, 0, 0]], [[0, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [0, 0, 1], [0, 1, 0]]]
        .map((t) => ` facet normal 0 0 0\n  outer loop\n${t.map((v) => `   vertex ${v.join(' ')}`).join('\n')}\n  endloop\n endfacet`),
      'endsolid tetra', ''].join('\n');
    fs.writeFileSync(path.join(work, 'tetra.stl'), stl);
    fs.writeFileSync(path.join(work, 'shapes.yaml'), `asymov_world: 1
name: shapes
workspace: {min: [-3, -3, 0], max: [3, 3, 2]}
static:
  - name: things
    shapes:
      - {name: a-box, box: {size: [0.5, 0.5, 0.5]}, pose: {xyz: [-1.5, 0, 0.25]}, color: "#cc3333"}
      - {name: a-cylinder, cylinder: {radius: 0.25, length: 1}, pose: {xyz: [-0.5, 0, 0.5]}, color: [0.2, 0.6, 0.2]}
      - {name: a-sphere, sphere: {radius: 0.3}, pose: {xyz: [0.5, 0, 0.3]}, color: [0.2, 0.3, 0.8, 0.5]}
      - {name: a-mesh, mesh: {file: tetra.stl, scale: 0.6}, pose: {xyz: [1.3, 0, 0]}}
`);
    const file = view(path.join(work, 'shapes.yaml'), path.join(work, 'shapes.html'));
    const { page, errors } = await openViewer(context, file);
    const info = await page.evaluate(() => window.asymovViewer.render());
    // Four shapes; three draws a translucent double-sided shape in two passes (back, front).
    assert.equal(info.calls, 5);
    assert.equal(await page.evaluate(() => window.asymovViewer.data.meshes[0].indices.length), 12);
    const { png } = await canvasShot(page);
    assert.ok(distinctColours(png) > 20, 'the canvas looks blank');
    assert.deepEqual(errors, []);
  });
} else if (scenario === 'replay') {
  // The forklift drives 3 m along +x in 4 s, then lifts its forks by 0.8 m in 2 s.
  const replay = {
    asymov_replay: 1,
    title: 'synthetic straight line',
    tracks: [{ robot: 'forklift-1', times: [0, 4, 6], configurations: [[-5, 0, 0, 0], [-2, 0, 0, 0], [-2, 0, 0, 0.8]] }],
    steps: [
      { label: '(goto forklift-1 start middle)', robots: ['forklift-1'], start: 0, end: 4 },
      { label: '(lift forklift-1)', robots: ['forklift-1'], start: 4, end: 6 },
    ],
    roadmaps: [{ name: 'forklift-1/empty', robot: 'forklift-1', nodes: [], edges: [] }],
  };
  const nx = 20;
  const ny = 10;
  for (let i = 0; i < nx; ++i) {
    for (let j = 0; j < ny; ++j) {
      replay.roadmaps[0].nodes.push([-7 + 0.35 * i, -3 + 0.6 * j, 0, 0]);
      const k = i * ny + j;
      if (i + 1 < nx) replay.roadmaps[0].edges.push([k, k + ny]);
      if (j + 1 < ny) replay.roadmaps[0].edges.push([k, k + 1]);
    }
  }
  const replayFile = path.join(work, 'straight-line.replay.json');
  fs.writeFileSync(replayFile, JSON.stringify(replay));
  let file;

  check('the step list equals the steps of the replay', async (context) => {
    file = view(forkliftRoom, path.join(work, 'straight-line.html'), replayFile);
    const { page, errors } = await openViewer(context, file);
    assert.equal(await page.evaluate(() => document.getElementById('timeline').hidden), false);
    const labels = await page.evaluate(() => [...document.querySelectorAll('#steps li .label')].map((e) => e.textContent));
    assert.deepEqual(labels, replay.steps.map((s) => s.label));
    assert.equal(await page.evaluate(() => window.asymovViewer.duration), 6);
    assert.deepEqual(await page.evaluate(() => window.asymovViewer.currentSteps()), [0]);
    await page.locator('#slider').fill('5');
    assert.deepEqual(await page.evaluate(() => window.asymovViewer.currentSteps()), [1]);
    assert.equal(await page.evaluate(() => document.querySelector('#actions td').textContent), '(lift forklift-1)');
    assert.equal(await page.evaluate(() => document.querySelector('#steps li.current .label').textContent), '(lift forklift-1)');
    assert.deepEqual(errors, []);
  });

  check('moving the slider moves the robot and nothing else', async (context) => {
    const { page, errors } = await openViewer(context, file);
    await page.locator('#slider').fill('0');
    const before = await canvasShot(page);
    const rect0 = await robotRect(page, 'forklift-1', before.box, 6);
    await page.locator('#slider').fill('3');
    assert.equal(await page.evaluate(() => window.asymovViewer.time()), 3);
    const after = await canvasShot(page);
    const rect1 = await robotRect(page, 'forklift-1', after.box, 6);
    assert.ok(rect1.x > rect0.x + 20, `the robot did not move right on screen: ${JSON.stringify([rect0, rect1])}`);
    const diff = compare(before.png, after.png, [rect0, rect1]);
    assert.ok(diff.inside > 2000, `too few pixels changed where the robot is: ${JSON.stringify(diff)}`);
    assert.equal(diff.outside, 0, `pixels changed where nothing moves: ${JSON.stringify(diff)}`);
    assert.ok(diff.outsideTotal > 0.5 * before.png.width * before.png.height);
    // Back to t = 0: the very same picture.
    await page.locator('#slider').fill('0');
    const again = await canvasShot(page);
    assert.equal(compare(before.png, again.png, []).outside, 0, 'the same time gives another picture');
    assert.deepEqual(errors, []);
  });

  check('the roadmap toggle adds geometry', async (context) => {
    const { page, errors } = await openViewer(context, file);
    const off = await page.evaluate(() => window.asymovViewer.render());
    await page.locator('input[data-roadmap="forklift-1/empty"]').check();
    const on = await page.evaluate(() => window.asymovViewer.render());
    assert.equal(on.calls, off.calls + 2, `nodes and edges: one draw call each: ${JSON.stringify([off, on])}`);
    assert.equal(on.points, off.points + nx * ny);
    assert.equal(on.lines, off.lines + replay.roadmaps[0].edges.length);
    await page.locator('input[data-roadmap="forklift-1/empty"]').uncheck();
    const offAgain = await page.evaluate(() => window.asymovViewer.render());
    assert.deepEqual([offAgain.calls, offAgain.points, offAgain.lines, offAgain.triangles], [off.calls, off.points, off.lines, off.triangles]);
    // The path toggle hides the robot's path.
    await page.locator('input[data-path="forklift-1"]').uncheck();
    const noPath = await page.evaluate(() => window.asymovViewer.render());
    assert.equal(noPath.calls, off.calls - 1);
    assert.deepEqual(errors, []);
  });

  check('play runs the replay to its end', async (context) => {
    const { page, errors } = await openViewer(context, file);
    await page.keyboard.press('Space');
    assert.equal(await page.evaluate(() => window.asymovViewer.playing()), true, 'space does not start playback');
    await page.keyboard.press('Space');
    assert.equal(await page.evaluate(() => window.asymovViewer.playing()), false, 'space does not pause');
    await page.selectOption('#speed', '8');
    await page.click('#play');
    await page.waitForFunction(() => window.asymovViewer.time() >= 6, null, { timeout: 10000 });
    assert.equal(await page.evaluate(() => document.getElementById('play').textContent), 'Play');
    assert.deepEqual(errors, []);
  });
} else if (scenario === 'solution') {
  // A real solution: forklift problem 1 solved by `asymov solve --html`, its steps as in result.json.
  const out = path.join(work, 'problem1');
  const page1 = path.join(work, 'problem1.html');
  execFileSync(asymov, ['solve', path.join(source, 'examples', 'forklifts', 'problem1.links.yaml'), '--seed', '5',
    '--out', out, '--html', page1, '-q'], { stdio: 'inherit' });
  const result = JSON.parse(fs.readFileSync(path.join(out, 'result.json'), 'utf8'));

  check('the solution page lists the steps of result.json and replays them', async (context) => {
    const { page, errors } = await openViewer(context, page1);
    assert.equal(await page.evaluate(() => document.getElementById('error').hidden), true, 'the page shows an error');
    const labels = await page.evaluate(() => [...document.querySelectorAll('#steps li .label')].map((e) => e.textContent));
    assert.deepEqual(labels, result.steps.map((s) => s.action));
    const { png } = await canvasShot(page);
    assert.ok(distinctColours(png) > 20, 'the canvas looks blank');
    // forklift-2 moves during its first step: two times in it give different pictures where it is.
    const first = result.steps.find((s) => s.robot === 'forklift-2' && s.kind === 'motion');
    assert.ok(first, 'no motion of forklift-2');
    await page.locator('#slider').fill(String(first.start));
    const before = await canvasShot(page);
    const rect0 = await robotRect(page, 'forklift-2', before.box, 6);
    await page.locator('#slider').fill(String(first.end));
    const after = await canvasShot(page);
    const rect1 = await robotRect(page, 'forklift-2', after.box, 6);
    const diff = compare(before.png, after.png, [rect0, rect1]);
    assert.ok(diff.inside > 500, `forklift-2 did not move on screen: ${JSON.stringify(diff)}`);
    // The roadmaps of the solve are in the page, hidden until toggled.
    const off = await page.evaluate(() => window.asymovViewer.render());
    await page.locator('input[data-roadmap="forklift-2/transit"]').check();
    const on = await page.evaluate(() => window.asymovViewer.render());
    assert.ok(on.points > off.points, `the roadmap toggle added no nodes: ${JSON.stringify([off, on])}`);
    assert.deepEqual(errors, []);
  });
} else if (scenario === 'big') {
  // 10 forklifts in one hall, each with a 1,000-node roadmap and a 10-step plan.
  const robots = 10;
  const nodesPerRoadmap = 1000;
  const stepsPerRobot = 10;
  const model = fs.readFileSync(forkliftRoom, 'utf8');
  const modelsSection = model.slice(model.indexOf('models:'), model.indexOf('robots:'));
  let yaml = 'asymov_world: 1\nname: big-hall\nworkspace: {min: [-20, -20, 0], max: [20, 20, 3]}\n';
  yaml += 'static:\n  - name: floor\n    collides: false\n    color: [0.85, 0.85, 0.8]\n    shapes: [{box: {size: [40, 40, 0.02]}, pose: {xyz: [0, 0, -0.01]}}]\n';
  yaml += modelsSection + 'robots:\n';
  for (let r = 0; r < robots; ++r) yaml += `  - {name: forklift-${r}, model: forklift, initial: {base: [-15, ${-18 + 4 * r}, 0]}}\n`;
  const worldFile = path.join(work, 'big-hall.yaml');
  fs.writeFileSync(worldFile, yaml);
  const replay = { asymov_replay: 1, tracks: [], steps: [], roadmaps: [] };
  let seed = 1;
  const random = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647; };
  for (let r = 0; r < robots; ++r) {
    const y = -18 + 4 * r;
    const times = [];
    const configurations = [];
    for (let s = 0; s <= stepsPerRobot; ++s) {
      times.push(s * 2);
      configurations.push([-15 + 3 * s, y + Math.sin(s + r), 0.3 * s, (s % 2) * 0.5]);
      if (s > 0) replay.steps.push({ label: `(goto forklift-${r} p${s - 1} p${s})`, robots: [`forklift-${r}`], start: (s - 1) * 2, end: s * 2 });
    }
    replay.tracks.push({ robot: `forklift-${r}`, times, configurations });
    // Like a PRM's: a jittered 100 x 10 grid along the robot's lane, edges to the near nodes.
    const nodes = [];
    const edges = [];
    const columns = nodesPerRoadmap / 10;
    for (let i = 0; i < columns; ++i) {
      for (let j = 0; j < 10; ++j) {
        nodes.push([-19 + 0.38 * (i + random()), y - 2 + 0.4 * (j + random()), 6.28 * random(), 1.4 * random()]);
        const k = i * 10 + j;
        if (j > 0) edges.push([k - 1, k]);
        if (i > 0) edges.push([k - 10, k]);
        if (i > 0 && j > 0) edges.push([k - 11, k]);
      }
    }
    replay.roadmaps.push({ name: `forklift-${r}/free`, robot: `forklift-${r}`, nodes, edges });
  }
  const replayFile = path.join(work, 'big-hall.replay.json');
  fs.writeFileSync(replayFile, JSON.stringify(replay));

  check('10 robots, 10,000 roadmap nodes, 100 steps replay at interactive rates', async (context) => {
    const file = view(worldFile, path.join(work, 'big-hall.html'), replayFile);
    const { page, errors } = await openViewer(context, file);
    assert.equal((await page.evaluate(() => window.asymovViewer.stepLabels())).length, 100);
    // CPU side of a frame: pose every link for a new time and submit the draw calls.
    const cpuFrame = () => page.evaluate(() => {
      const v = window.asymovViewer;
      const t0 = performance.now();
      for (let i = 0; i < 50; ++i) v.setTime((i / 50) * v.duration);
      return (performance.now() - t0) / 50;
    });
    // A whole frame: the same, waiting until the pixels are there (readPixels of one pixel).
    const fullFrame = () => page.evaluate(() => {
      const v = window.asymovViewer;
      const gl = document.querySelector('#viewport canvas').getContext('webgl2');
      const pixel = new Uint8Array(4);
      const t0 = performance.now();
      for (let i = 0; i < 10; ++i) {
        v.setTime((i / 10) * v.duration);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      }
      return (performance.now() - t0) / 10;
    });
    // Playback as a user sees it: the intervals between animation frames for 4 s.
    const playback = async () => {
      await page.evaluate(() => { const v = window.asymovViewer; v.setTime(0); v.clearFrameTimes(); v.setSpeed(1); v.play(); });
      await page.waitForTimeout(4000);
      const frames = await page.evaluate(() => { window.asymovViewer.pause(); return window.asymovViewer.frameTimes(); });
      frames.sort((a, b) => a - b);
      return { frames: frames.length, median: frames[Math.floor(frames.length / 2)] ?? Infinity, p95: frames[Math.floor(frames.length * 0.95)] ?? Infinity };
    };
    const fmt = (x) => x.toFixed(1);
    const report = {};
    for (const shown of [false, true]) {
      await page.evaluate((s) => window.asymovViewer.setRoadmapsVisible(s), shown);
      const info = await page.evaluate(() => window.asymovViewer.render());
      assert.equal(info.points, shown ? robots * nodesPerRoadmap : 0);
      report[shown ? 'roadmaps shown' : 'roadmaps hidden'] = { cpu: await cpuFrame(), full: await fullFrame(), calls: info.calls, ...(await playback()) };
    }
    const size = fs.statSync(file).size;
    console.log(`frame times, 1280x800 canvas, Chromium's software WebGL (SwiftShader), page ${(size / 1024).toFixed(0)} KiB:`);
    for (const [k, r] of Object.entries(report)) {
      console.log(`  ${k}: ${r.calls} draw calls; CPU per frame ${fmt(r.cpu)} ms; whole frame ${fmt(r.full)} ms; playback ${r.frames} frames in 4 s, median interval ${fmt(r.median)} ms, p95 ${fmt(r.p95)} ms`);
    }
    const hidden = report['roadmaps hidden'];
    const shown = report['roadmaps shown'];
    // What the page itself costs per frame stays far below a 60 Hz frame; the rest is the
    // (here software) rasteriser's.
    assert.ok(hidden.cpu < 16 && shown.cpu < 16, 'CPU time per frame above 16 ms');
    // A regression guard sized for software rendering on two cores (measured: about 33 ms).
    assert.ok(hidden.median < 150, `playback below 7 frames/s even without roadmaps: ${hidden.median} ms`);
    assert.ok(shown.frames >= 2, 'playback with every roadmap shown stalls');
    assert.equal(shown.calls, hidden.calls + 2 * robots, 'one draw call for the nodes and one for the edges of each roadmap');
    assert.deepEqual(errors, []);
  });
} else {
  console.error(`unknown scenario '${scenario}' (world, replay, big)`);
  process.exit(2);
}

await run();
