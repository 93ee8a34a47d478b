// Owns matching the three.js camera to the server's: position, forward, up and vertical field
// of view in, the same out, with the orbit pivot placed in front of the camera at the depth of
// the scene's centre.
import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { CameraState } from '../state/uiState';

export function applyCamera(c: CameraState, camera: THREE.PerspectiveCamera,
                            controls: OrbitControls, sceneCentre: THREE.Vector3): void {
  const position = new THREE.Vector3(...c.position);
  const forward = new THREE.Vector3(...c.forward).normalize();
  camera.position.copy(position);
  camera.up.set(...c.up).normalize();
  camera.fov = THREE.MathUtils.radToDeg(c.fov);
  camera.updateProjectionMatrix();
  const depth = Math.max(0.05, sceneCentre.clone().sub(position).dot(forward));
  controls.target.copy(position).addScaledVector(forward, depth);
  camera.lookAt(controls.target);
  controls.update();
}

export function readCamera(camera: THREE.PerspectiveCamera): CameraState {
  camera.updateMatrixWorld();
  const forward = camera.getWorldDirection(new THREE.Vector3());
  const up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1).normalize();
  const round = (v: THREE.Vector3): [number, number, number] => [v.x, v.y, v.z];
  return { position: round(camera.position), forward: round(forward), up: round(up),
           fov: THREE.MathUtils.degToRad(camera.fov) };
}
