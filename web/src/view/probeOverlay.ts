// Owns the probes drawn over the image: each probe's shape (sphere or disc), its spherical plot
// (ProbeUpdate mesh), its light paths as 3D arrows (colour = the segment's flux chroma,
// thickness = share) labelled with light and object names, the highlight of one path, and the
// gizmo (TransformControls) that moves, resizes or turns the selected probe.
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { LightPaths, SphericalPlotMesh } from '../gen/lightscope/v1/events_pb';
import { pointLabel, type SceneNames } from '../lightPaths';
import type { ProbeDef, Vec3Tuple } from '../state/uiState';
import type { GizmoMode } from './toolGizmo';
import { ToolOverlay } from './toolOverlay';

const unitSphere = new THREE.SphereGeometry(1, 32, 16);
const unitDisc = new THREE.CircleGeometry(1, 48);
const shaft = new THREE.CylinderGeometry(1, 1, 1, 10).translate(0, 0.5, 0);
const head = new THREE.ConeGeometry(1, 1, 14).translate(0, -0.5, 0);
const yAxis = new THREE.Vector3(0, 1, 0);
const zAxis = new THREE.Vector3(0, 0, 1);

interface ProbeObjects {
  def: ProbeDef;
  handle: THREE.Group;      // at the centre, scaled by the radius; what the gizmo moves
  plot: THREE.Mesh | null;
  paths: THREE.Group;       // one child group per light path, in the list's order
}

function disposeTree(o: THREE.Object3D): void {
  o.traverse((c) => {
    const m = (c as THREE.Mesh).material as THREE.Material | undefined;
    m?.dispose();
    if (c instanceof CSS2DObject) c.element.remove();
  });
}

export class ProbeOverlay extends ToolOverlay<ProbeDef, ProbeObjects> {
  protected readonly drawnKey = 'drawnProbes';
  private diagonal = 1;

  setSceneDiagonal(d: number): void { this.diagonal = d; }

  // Discs turn.
  override setMode(mode: GizmoMode): void { this.gizmo.setMode(mode); }

  protected override selectionChanged(): void {
    for (const [id, o] of this.items) {
      (o.handle.children[0] as THREE.Mesh<THREE.BufferGeometry, THREE.MeshBasicMaterial>)
        .material.opacity = id === this.selected ? 0.35 : 0.18;
    }
  }

  setPlot(id: number, mesh: SphericalPlotMesh | undefined): void {
    const o = this.items.get(id);
    if (!o || !mesh || mesh.positions.length === 0) return;
    if (o.plot) { o.plot.geometry.dispose(); this.viewer.scene.remove(o.plot); }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(mesh.colours, 3));
    geometry.setIndex(mesh.indices);
    geometry.computeVertexNormals();
    o.plot = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
      vertexColors: true, transparent: true, opacity: 0.85 }));
    this.viewer.scene.add(o.plot);
    this.viewer.redraw();
  }

  setPaths(id: number, update: LightPaths, names: SceneNames): void {
    const o = this.items.get(id);
    if (!o) return;
    disposeTree(o.paths);
    o.paths.clear();
    const thickness = this.diagonal * 0.004;
    const labelled = new Set<string>();
    for (const path of update.paths) {
      const group = new THREE.Group();
      const width = thickness * (0.35 + Math.sqrt(path.share));
      for (let i = 0; i + 1 < path.points.length; ++i) {
        const a = path.points[i].position!, b = path.points[i + 1].position!;
        const from = new THREE.Vector3(a.x, a.y, a.z), to = new THREE.Vector3(b.x, b.y, b.z);
        const c = path.segmentChroma[i];
        const material = new THREE.MeshBasicMaterial({
          color: new THREE.Color(c?.r ?? 1, c?.g ?? 1, c?.b ?? 1), transparent: true, opacity: 0.9 });
        group.add(this.arrow(from, to, width, material));
      }
      path.points.forEach((p, i) => {
        const key = `${p.position!.x.toFixed(3)},${p.position!.y.toFixed(3)},${p.position!.z.toFixed(3)}`;
        if (i === path.points.length - 1 || labelled.has(key)) return;
        labelled.add(key);
        const element = document.createElement('div');
        element.className = 'path-label';
        element.textContent = pointLabel(path, i, names);
        const label = new CSS2DObject(element);
        label.position.set(p.position!.x, p.position!.y, p.position!.z);
        group.add(label);
      });
      o.paths.add(group);
    }
    this.viewer.redraw();
  }

  // Brings one light path of a probe forward and dims the others; index null: all equal.
  highlight(id: number, index: number | null): void {
    const o = this.items.get(id);
    if (!o) return;
    o.paths.children.forEach((group, i) => group.traverse((c) => {
      const m = (c as THREE.Mesh).material as THREE.MeshBasicMaterial | undefined;
      if (m) m.opacity = index === null ? 0.9 : i === index ? 1 : 0.12;
      if (c instanceof CSS2DObject) c.element.style.opacity = index === null || i === index ? '1' : '0.2';
    }));
    this.viewer.redraw();
  }

  // A shaft from `from` to `to` with a head at `to`, pointing the way the light travels.
  private arrow(from: THREE.Vector3, to: THREE.Vector3, width: number,
                material: THREE.Material): THREE.Group {
    const arrow = new THREE.Group();
    const direction = to.clone().sub(from);
    const length = direction.length();
    const headLength = Math.min(length * 0.4, width * 6);
    const body = new THREE.Mesh(shaft, material);
    body.scale.set(width, Math.max(1e-4, length - headLength), width);
    const tip = new THREE.Mesh(head, material);
    tip.scale.set(width * 2.6, headLength, width * 2.6);
    tip.position.y = length;
    arrow.add(body, tip);
    arrow.position.copy(from);
    arrow.quaternion.setFromUnitVectors(yAxis, direction.normalize());
    return arrow;
  }

  protected create(id: number, def: ProbeDef): ProbeObjects {
    const handle = new THREE.Group();
    const material = new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true,
                                                   opacity: 0.18, side: THREE.DoubleSide,
                                                   depthWrite: false });
    handle.add(new THREE.Mesh(def.kind === 'sphere' ? unitSphere : unitDisc, material));
    const outline = new THREE.LineSegments(
      new THREE.EdgesGeometry(def.kind === 'sphere' ? new THREE.IcosahedronGeometry(1, 1) : unitDisc),
      new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.6 }));
    handle.add(outline);
    if (def.kind === 'disc') {
      const normal = new THREE.ArrowHelper(zAxis, new THREE.Vector3(), 1, 0xffd24d, 0.3, 0.15);
      handle.add(normal);
    }
    handle.userData.toolId = id;
    const paths = new THREE.Group();
    this.viewer.scene.add(handle, paths);
    return { def, handle, plot: null, paths };
  }

  protected place(o: ProbeObjects): void {
    o.handle.position.set(...o.def.centre);
    o.handle.scale.setScalar(o.def.radius);
    if (o.def.kind === 'disc') {
      o.handle.quaternion.setFromUnitVectors(zAxis, new THREE.Vector3(...o.def.normal).normalize());
    }
  }

  protected dispose(o: ProbeObjects): void {
    for (const obj of [o.handle, o.paths, o.plot]) {
      if (!obj) continue;
      disposeTree(obj);
      this.viewer.scene.remove(obj);
    }
  }

  protected edited(o: ProbeObjects): ProbeDef {
    const h = o.handle;
    const radius = Math.max(1e-3, Math.max(h.scale.x, h.scale.y, h.scale.z));
    h.scale.setScalar(radius);
    const centre: Vec3Tuple = [h.position.x, h.position.y, h.position.z];
    return o.def.kind === 'sphere'
      ? { ...o.def, centre, radius }
      : { ...o.def, centre, radius,
          normal: zAxis.clone().applyQuaternion(h.quaternion).toArray() as Vec3Tuple };
  }
}
