// Obstacles and meshes for the viewer: the world's shapes in three.js, z up.
import * as THREE from 'three';

/** A mesh file's contents (ArrayBuffer) as a three.js object, by the file's extension. */
export function parseMesh(loaders, path, buffer) {
  const extension = path.split('.').pop().toLowerCase();
  if (extension === 'stl') {
    return new THREE.Mesh(loaders.stl.parse(buffer), new THREE.MeshStandardMaterial());
  }
  const text = new TextDecoder().decode(buffer);
  if (extension === 'obj') return loaders.obj.parse(text);
  if (extension === 'dae') return loaders.dae.parse(text, '').scene;
  throw new Error('cannot draw a mesh of type .' + extension + ': ' + path);
}

const obstacleMaterial = () =>
  new THREE.MeshStandardMaterial({ color: 0x7f8c8d, transparent: true, opacity: 0.8, roughness: 0.8 });

/** Cylinders and capsules lie along three.js's y axis; the contract's lie along z. */
function alongZ(geometry) {
  geometry.rotateX(Math.PI / 2);
  return geometry;
}

function geometryOf(obstacle, data) {
  switch (obstacle.type) {
    case 'box': return new THREE.BoxGeometry(...obstacle.size);
    case 'sphere': return new THREE.SphereGeometry(obstacle.radius, 32, 16);
    case 'cylinder': return alongZ(new THREE.CylinderGeometry(obstacle.radius, obstacle.radius, obstacle.length, 32));
    case 'capsule': return alongZ(new THREE.CapsuleGeometry(obstacle.radius, obstacle.length, 8, 24));
    case 'polygon': {
      const shape = new THREE.Shape(obstacle.points.map((p) => new THREE.Vector2(p[0], p[1])));
      return new THREE.ExtrudeGeometry(shape, { depth: data.extrude, bevelEnabled: false });
    }
    default: return null;
  }
}

function placed(object, pose) {
  object.position.set(pose[0], pose[1], pose[2]);
  object.quaternion.set(pose[3], pose[4], pose[5], pose[6]);
  return object;
}

/** One obstacle of the problem's world, placed by its pose [x, y, z, qx, qy, qz, qw]. */
export function makeObstacle(obstacle, data, loaders, decode) {
  if (obstacle.type === 'mesh') {
    const object = parseMesh(loaders, obstacle.file, decode(obstacle.data));
    object.traverse((node) => { if (node.isMesh) node.material = obstacleMaterial(); });
    object.scale.set(...obstacle.scale);
    return placed(object, obstacle.pose);
  }
  if (obstacle.type === 'bounds') {
    const [x0, y0, x1, y1] = obstacle.rectangle;
    const points = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]].map((p) => new THREE.Vector3(p[0], p[1], 0));
    return new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0x333333 }));
  }
  return placed(new THREE.Mesh(geometryOf(obstacle, data), obstacleMaterial()), obstacle.pose);
}
