// The timed-replay model of the page: link poses at keyframes, interpolated in time, and the
// plan steps active at a time. Pure functions on the scene data (docs/viewer.md), no three.js,
// so that node's test runner checks them (viewer/test/replay.test.mjs).
//
// A pose is 7 numbers [x, y, z, qx, qy, qz, qw]. A track gives, for one robot or object,
// increasing keyframe times and, per keyframe, the poses of all its links one after the other
// (links * 7 numbers). Before its first keyframe a track holds its first poses, after its last
// one its last poses; in between, positions are interpolated linearly and orientations by
// spherical linear interpolation (shortest arc).

export const POSE_SIZE = 7;

// Index i of the keyframe interval [times[i], times[i + 1]] holding t, and the fraction of the
// way through it; clamped at both ends (fraction 0 at the first keyframe, 1 past the last).
export function locate(times, t) {
  const n = times.length;
  if (n === 0) throw new Error('a track needs at least one keyframe');
  if (n === 1 || t <= times[0]) return { index: 0, fraction: 0 };
  if (t >= times[n - 1]) return { index: Math.max(0, n - 2), fraction: 1 };
  let lo = 0;
  let hi = n - 1;  // invariant: times[lo] <= t < times[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return { index: lo, fraction: span > 0 ? (t - times[lo]) / span : 1 };
}

// Writes into out[offset .. offset+7) the interpolation of poses a and b (arrays, each read at
// its own offset) at fraction f.
export function interpolatePose(a, aOffset, b, bOffset, f, out, offset) {
  for (let k = 0; k < 3; ++k) out[offset + k] = a[aOffset + k] + (b[bOffset + k] - a[aOffset + k]) * f;
  let ax = a[aOffset + 3], ay = a[aOffset + 4], az = a[aOffset + 5], aw = a[aOffset + 6];
  let bx = b[bOffset + 3], by = b[bOffset + 4], bz = b[bOffset + 5], bw = b[bOffset + 6];
  let dot = ax * bx + ay * by + az * bz + aw * bw;
  if (dot < 0) {  // q and -q are the same rotation: take the shorter way
    bx = -bx; by = -by; bz = -bz; bw = -bw; dot = -dot;
  }
  let wa;
  let wb;
  if (dot > 0.9995) {  // nearly equal: linear interpolation, normalised below
    wa = 1 - f;
    wb = f;
  } else {
    const theta = Math.acos(Math.min(1, dot));
    const s = Math.sin(theta);
    wa = Math.sin((1 - f) * theta) / s;
    wb = Math.sin(f * theta) / s;
  }
  let x = wa * ax + wb * bx, y = wa * ay + wb * by, z = wa * az + wb * bz, w = wa * aw + wb * bw;
  const norm = Math.hypot(x, y, z, w) || 1;
  out[offset + 3] = x / norm;
  out[offset + 4] = y / norm;
  out[offset + 5] = z / norm;
  out[offset + 6] = w / norm;
}

// The poses of all links of a track at time t, written into out (links * 7 numbers).
export function trackPosesAt(track, t, out) {
  const { index, fraction } = locate(track.times, t);
  const a = track.poses[index];
  const b = track.poses[Math.min(index + 1, track.poses.length - 1)];
  for (let offset = 0; offset < a.length; offset += POSE_SIZE) {
    interpolatePose(a, offset, b, offset, fraction, out, offset);
  }
  return out;
}

// Indices of the steps active at time t: start <= t < end, and the last steps also at the very
// end of the replay (t == end == duration) so that something stays highlighted there.
export function activeSteps(steps, t, duration) {
  const active = [];
  for (let i = 0; i < steps.length; ++i) {
    const s = steps[i];
    if ((s.start <= t && t < s.end) || (t >= duration && s.end >= duration && s.start <= t)) {
      active.push(i);
    }
  }
  return active;
}

// For each robot index, the step it is doing at time t (the latest started one), or -1.
export function currentActionPerRobot(steps, robotCount, t, duration) {
  const current = new Array(robotCount).fill(-1);
  for (const i of activeSteps(steps, t, duration)) {
    for (const r of steps[i].robots) {
      if (r >= 0 && r < robotCount && (current[r] < 0 || steps[current[r]].start <= steps[i].start)) {
        current[r] = i;
      }
    }
  }
  return current;
}

// For each robot index, whether it is absent at time t: inside one of `absences`
// ({robot, from, to}, to null for "to the end"), from <= t < to.
export function absentAt(absences, robotCount, t) {
  const absent = new Array(robotCount).fill(false);
  for (const a of absences || []) {
    if (a.robot >= 0 && a.robot < robotCount && a.from <= t && (a.to === null || t < a.to)) absent[a.robot] = true;
  }
  return absent;
}

// Checks the replay part of the scene data and throws an Error saying what is wrong.
export function validateReplay(replay, robots) {
  if (!(replay.duration >= 0)) throw new Error('replay.duration must be a number >= 0');
  for (const [k, track] of replay.tracks.entries()) {
    const robot = robots[track.robot];
    if (!robot) throw new Error(`replay track ${k}: no robot ${track.robot}`);
    if (track.times.length === 0 || track.times.length !== track.poses.length) {
      throw new Error(`replay track ${k} (${robot.name}): times and poses differ in length or are empty`);
    }
    for (let i = 1; i < track.times.length; ++i) {
      if (!(track.times[i] >= track.times[i - 1])) {
        throw new Error(`replay track ${k} (${robot.name}): times decrease at keyframe ${i}`);
      }
    }
    for (const p of track.poses) {
      if (p.length !== robot.links.length * POSE_SIZE) {
        throw new Error(`replay track ${k} (${robot.name}): a keyframe has ${p.length} numbers, expected ${robot.links.length * POSE_SIZE}`);
      }
    }
  }
  for (const [k, step] of replay.steps.entries()) {
    if (!(step.end >= step.start)) throw new Error(`replay step ${k} ends before it starts`);
  }
  for (const [k, a] of (replay.absences || []).entries()) {
    if (!robots[a.robot]) throw new Error(`replay absence ${k}: no robot ${a.robot}`);
    if (!(a.from >= 0) || (a.to !== null && !(a.to >= a.from))) {
      throw new Error(`replay absence ${k} (${robots[a.robot].name}): needs 0 <= from <= to`);
    }
  }
}
