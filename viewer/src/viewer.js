// varplan's 3D viewer: the page `varplan view` writes. Everything it draws comes from the
// JSON in <script id="varplan-data">: the robot (a URDF with its meshes embedded, or a
// planar chain's link boxes per frame), the obstacles, the path as frames, the end-effector
// traces of the seed and the result, and the clearance along the path.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import URDFLoader from 'urdf-loader';

import { clearanceColour, drawClearancePlot } from './clearance.js';
import { makeObstacle, parseMesh } from './shapes.js';

const data = JSON.parse(document.getElementById('varplan-data').textContent);

function decodeBase64(text) {
  const bytes = atob(text);
  const out = new Uint8Array(bytes.length);
  for (let k = 0; k < bytes.length; ++k) out[k] = bytes.charCodeAt(k);
  return out.buffer;
}

const meshLoaders = { stl: new STLLoader(), obj: new OBJLoader(), dae: new ColladaLoader() };

/** A URDF robot from the embedded text, its meshes parsed from the embedded files. */
function urdfRobot(opacity) {
  const loader = new URDFLoader();
  loader.loadMeshCb = (path, manager, done) => {
    const file = data.meshes[path];
    if (!file) {
      done(null, new Error('mesh not embedded: ' + path));
      return;
    }
    done(parseMesh(meshLoaders, path, decodeBase64(file)));
  };
  const robot = loader.parse(data.urdf);
  robot.traverse((node) => {
    if (node.isLine || node.isPoints) node.visible = false;  // edges some OBJ files carry
    if (!node.isMesh) return;
    node.material = new THREE.MeshStandardMaterial({
      color: opacity < 1 ? 0x6fa8dc : 0xd9d9d9, metalness: 0.1, roughness: 0.6,
      transparent: opacity < 1, opacity,
    });
  });
  robot.userData.setFrame = (q) => {
    data.joint_names.forEach((name, j) => robot.setJointValue(name, q[j]));
  };
  return robot;
}

/** A planar chain: one box per link, placed from the frame's [x, y, angle] per link. */
function planarRobot(opacity) {
  const group = new THREE.Group();
  const boxes = data.planar_links.map((size) => {
    const box = new THREE.Mesh(
      new THREE.BoxGeometry(size[0], size[1], data.extrude),
      new THREE.MeshStandardMaterial({ color: opacity < 1 ? 0x6fa8dc : 0xe69138, transparent: opacity < 1, opacity }));
    group.add(box);
    return box;
  });
  group.userData.setFrame = (q, frame) => {
    data.planar_poses[frame].forEach((pose, k) => {
      boxes[k].position.set(pose[0], pose[1], data.extrude / 2);
      boxes[k].rotation.set(0, 0, pose[2]);
    });
  };
  return group;
}

function makeRobot(opacity) {
  return data.urdf ? urdfRobot(opacity) : planarRobot(opacity);
}

function traceLine(points, colours, dashed) {
  const geometry = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(...p)));
  let material;
  if (colours) {
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours.flat(), 3));
    material = new THREE.LineBasicMaterial({ vertexColors: true });
  } else {
    material = new THREE.LineDashedMaterial({ color: 0x888888, dashSize: data.scale / 40, gapSize: data.scale / 60 });
  }
  const line = new THREE.Line(geometry, material);
  if (dashed) line.computeLineDistances();
  return line;
}

function setUpScene() {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, -2, 3).multiplyScalar(data.scale);
  scene.add(sun);
  for (const obstacle of data.obstacles) scene.add(makeObstacle(obstacle, data, meshLoaders, decodeBase64));
  const grid = new THREE.GridHelper(2 * data.scale, 20, 0xbbbbbb, 0xdddddd);
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  return scene;
}

function setUpCamera(renderer) {
  const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, data.scale / 100, data.scale * 100);
  camera.up.set(0, 0, 1);
  const c = data.centre;
  if (data.urdf) camera.position.set(c[0] + 1.6 * data.scale, c[1] - 1.6 * data.scale, c[2] + 1.1 * data.scale);
  else camera.position.set(c[0], c[1] - 0.6 * data.scale, c[2] + 2.2 * data.scale);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(...c);
  controls.update();
  return { camera, controls };
}

function main() {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(window.innerWidth, window.innerHeight - 140);
  document.getElementById('view').appendChild(renderer.domElement);
  const scene = setUpScene();
  const { camera, controls } = setUpCamera(renderer);

  const robot = makeRobot(1.0);
  const start = makeRobot(0.25);
  const goal = makeRobot(0.25);
  scene.add(robot, start, goal);
  const frames = data.frames;
  start.userData.setFrame(frames[0], 0);
  goal.userData.setFrame(frames[frames.length - 1], frames.length - 1);

  const colours = data.clearance.map((d) => clearanceColour(d, data.clearance_target));
  scene.add(traceLine(data.trace, colours, false));
  if (data.seed_trace.length > 1) scene.add(traceLine(data.seed_trace, null, true));

  const slider = document.getElementById('slider');
  const play = document.getElementById('play');
  const plot = document.getElementById('plot');
  let frame = 0;
  let playing = false;
  const show = (k) => {
    frame = Math.max(0, Math.min(frames.length - 1, k));
    robot.userData.setFrame(frames[frame], frame);
    robot.updateMatrixWorld(true);
    slider.value = String(Math.round((1000 * frame) / Math.max(1, frames.length - 1)));
    document.getElementById('frame').textContent =
      `point ${frame + 1}/${frames.length}, clearance ${data.clearance[frame].toFixed(4)}`;
    drawClearancePlot(plot, data.clearance, data.clearance_target, frame);
  };
  slider.addEventListener('input', () => show(Math.round((Number(slider.value) / 1000) * (frames.length - 1))));
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'Pause' : 'Play';
  });
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / (window.innerHeight - 140);
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight - 140);
  });
  let last = performance.now();
  renderer.setAnimationLoop((now) => {
    if (playing && now - last > 1000 / 30) {
      last = now;
      show(frame + 1 >= frames.length ? 0 : frame + 1);
    }
    controls.update();
    renderer.render(scene, camera);
  });
  show(0);
  // For the browser test and for scripts: where the robot's last link is, and the frame shown.
  window.varplanView = {
    frames: frames.length,
    frame: () => frame,
    tipPosition: () => {
      let last = null;
      robot.traverse((node) => { if (node.isMesh) last = node; });
      const p = new THREE.Vector3();
      last.getWorldPosition(p);
      return [p.x, p.y, p.z];
    },
  };
}

main();
