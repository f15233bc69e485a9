// Unit tests of the page's replay model (viewer/src/replay.js), with node's test runner.
import assert from 'node:assert/strict';
import test from 'node:test';

import { absentAt, activeSteps, currentActionPerRobot, interpolatePose, locate, trackPosesAt, validateReplay } from '../src/replay.js';

const close = (a, b, eps = 1e-9) => a.every((v, i) => Math.abs(v - b[i]) < eps);

test('locate finds the interval and the fraction, clamped at both ends', () => {
  const times = [0, 1, 3];
  assert.deepEqual(locate(times, -1), { index: 0, fraction: 0 });
  assert.deepEqual(locate(times, 0.5), { index: 0, fraction: 0.5 });
  assert.deepEqual(locate(times, 1), { index: 1, fraction: 0 });
  assert.deepEqual(locate(times, 2.5), { index: 1, fraction: 0.75 });
  assert.deepEqual(locate(times, 7), { index: 1, fraction: 1 });
  assert.deepEqual(locate([2], 5), { index: 0, fraction: 0 });
  assert.throws(() => locate([], 0));
});

test('a repeated time (a pause of zero length) does not divide by zero', () => {
  assert.deepEqual(locate([0, 1, 1, 2], 1), { index: 2, fraction: 0 });
});

test('positions interpolate linearly, orientations by slerp', () => {
  const s = Math.SQRT1_2;
  const a = [0, 0, 0, 0, 0, 0, 1];         // identity
  const b = [2, 4, 6, 0, 0, 1, 0];         // 180 degrees about z
  const out = new Array(7);
  interpolatePose(a, 0, b, 0, 0.5, out, 0);
  assert.ok(close(out, [1, 2, 3, 0, 0, s, s]), `${out}`);  // 90 degrees about z
  interpolatePose(a, 0, b, 0, 0, out, 0);
  assert.ok(close(out, a));
  interpolatePose(a, 0, b, 0, 1, out, 0);
  assert.ok(close(out, b));
});

test('slerp takes the short way when the quaternions have opposite signs', () => {
  const a = [0, 0, 0, 0, 0, 0, 1];
  const minusA = [0, 0, 0, 0, 0, 0, -1];  // the same rotation
  const out = new Array(7);
  interpolatePose(a, 0, minusA, 0, 0.5, out, 0);
  assert.ok(close(out, a));
});

test('a track gives every link its interpolated pose and holds at the ends', () => {
  const track = { robot: 0, times: [0, 2], poses: [[0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1], [2, 0, 0, 0, 0, 0, 1, 3, 0, 1, 0, 0, 0, 1]] };
  const out = new Float64Array(14);
  trackPosesAt(track, 1, out);
  assert.ok(close([...out], [1, 0, 0, 0, 0, 0, 1, 2, 0, 0.5, 0, 0, 0, 1]));
  trackPosesAt(track, 10, out);
  assert.ok(close([...out], track.poses[1]));
  trackPosesAt(track, -1, out);
  assert.ok(close([...out], track.poses[0]));
});

test('active steps and the current action of each robot', () => {
  const steps = [
    { label: 'a', robots: [0], start: 0, end: 2 },
    { label: 'b', robots: [1], start: 1, end: 3 },
    { label: 'c', robots: [0], start: 2, end: 3 },
  ];
  assert.deepEqual(activeSteps(steps, 1.5, 3), [0, 1]);
  assert.deepEqual(activeSteps(steps, 2, 3), [1, 2]);
  assert.deepEqual(activeSteps(steps, 3, 3), [1, 2]);  // the end keeps the last steps lit
  assert.deepEqual(currentActionPerRobot(steps, 3, 1.5, 3), [0, 1, -1]);
  assert.deepEqual(currentActionPerRobot(steps, 3, 2.5, 3), [2, 1, -1]);
});

test('validateReplay says what is wrong', () => {
  const robots = [{ name: 'r', links: [{}] }];
  const good = { duration: 1, tracks: [{ robot: 0, times: [0, 1], poses: [[0, 0, 0, 0, 0, 0, 1], [1, 0, 0, 0, 0, 0, 1]] }], steps: [] };
  validateReplay(good, robots);
  assert.throws(() => validateReplay({ ...good, tracks: [{ ...good.tracks[0], robot: 3 }] }, robots), /no robot 3/);
  assert.throws(() => validateReplay({ ...good, tracks: [{ ...good.tracks[0], times: [1, 0] }] }, robots), /times decrease/);
  assert.throws(() => validateReplay({ ...good, tracks: [{ ...good.tracks[0], poses: [[0], [0]] }] }, robots), /expected 7/);
  assert.throws(() => validateReplay({ ...good, steps: [{ start: 2, end: 1 }] }, robots), /ends before/);
  validateReplay({ ...good, absences: [{ robot: 0, from: 1, to: null }] }, robots);
  assert.throws(() => validateReplay({ ...good, absences: [{ robot: 2, from: 1, to: null }] }, robots), /absence 0: no robot 2/);
  assert.throws(() => validateReplay({ ...good, absences: [{ robot: 0, from: 2, to: 1 }] }, robots), /from <= to/);
});

test('an object is absent while from <= t < to, to the end when to is null', () => {
  const absences = [{ robot: 1, from: 2, to: 5 }, { robot: 2, from: 4, to: null }];
  assert.deepEqual(absentAt(absences, 3, 0), [false, false, false]);
  assert.deepEqual(absentAt(absences, 3, 2), [false, true, false]);
  assert.deepEqual(absentAt(absences, 3, 4.5), [false, true, true]);
  assert.deepEqual(absentAt(absences, 3, 5), [false, false, true]);
  assert.deepEqual(absentAt(absences, 3, 1e9), [false, false, true]);
  assert.deepEqual(absentAt(undefined, 2, 1), [false, false]);  // a replay without absences
});
