// Owns the scene's geometry in the page: downloads the stored files (DownloadScene), parses
// the glTF with three.js, draws it depth-only (it hides overlays behind surfaces, the SPPM image
// shows the colours), and answers picks: which object, where, with which surface normal.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import type { Api } from '../api/client';
import { SCENE_LAYER } from './viewer';

export interface Pick {
  point: THREE.Vector3;   // m, world
  normal: THREE.Vector3;  // unit, world, towards the viewer
  object: string;         // node name
}

async function download(api: Api, sceneId: string): Promise<Map<string, Uint8Array>> {
  const files = new Map<string, Uint8Array>();
  for await (const chunk of api.scenes.downloadScene({ sceneId })) {
    let file = files.get(chunk.path);
    if (!file) { file = new Uint8Array(Number(chunk.size)); files.set(chunk.path, file); }
    file.set(chunk.data, Number(chunk.offset));
  }
  return files;
}

export class SceneModel {
  readonly root = new THREE.Group();
  readonly bounds = new THREE.Box3();
  private raycaster = new THREE.Raycaster();

  static async load(api: Api, sceneId: string): Promise<SceneModel> {
    const files = await download(api, sceneId);
    const main = [...files.keys()].find((p) => /\.(glb|gltf)$/i.test(p));
    if (!main) throw new Error('the scene has no .glb or .gltf file');
    // External buffers and images of a .gltf resolve to the downloaded files.
    const urls = new Map([...files].map(([p, data]) =>
      [p, URL.createObjectURL(new Blob([data as Uint8Array<ArrayBuffer>]))]));
    const manager = new THREE.LoadingManager();
    manager.setURLModifier((url) => urls.get(decodeURIComponent(url).replace(/^\.\//, '')) ?? url);
    const gltf = await new GLTFLoader(manager).parseAsync(files.get(main)!.buffer as ArrayBuffer, '');
    for (const url of urls.values()) URL.revokeObjectURL(url);
    return new SceneModel(gltf.scene);
  }

  private constructor(scene: THREE.Object3D) {
    const depthOnly = new THREE.MeshBasicMaterial({ colorWrite: false, side: THREE.DoubleSide });
    scene.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) (o as THREE.Mesh).material = depthOnly;
      o.layers.enable(SCENE_LAYER);
    });
    // Drawn first, so that every overlay is depth-tested against it.
    scene.traverse((o) => { o.renderOrder = -1; });
    this.root.add(scene);
    this.root.updateMatrixWorld(true);
    this.bounds.setFromObject(this.root);
  }

  diagonal(): number { return this.bounds.getSize(new THREE.Vector3()).length(); }

  pick(ndc: THREE.Vector2, camera: THREE.Camera): Pick | null {
    this.raycaster.setFromCamera(ndc, camera);
    const hit = this.raycaster.intersectObject(this.root, true)[0];
    if (!hit || !hit.face) return null;
    const normal = hit.face.normal.clone().transformDirection(hit.object.matrixWorld);
    if (normal.dot(this.raycaster.ray.direction) > 0) normal.negate();
    return { point: hit.point, normal, object: hit.object.name || hit.object.parent?.name || '' };
  }
}
