// Overlays drawn over the robot: CoM, ZMPs, support polygon, footstep plan,
// force arrows, and the persons' hands and springs.
import * as THREE from 'three';

const CONTACT_FZ_N = 20;
const WRIST_M_PER_N = 0.01;
const FOOT_M_PER_N = 0.0005;
const MIN_ARROW_M = 0.005;
const SPRING_RADIUS = 0.006;

// The sole box in the RLEG_LINK5 / LLEG_LINK5 frame.
const SOLE = { length: 0.2412, width: 0.138, x: 0.015, y: { right: -0.010, left: 0.010 }, bottom: -0.105 };
// Its corners relative to its centre, counter-clockwise.
const SOLE_CORNERS = [[1, 1], [-1, 1], [-1, -1], [1, -1]]
  .map(([u, v]) => [u * SOLE.length / 2, v * SOLE.width / 2]);

const FEET = [
  { side: 'right', ankle: 'RLEG_LINK5', sensor: 'RLEG_FORCE_SENSOR' },
  { side: 'left', ankle: 'LLEG_LINK5', sensor: 'LLEG_FORCE_SENSOR' },
];
const FORCE_ARROWS = [
  { sensor: 'RLEG_FORCE_SENSOR', scale: FOOT_M_PER_N },
  { sensor: 'LLEG_FORCE_SENSOR', scale: FOOT_M_PER_N },
  { sensor: 'RARM_FORCE_SENSOR', scale: WRIST_M_PER_N },
  { sensor: 'LARM_FORCE_SENSOR', scale: WRIST_M_PER_N },
];

const COLORS = {
  com: 0xe8590c, zmpMeasured: 0x2f9e44, zmpPlanned: 0xae3ec9, support: 0x1971c2,
  footRight: 0xe03131, footLeft: 0x1c7ed6, force: 0xf08c00, person: 0xc2255c,
};

// Ground marks sit a hair above the grid; all but the persons are drawn over the
// robot, since the ZMP and support polygon lie under the soles and the CoM inside the body.
const GROUND_Z = 0.002;
const ON_TOP = 10;

function overlayMaterial(color, extra = {}) {
  return { color, depthTest: false, depthWrite: false, ...extra };
}

function onTop(object) {
  object.traverse((o) => { o.renderOrder = ON_TOP; });
  return object;
}

function disc(radius, color) {
  return onTop(new THREE.Mesh(new THREE.CircleGeometry(radius, 32),
    new THREE.MeshBasicMaterial(overlayMaterial(color, { side: THREE.DoubleSide }))));
}

function ring(inner, outer, color) {
  return onTop(new THREE.Mesh(new THREE.RingGeometry(inner, outer, 32),
    new THREE.MeshBasicMaterial(overlayMaterial(color, { side: THREE.DoubleSide }))));
}

function sphere(radius, color) {
  return onTop(new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 14),
    new THREE.MeshBasicMaterial(overlayMaterial(color))));
}

// A line or mesh whose vertex buffer is rewritten in place; capacity in vertices.
function dynamicGeometry(Type, capacity, material) {
  const geometry = new THREE.BufferGeometry();
  const position = new THREE.BufferAttribute(new Float32Array(capacity * 3), 3);
  position.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', position);
  geometry.setDrawRange(0, 0);
  return onTop(new Type(geometry, material));
}

function setPoints(object, points) {
  const position = object.geometry.getAttribute('position');
  points.forEach((p, k) => position.setXYZ(k, p.x, p.y, p.z));
  position.needsUpdate = true;
  object.geometry.setDrawRange(0, points.length);
  object.geometry.computeBoundingSphere();
}

const Y_AXIS = new THREE.Vector3(0, 1, 0);

// Places a unit cylinder standing on y = 0 so that it joins from to to.
function stretch(cylinder, from, to, radius) {
  const along = to.clone().sub(from);
  const length = along.length();
  cylinder.visible = cylinder.visible && length > 1e-6;
  cylinder.position.copy(from);
  cylinder.quaternion.setFromUnitVectors(Y_AXIS, along.normalize());
  cylinder.scale.set(radius, length, radius);
}

// Andrew's monotone chain; points are {x, y}; returns the hull counter-clockwise.
function convexHull(points) {
  const p = [...points].sort((a, b) => a.x - b.x || a.y - b.y);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  const half = (list) => {
    const h = [];
    for (const q of list) {
      while (h.length >= 2 && cross(h[h.length - 2], h[h.length - 1], q) <= 0) h.pop();
      h.push(q);
    }
    h.pop();
    return h;
  };
  return [...half(p), ...half([...p].reverse())];
}

// Corners of a sole rectangle centred at (cx, cy) with yaw theta, on the ground.
function soleCorners(cx, cy, theta) {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return SOLE_CORNERS.map(([u, v]) =>
    new THREE.Vector3(cx + c * u - s * v, cy + s * u + c * v, GROUND_Z));
}

export class Overlays {
  constructor(scene, robot) {
    this.robot = robot;
    this.groups = {};
    for (const name of ['com', 'zmpMeasured', 'zmpPlanned', 'support', 'footsteps', 'forces', 'persons']) {
      this.groups[name] = new THREE.Group();
      scene.add(this.groups[name]);
    }

    this.com = sphere(0.03, COLORS.com);
    this.comGround = disc(0.018, COLORS.com);
    this.comLine = dynamicGeometry(THREE.Line, 2,
      new THREE.LineBasicMaterial(overlayMaterial(COLORS.com)));
    this.groups.com.add(this.com, this.comGround, this.comLine);

    this.zmpMeasured = disc(0.022, COLORS.zmpMeasured);
    this.groups.zmpMeasured.add(this.zmpMeasured);
    this.zmpPlanned = ring(0.028, 0.038, COLORS.zmpPlanned);
    this.groups.zmpPlanned.add(this.zmpPlanned);

    // At most two feet of four corners each.
    this.supportOutline = dynamicGeometry(THREE.LineLoop, 8,
      new THREE.LineBasicMaterial(overlayMaterial(COLORS.support)));
    this.supportFill = dynamicGeometry(THREE.Mesh, 18, new THREE.MeshBasicMaterial(
      overlayMaterial(COLORS.support, { transparent: true, opacity: 0.18, side: THREE.DoubleSide })));
    this.groups.support.add(this.supportFill, this.supportOutline);

    this.footsteps = null;
    this.footstepKey = '';

    this.arrows = FORCE_ARROWS.map(({ sensor, scale }) => {
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, COLORS.force);
      for (const part of [arrow.line, arrow.cone]) Object.assign(part.material, { depthTest: false, depthWrite: false });
      onTop(arrow);
      this.groups.forces.add(arrow);
      return { arrow, link: robot.links[sensor], sensor, scale };
    });

    this.hands = [];
    this.springs = [];
    this.handGeometry = new THREE.SphereGeometry(0.035, 20, 14);
    this.springGeometry = new THREE.CylinderGeometry(1, 1, 1, 10);
    this.springGeometry.translate(0, 0.5, 0); // from y = 0 to y = 1, so it can be stretched from its end
  }

  setEnabled(name, enabled) {
    this.groups[name].visible = enabled;
  }

  update(frame) {
    this.updateCom(frame.signals.get('dyn.com'));
    this.updateZmps(frame);
    this.updateSupport(frame);
    this.updateFootsteps(frame.signals.get('pg.footprints'));
    this.updateForces(frame);
    this.updatePersons(frame.persons);
  }

  updateCom(com) {
    const shown = com?.length >= 3;
    this.groups.com.children.forEach((o) => { o.visible = shown; });
    if (!shown) return;
    this.com.position.set(com[0], com[1], com[2]);
    this.comGround.position.set(com[0], com[1], GROUND_Z);
    setPoints(this.comLine, [new THREE.Vector3(com[0], com[1], com[2]), new THREE.Vector3(com[0], com[1], 0)]);
  }

  updateZmps(frame) {
    const zmp = measuredZmp(this.robot, frame.wrenches);
    this.zmpMeasured.visible = zmp !== null;
    if (zmp) this.zmpMeasured.position.set(zmp.x, zmp.y, GROUND_Z);

    const planned = frame.signals.get('pg.zmpref');
    this.zmpPlanned.visible = planned?.length >= 2;
    if (this.zmpPlanned.visible) this.zmpPlanned.position.set(planned[0], planned[1], GROUND_Z);
  }

  updateSupport(frame) {
    const corners = [];
    for (const foot of FEET) {
      if (!(frame.wrenches[foot.sensor][2] > CONTACT_FZ_N)) continue;
      const ankle = this.robot.links[foot.ankle];
      for (const [u, v] of SOLE_CORNERS) {
        const p = new THREE.Vector3(SOLE.x + u, SOLE.y[foot.side] + v, SOLE.bottom)
          .applyMatrix4(ankle.matrixWorld);
        corners.push({ x: p.x, y: p.y });
      }
    }
    const hull = convexHull(corners).map((p) => new THREE.Vector3(p.x, p.y, GROUND_Z));
    const shown = hull.length >= 3;
    this.supportOutline.visible = shown;
    this.supportFill.visible = shown;
    if (!shown) return;
    setPoints(this.supportOutline, hull);
    const fan = [];
    for (let k = 1; k + 1 < hull.length; k++) fan.push(hull[0], hull[k], hull[k + 1]);
    setPoints(this.supportFill, fan);
  }

  // pg.footprints: x y theta side per footprint (side 0 right, 1 left); a
  // footprint is the ground projection of the ankle, so the sole is offset.
  updateFootsteps(prints) {
    const key = prints ? prints.join(',') : '';
    if (key === this.footstepKey) return;
    this.footstepKey = key;
    if (this.footsteps) {
      this.groups.footsteps.remove(this.footsteps);
      this.footsteps.geometry.dispose();
      this.footsteps = null;
    }
    if (!prints || prints.length < 4) return;

    const positions = [];
    const colors = [];
    const right = new THREE.Color(COLORS.footRight);
    const left = new THREE.Color(COLORS.footLeft);
    for (let i = 0; i + 4 <= prints.length; i += 4) {
      const [x, y, theta, side] = prints.subarray(i, i + 4);
      const isLeft = side === 1;
      const color = isLeft ? left : right;
      const ox = SOLE.x;
      const oy = SOLE.y[isLeft ? 'left' : 'right'];
      const cx = x + Math.cos(theta) * ox - Math.sin(theta) * oy;
      const cy = y + Math.sin(theta) * ox + Math.cos(theta) * oy;
      const corners = soleCorners(cx, cy, theta);
      for (let k = 0; k < 4; k++) {
        for (const p of [corners[k], corners[(k + 1) % 4]]) {
          positions.push(p.x, p.y, p.z);
          colors.push(color.r, color.g, color.b);
        }
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    this.footsteps = onTop(new THREE.LineSegments(geometry,
      new THREE.LineBasicMaterial(overlayMaterial(0xffffff, { vertexColors: true }))));
    this.groups.footsteps.add(this.footsteps);
  }

  updateForces(frame) {
    const q = new THREE.Quaternion();
    for (const { arrow, link, sensor, scale } of this.arrows) {
      const w = frame.wrenches[sensor];
      const force = new THREE.Vector3(w[0], w[1], w[2]).applyQuaternion(link.getWorldQuaternion(q));
      const length = force.length() * scale;
      arrow.visible = length >= MIN_ARROW_M;
      if (!arrow.visible) continue;
      link.getWorldPosition(arrow.position);
      arrow.setDirection(force.normalize());
      const head = Math.min(0.2 * length, 0.06);
      arrow.setLength(length, head, 0.5 * head);
    }
  }

  updatePersons(persons) {
    const holding = persons.filter((p) => p.holding);
    while (this.hands.length < holding.length) {
      // Hands and springs are things in the room: hidden behind the robot like it.
      const material = new THREE.MeshLambertMaterial({ color: COLORS.person });
      const hand = new THREE.Mesh(this.handGeometry, material);
      const spring = new THREE.Mesh(this.springGeometry, material);
      this.hands.push(hand);
      this.springs.push(spring);
      this.groups.persons.add(hand, spring);
    }
    this.hands.forEach((hand, k) => {
      const person = holding[k];
      hand.visible = this.springs[k].visible = person !== undefined;
      if (!person) return;
      hand.position.fromArray(person.hand);
      stretch(this.springs[k], hand.position, new THREE.Vector3().fromArray(person.held), SPRING_RADIUS);
    });
  }
}

// ZMP on z = 0 from the two ankle wrenches, or null when the feet carry
// less than CONTACT_FZ_N in all.
export function measuredZmp(robot, wrenches) {
  const force = new THREE.Vector3();
  const moment = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const p = new THREE.Vector3();
  for (const { sensor } of FEET) {
    const link = robot.links[sensor];
    const w = wrenches[sensor];
    link.getWorldQuaternion(q);
    link.getWorldPosition(p);
    const f = new THREE.Vector3(w[0], w[1], w[2]).applyQuaternion(q);
    const n = new THREE.Vector3(w[3], w[4], w[5]).applyQuaternion(q);
    force.add(f);
    moment.add(n).add(p.clone().cross(f)); // moment about the world origin
  }
  if (!(force.z >= CONTACT_FZ_N)) return null;
  return { x: -moment.y / force.z, y: moment.x / force.z };
}
