// The 3D view: renderer, z-up world with a floor, orbit camera, and the robot model.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import URDFLoader from 'urdf-loader';

const BACKGROUND = 0xeef1f5;
const GRID_SIZE_M = 12;
const GRID_CELL_M = 0.25;
const GRID_STEP_M = 1; // re-centred under the robot by whole cells, so its lines stay put
const FOLLOW_TIME_S = 0.35; // time constant of the camera target following the waist

// A grid on z = 0 made of one segment per cell side: SwiftShader drops whole
// lines that pass behind the camera, so GridHelper's long lines vanish near it.
function floorGrid(size, cell, color) {
  const n = Math.round(size / cell);
  const half = size / 2;
  const points = [];
  for (let i = 0; i <= n; i++) {
    const a = -half + i * cell;
    for (let j = 0; j < n; j++) {
      const b0 = -half + j * cell;
      const b1 = b0 + cell;
      points.push(a, b0, 0, a, b1, 0, b0, a, 0, b1, a, 0);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color }));
}

// True when WebGL runs on a CPU rasterizer (SwiftShader, llvmpipe), where
// multisampling would cost more than half the frame rate.
function softwareRendering() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

// Renders only when something moved: a new pose, the camera, a resize.
export class SceneView {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({
      antialias: !softwareRendering(),
      preserveDrawingBuffer: true,
    });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(BACKGROUND);
    container.prepend(this.renderer.domElement);

    // The data is z-up; the scene is kept so and only the camera is told.
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.02, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.3, -1.7, 1.35);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.6);
    this.controls.enableDamping = true;
    this.controls.update();
    this.following = false;
    this.needsRender = true;

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    const fill = new THREE.DirectionalLight(0xffffff, 0.6);
    fill.position.set(-3, 2, 2);
    this.scene.add(fill);

    this.grid = floorGrid(GRID_SIZE_M, GRID_CELL_M, 0xb4bcc8);
    this.scene.add(this.grid);

    this.resize();
    new ResizeObserver(() => this.resize()).observe(container);
  }

  resize() {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.needsRender = true;
  }

  invalidate() {
    this.needsRender = true;
  }

  // Moves the orbit target towards point, and the camera with it, so the view
  // keeps its angle and distance while the robot walks.
  follow(point, dt) {
    const k = this.following ? 1 - Math.exp(-dt / FOLLOW_TIME_S) : 1;
    this.following = true;
    const step = point.clone().sub(this.controls.target).multiplyScalar(k);
    this.controls.target.add(step);
    this.camera.position.add(step);

    const snap = (v) => Math.round(v / GRID_STEP_M) * GRID_STEP_M;
    this.grid.position.set(snap(point.x), snap(point.y), 0);
  }

  // Returns whether a frame was drawn.
  render() {
    if (this.controls.update()) this.needsRender = true;
    if (!this.needsRender) return false;
    this.needsRender = false;
    this.renderer.render(this.scene, this.camera);
    return true;
  }
}

// Loads the URDF and all its STL meshes; resolves once every mesh is in.
export async function loadRobot(url, material) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  const urdf = await response.text();

  const stl = new STLLoader();
  const meshes = [];
  const loader = new URDFLoader();
  loader.loadMeshCb = (path, _manager, _material, done) => {
    if (!/\.stl$/i.test(path)) {
      meshes.push(Promise.reject(new Error(`${path}: only STL meshes are supported`)));
      return;
    }
    meshes.push(stl.loadAsync(path).then(
      (geometry) => done(new THREE.Mesh(geometry, material)),
      (err) => { throw new Error(`${path}: ${err.message ?? err}`); },
    ));
  };
  const robot = loader.parse(urdf, THREE.LoaderUtils.extractUrlBase(url));
  await Promise.all(meshes);

  // Show the angles as sent, even past the URDF's limits.
  for (const joint of Object.values(robot.joints)) joint.ignoreLimits = true;
  return robot;
}

const euler = new THREE.Euler();

// Root (BODY) pose from waist x y z roll pitch yaw, R = Rz(yaw) Ry(pitch) Rx(roll).
export function poseRobot(robot, waist, jointNames, angles) {
  robot.position.set(waist[0], waist[1], waist[2]);
  robot.quaternion.setFromEuler(euler.set(waist[3], waist[4], waist[5], 'ZYX'));
  for (let k = 0; k < jointNames.length; k++) {
    robot.joints[jointNames[k]]?.setJointValue(angles[k]);
  }
  robot.updateMatrixWorld(true);
}
