// Owns what every tool overlay shares: the tools drawn (one handle object each, at the tool's
// place; what the gizmo moves), keeping them in step with the definitions the page knows, the
// gizmo on the selected one, and its release read back into a new definition. The viewport's
// data-drawn-probes (-volumes, -emitters) say where each tool's handle is drawn: its centre and
// scale (the radius, or the box's edges), by tool id (for the tests).
import type * as THREE from 'three';
import type { TransformControls } from 'three/addons/controls/TransformControls.js';
import { createGizmo, gizmoActive, type GizmoMode } from './toolGizmo';
import type { Viewer } from './viewer';

export abstract class ToolOverlay<Def, Objects extends { def: Def; handle: THREE.Object3D }> {
  protected items = new Map<number, Objects>();
  protected gizmo: TransformControls;
  protected selected = 0;
  // The viewport's data-drawn-* key ('drawnProbes').
  protected abstract readonly drawnKey: string;
  // A tool changed by the gizmo (on release).
  onEdit: (id: number, def: Def) => void = () => {};

  constructor(protected viewer: Viewer) {
    this.gizmo = createGizmo(viewer, () => {
      const o = this.items.get(this.selected);
      if (!o) return;
      o.def = this.edited(o);
      this.recordDrawn();
      this.onEdit(this.selected, o.def);
    });
  }

  gizmoActive(): boolean { return gizmoActive(this.gizmo); }

  // Boxes and emitters do not turn.
  setMode(mode: GizmoMode): void { this.gizmo.setMode(mode === 'rotate' ? 'translate' : mode); }

  // The tools to draw (definitions known to the page) and the one with the gizmo; drawn again
  // only when that changes (the session's list comes every 2 s, mostly the same).
  setTools(defs: Map<number, Def>, selected: number): void {
    let changed = selected !== this.selected;
    for (const [id, o] of this.items) {
      const def = defs.get(id);
      if (!def) this.drop(id);
      else if (JSON.stringify(o.def) !== JSON.stringify(def)) { o.def = def; this.place(o); }
      else continue;
      changed = true;
    }
    for (const [id, def] of defs) {
      if (this.items.has(id)) continue;
      const o = this.create(id, def);
      this.items.set(id, o);
      this.place(o);
      changed = true;
    }
    if (!changed) return;
    this.selected = selected;
    const target = this.items.get(selected);
    if (target && !this.gizmo.dragging) this.gizmo.attach(target.handle);
    else if (!target) this.gizmo.detach();
    this.selectionChanged();
    this.recordDrawn();
    this.viewer.redraw();
  }

  // Builds a tool's objects and adds them to the scene.
  protected abstract create(id: number, def: Def): Objects;
  // Puts the handle where the definition says.
  protected abstract place(o: Objects): void;
  // Removes the objects from the scene and frees them.
  protected abstract dispose(o: Objects): void;
  // The definition the handle shows after a drag.
  protected abstract edited(o: Objects): Def;
  protected selectionChanged(): void {}

  private recordDrawn(): void {
    const drawn = Object.fromEntries([...this.items].map(([id, o]) => [id, {
      centre: o.handle.position.toArray(), scale: o.handle.scale.toArray() }]));
    this.viewer.element.dataset[this.drawnKey] = JSON.stringify(drawn);
  }

  private drop(id: number): void {
    const o = this.items.get(id)!;
    if (this.gizmo.object === o.handle) this.gizmo.detach();
    this.dispose(o);
    this.items.delete(id);
  }
}
