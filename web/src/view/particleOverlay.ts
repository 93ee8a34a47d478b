// Owns the particle emitters drawn over the image: each emitter's sphere, its particles (see
// ParticleDrawing) with their heads gliding from one streamed state to the next over the time
// between states (the server steps once per photon pass); and the gizmo that moves and resizes
// the selected emitter.
import * as THREE from 'three';
import type { ParticleStates } from '../gen/lightscope/v1/events_pb';
import { headsAt, type ParticleState, type Point } from '../particleMotion';
import type { EmitterDef } from '../state/uiState';
import { ParticleDrawing } from './particleDrawing';
import { ToolOverlay } from './toolOverlay';

const unitSphere = new THREE.IcosahedronGeometry(1, 2);

interface EmitterObjects {
  def: EmitterDef;
  handle: THREE.Group;  // at the centre, scaled by the radius; what the gizmo moves
  drawing: ParticleDrawing;
  states: ParticleState[];
  previous: Map<number, Point>;   // heads as drawn when the latest state came
  arrival: number;                // ms, performance.now() of the latest state
  interval: number;               // ms, smoothed time between states
}

export class ParticleOverlay extends ToolOverlay<EmitterDef, EmitterObjects> {
  protected readonly drawnKey = 'drawnEmitters';
  private animating = false;

  setStates(id: number, update: ParticleStates): void {
    const o = this.items.get(id);
    if (!o) return;
    const now = performance.now();
    // Heads start where they are drawn now, so that a state arriving early does not jump.
    const drawn = headsAt(o.previous, o.states, this.fraction(o, now));
    o.previous = new Map(o.states.map((p, i) => [p.id, drawn[i]]));
    o.interval = Math.min(1000, Math.max(50, 0.7 * o.interval + 0.3 * (now - o.arrival)));
    o.arrival = now;
    o.states = update.particles.map((p) => ({
      id: p.id, position: [p.position?.x ?? 0, p.position?.y ?? 0, p.position?.z ?? 0] }));
    o.drawing.setTrails(update.particles.map((p) => p.trail), o.states.map((p) => p.position));
    this.animate();
  }

  private fraction(o: EmitterObjects, now: number): number {
    return (now - o.arrival) / o.interval;
  }

  // Moves every emitter's heads (and the tip segments to them) until each reached its state.
  private animate(): void {
    if (this.animating) return;
    this.animating = true;
    const frame = () => {
      const now = performance.now();
      let moving = false;
      for (const o of this.items.values()) {
        const f = this.fraction(o, now);
        moving ||= f < 1;
        o.drawing.setHeads(headsAt(o.previous, o.states, f));
      }
      this.viewer.redraw();
      if (moving) requestAnimationFrame(frame); else this.animating = false;
    };
    requestAnimationFrame(frame);
  }

  protected create(_id: number, def: EmitterDef): EmitterObjects {
    const handle = new THREE.Group();
    handle.add(new THREE.Mesh(unitSphere, new THREE.MeshBasicMaterial({
      color: 0xffc14d, transparent: true, opacity: 0.12, depthWrite: false })));
    handle.add(new THREE.LineSegments(new THREE.EdgesGeometry(unitSphere), new THREE.LineBasicMaterial({
      color: 0xffc14d, transparent: true, opacity: 0.5 })));
    const drawing = new ParticleDrawing();
    this.viewer.scene.add(handle, ...drawing.objects);
    return { def, handle, drawing, states: [], previous: new Map(), arrival: performance.now(), interval: 250 };
  }

  protected place(o: EmitterObjects): void {
    o.handle.position.set(...o.def.centre);
    o.handle.scale.setScalar(o.def.radius);
  }

  protected dispose(o: EmitterObjects): void {
    for (const obj of [o.handle, ...o.drawing.objects]) {
      obj.traverse((c) => {
        const m = c as THREE.Mesh;
        if (m.geometry && m.geometry !== unitSphere) m.geometry.dispose();
        (m.material as THREE.Material | undefined)?.dispose();
      });
      this.viewer.scene.remove(obj);
    }
  }

  protected edited(o: EmitterObjects): EmitterDef {
    const h = o.handle;
    const radius = Math.max(1e-3, Math.max(h.scale.x, h.scale.y, h.scale.z));
    h.scale.setScalar(radius);
    return { ...o.def, centre: [h.position.x, h.position.y, h.position.z], radius };
  }
}
