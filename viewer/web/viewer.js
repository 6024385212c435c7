// sot-viewer's page: wires the server connection to the 3D view, the overlays,
// the plots and the side panel, and exposes window.sotViewer for the tests.
import * as THREE from 'three';
import { Connection } from './connection.js';
import { decodeFrame } from './frame.js';
import { SceneView, loadRobot, poseRobot } from './scene.js';
import { Overlays } from './overlays.js';
import { Plots } from './plots.js';
import { Panel } from './panel.js';

const MODEL_URL = '/model/hrp2.urdf';
const READOUT_INTERVAL_MS = 100;
const PLOT_INTERVAL_MS = 50;

const state = {
  mode: null,
  joints: [],
  signals: [],
  status: null,
  replay: null,
  errors: [],
  framesReceived: 0,
  latest: null, // the newest decoded frame
  applied: null, // the frame the model is posed from
  robot: null,
  robotVisible: true,
  ready: false,
};

const send = (object) => connection.send(object);
const panel = new Panel(send);
const view = new SceneView(document.getElementById('view'));
const plots = new Plots(document.getElementById('plots'), (signal) => send({ type: 'unwatch', signal }));
const socketUrl = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
const connection = new Connection(socketUrl, {
  open: () => panel.setServer(true),
  close: () => panel.setServer(false),
  message: onMessage,
  binary: onBinary,
});
let overlays = null;
const overlayEnabled = {};

for (const box of document.querySelectorAll('#legend input[data-overlay]')) {
  overlayEnabled[box.dataset.overlay] = box.checked;
  box.addEventListener('change', () => {
    overlayEnabled[box.dataset.overlay] = box.checked;
    overlays?.setEnabled(box.dataset.overlay, box.checked);
    view.invalidate();
  });
}

function onMessage(message) {
  switch (message.type) {
    case 'hello':
      state.mode = message.mode ?? null;
      state.joints = Array.isArray(message.joints) ? message.joints : [];
      panel.setMode(state.mode, message.duration);
      warnUnknownJoints();
      break;
    case 'signals':
      state.signals = Array.isArray(message.names) ? message.names : [];
      plots.setSignals(state.signals);
      break;
    case 'status':
      state.status = message;
      panel.setStatus(message);
      break;
    case 'stack':
      panel.setStack(String(message.text ?? ''));
      break;
    case 'graph':
      panel.setGraph(String(message.svg ?? ''));
      break;
    case 'error':
      state.errors.push(String(message.message));
      panel.showError(String(message.message));
      break;
    case 'replay':
      state.replay = message;
      panel.setReplay(message);
      break;
    default:
      break; // a type this page does not know yet
  }
}

let frameWarned = false;
const MAX_LATENCIES = 6000;
const latencies = [];

function onBinary(buffer) {
  state.framesReceived++;
  let frame;
  try {
    frame = decodeFrame(buffer, state.joints, state.signals);
  } catch (err) {
    if (!frameWarned) console.warn(`viewer: dropped a malformed frame (${err.message})`);
    frameWarned = true;
    return;
  }
  if (!frame) return;
  // From the viewer's reading of the state to here, on the machine's clock (sub-millisecond).
  latencies.push(performance.timeOrigin + performance.now() - frame.sampledAt);
  if (latencies.length > MAX_LATENCIES) latencies.shift();
  state.latest = frame;
  // Every frame goes to the plots; only the newest is drawn in 3D.
  plots.push(frame.time, frame.signals);
  if (state.mode === 'replay') panel.setReplayTime(frame.time);
}

function warnUnknownJoints() {
  if (!state.robot) return;
  const unknown = state.joints.filter((name) => !(name in state.robot.joints));
  if (unknown.length) console.warn(`viewer: joints not in the model: ${unknown.join(', ')}`);
}

// Poses the model and the overlays from the newest frame, once per frame.
function syncModel() {
  const frame = state.latest;
  if (!state.robot || !frame || frame === state.applied) return;
  poseRobot(state.robot, frame.waist, frame.jointNames, frame.joints);
  overlays.update(frame);
  state.applied = frame;
  state.ready = true;
  view.invalidate();
}

const renderTimes = [];
function fps(now = performance.now()) {
  while (renderTimes.length && renderTimes[0] <= now - 1000) renderTimes.shift();
  return renderTimes.length;
}

// ?fps=N caps the rendering (a weak machine, or a page left open beside the robot's computer).
const maxFps = Number(new URLSearchParams(window.location.search).get('fps')) || Infinity;
let lastRender = -Infinity;
let lastTick = null;
let lastReadouts = 0;
let lastPlots = 0;
const waist = new THREE.Vector3();

function animate(now) {
  requestAnimationFrame(animate);
  if (now - lastRender >= 1000 / maxFps - 1) {
    const dt = lastTick === null ? 0 : (now - lastTick) / 1000;
    lastTick = now;
    syncModel();
    if (state.applied) view.follow(state.robot.getWorldPosition(waist), dt);
    if (view.render()) {
      renderTimes.push(now);
      lastRender = now;
    }
  }

  if (now - lastPlots >= PLOT_INTERVAL_MS) {
    lastPlots = now;
    plots.draw();
  }
  if (now - lastReadouts >= READOUT_INTERVAL_MS) {
    lastReadouts = now;
    panel.setReadouts({ time: state.latest?.time, rtf: state.latest?.rtf, fps: fps(now) });
  }
}
requestAnimationFrame(animate);

const robotMaterial = new THREE.MeshLambertMaterial({ color: 0xb9c0ca });
loadRobot(MODEL_URL, robotMaterial).then((robot) => {
  state.robot = robot;
  robot.visible = state.robotVisible;
  view.scene.add(robot);
  view.invalidate();
  overlays = new Overlays(view.scene, robot);
  for (const [name, enabled] of Object.entries(overlayEnabled)) overlays.setEnabled(name, enabled);
  warnUnknownJoints();
}, (err) => {
  console.error(`viewer: robot model not loaded: ${err.message}`);
  panel.setModelError(err.message);
});

window.sotViewer = {
  get ready() { return state.ready; },
  get mode() { return state.mode; },
  frame() {
    const f = state.latest;
    if (!f) return null;
    const joints = {};
    f.jointNames.forEach((name, k) => { joints[name] = f.joints[k]; });
    return { time: f.time, waist: Array.from(f.waist), joints };
  },
  modelJoints() {
    syncModel();
    const joints = {};
    for (const name of state.joints) joints[name] = state.robot?.joints[name]?.angle ?? null;
    return joints;
  },
  modelWaist() {
    syncModel();
    if (!state.robot) return null;
    return state.robot.getWorldPosition(new THREE.Vector3()).toArray();
  },
  status() { return { ...state.status, server: connection.isOpen }; },
  get errors() { return state.errors; },
  replay() { return state.replay; },
  send,
  fps: () => fps(),
  get framesReceived() { return state.framesReceived; },
  setRobotVisible(visible) {
    state.robotVisible = Boolean(visible);
    if (state.robot) state.robot.visible = state.robotVisible;
    view.invalidate();
  },
  watched: () => plots.names(),
  // Milliseconds from the viewer's reading of each state to its arrival here, the last 6000.
  latencies: () => latencies.slice(),
};
