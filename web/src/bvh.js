// BVH text to joint positions, for drawing. Position channels, where a joint has them, are its
// whole local translation (as the server writes them, and as the capture did); the OFFSET is
// used where it has none.

// Parses BVH text: {joints: [{name, parent, offset, channels}], frameTime, frames: [[...]]}.
export function parseBvh(text) {
  const tokens = text.split(/\s+/).filter((t) => t.length);
  let at = 0;
  const next = () => tokens[at++];
  const joints = [];
  const stack = [];
  if (next() !== "HIERARCHY") throw new Error("not a BVH file (no HIERARCHY)");
  while (at < tokens.length) {
    const t = next();
    if (t === "ROOT" || t === "JOINT") {
      joints.push({ name: next(), parent: stack.length ? stack[stack.length - 1] : -1, offset: [0, 0, 0], channels: [] });
    } else if (t === "End") {
      next();  // "Site"
      joints.push({ name: null, parent: stack[stack.length - 1], offset: [0, 0, 0], channels: [] });
    } else if (t === "{") {
      stack.push(joints.length - 1);
    } else if (t === "}") {
      stack.pop();
    } else if (t === "OFFSET") {
      joints[joints.length - 1].offset = [Number(next()), Number(next()), Number(next())];
    } else if (t === "CHANNELS") {
      const n = Number(next());
      for (let i = 0; i < n; ++i) joints[joints.length - 1].channels.push(next());
    } else if (t === "MOTION") {
      break;
    }
  }
  next();  // "Frames:"
  const frameCount = Number(next());
  next(); next();  // "Frame" "Time:"
  const frameTime = Number(next());
  const stride = joints.reduce((n, j) => n + j.channels.length, 0);
  const frames = [];
  for (let f = 0; f < frameCount; ++f) {
    const row = new Float64Array(stride);
    for (let i = 0; i < stride; ++i) row[i] = Number(next());
    frames.push(row);
  }
  return { joints, frameTime, frames };
}

function multiply(a, b) {
  const out = new Array(9);
  for (let r = 0; r < 3; ++r) {
    for (let c = 0; c < 3; ++c) out[r * 3 + c] = a[r * 3] * b[c] + a[r * 3 + 1] * b[3 + c] + a[r * 3 + 2] * b[6 + c];
  }
  return out;
}

function axisRotation(axis, degrees) {
  const r = (degrees * Math.PI) / 180, c = Math.cos(r), s = Math.sin(r);
  if (axis === "X") return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === "Y") return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

// World positions [x, y, z] of every joint (End Sites included) in frame `f`.
export function framePositions(clip, f) {
  const row = clip.frames[f];
  const positions = [];
  const rotations = [];
  let k = 0;
  clip.joints.forEach((joint, j) => {
    let local = joint.offset.slice();
    let rotation = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    const position = [null, null, null];
    for (const channel of joint.channels) {
      const v = row[k++];
      const axis = channel[0];
      if (channel.endsWith("position")) position["XYZ".indexOf(axis)] = v;
      else rotation = multiply(rotation, axisRotation(axis, v));
    }
    if (position.some((p) => p !== null)) local = position.map((p, i) => (p === null ? joint.offset[i] : p));
    if (joint.parent < 0) {
      positions[j] = local;
      rotations[j] = rotation;
      return;
    }
    const pr = rotations[joint.parent], pp = positions[joint.parent];
    positions[j] = [0, 1, 2].map((r) => pp[r] + pr[r * 3] * local[0] + pr[r * 3 + 1] * local[1] + pr[r * 3 + 2] * local[2]);
    rotations[j] = multiply(pr, rotation);
  });
  return positions;
}
