// Decoding of the server's binary frames (little-endian float64 arrays).

export const FRAME_KIND_STATE = 1;

// Wrench blocks, in frame order; each is expressed in the URDF link of that name.
export const WRENCH_LINKS = [
  'RLEG_FORCE_SENSOR', 'LLEG_FORCE_SENSOR', 'RARM_FORCE_SENSOR', 'LARM_FORCE_SENSOR',
];

const PERSON_STRIDE = 10;

// Returns the decoded frame, null for a frame of another kind; throws on a
// frame shorter than its own counts say, or whose joints are not the hello's.
// Values are views into the buffer.
export function decodeFrame(buffer, jointNames, signalNames) {
  const a = new Float64Array(buffer);
  if (a.length < 1 || a[0] !== FRAME_KIND_STATE) return null;

  let i = 1;
  const take = (n) => {
    if (!(n >= 0) || i + n > a.length) {
      throw new Error(`frame of ${a.length} values ends before offset ${i + n}`);
    }
    const view = a.subarray(i, i + n);
    i += n;
    return view;
  };

  const [time, rtf, sampledAt] = take(3);
  const waist = take(6);
  const jointCount = take(1)[0];
  if (jointCount !== jointNames.length) {
    throw new Error(`frame of ${jointCount} joints, the hello named ${jointNames.length}`);
  }
  const joints = take(jointCount);

  const wrenches = {};
  for (const link of WRENCH_LINKS) wrenches[link] = take(6);

  const personCount = take(1)[0];
  const persons = [];
  for (let p = 0; p < personCount; p++) {
    const v = take(PERSON_STRIDE);
    persons.push({
      hand: v.subarray(0, 3),
      held: v.subarray(3, 6),
      force: v.subarray(6, 9),
      holding: v[9] === 1,
    });
  }

  const signals = new Map();
  for (const name of signalNames) {
    const n = take(1)[0];
    signals.set(name, take(n));
  }

  return { time, rtf, sampledAt, waist, joints, jointNames, wrenches, persons, signals };
}
