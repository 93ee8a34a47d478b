// Owns the particle tool's wiring: "+ emitter" then a click on a surface places an emitter
// above it, the gizmo and the panel update it, and each streamed ParticleStates goes to the
// overlay (trails and moving heads) and, with the distance moved per step, to the panel.
import type * as THREE from 'three';
import { emitterDefinition } from './api/convert';
import type { ParticleStates } from './gen/lightscope/v1/events_pb';
import { meanStepDistance, type ParticleState } from './particleMotion';
import { EmitterPanel } from './panels/emitterPanel';
import { defaultSelection, type EmitterDef } from './state/uiState';
import { addTool, knownDefs, removeTool, updateTool, type ToolContext } from './toolContext';
import { ParticleOverlay } from './view/particleOverlay';

const round2 = (v: number) => Number(v.toPrecision(2));

export function setupEmitters(ctx: ToolContext, onPlace: () => void) {
  const overlay = new ParticleOverlay(ctx.viewer);
  const previous = new Map<number, { iteration: bigint; particles: ParticleState[] }>();
  let ids: number[] = [];

  const add = (def: EmitterDef) => void addTool(ctx, 'AddEmitter', def,
    () => ctx.api.sessions.addEmitter({ sessionId: ctx.sessionId, emitter: emitterDefinition(def) }));
  const update = (id: number, def: EmitterDef) => void updateTool(ctx, 'UpdateEmitter', id, def,
    () => ctx.api.sessions.updateEmitter({ sessionId: ctx.sessionId, toolId: id, emitter: emitterDefinition(def) }));
  const panel = new EmitterPanel(ctx.store, ctx.selection, {
    place: onPlace,
    remove: (id) => void removeTool(ctx, id),
    update,
    setMode: (mode) => overlay.setMode(mode),
  });
  overlay.onEdit = update;
  const redraw = () => overlay.setTools(knownDefs(ctx.store, ids, ['emitter']), ctx.store.get().selected);
  ctx.store.subscribe((s, p) => { if (s.tools !== p.tools || s.selected !== p.selected) redraw(); });

  return {
    panel,
    gizmoActive: () => overlay.gizmoActive(),
    // A new emitter floating two radii above a picked surface point.
    place(point: THREE.Vector3, normal: THREE.Vector3): void {
      const radius = round2(0.04 * ctx.diagonal);
      const c = point.clone().addScaledVector(normal, 2 * radius);
      add({ kind: 'emitter', centre: [c.x, c.y, c.z], radius, spawn: 10,
            speed: round2(0.02 * ctx.diagonal), lifetime: 100, trail: 32, attract: false,
            reflections: true, selection: defaultSelection() });
    },
    setTools(emitterIds: number[]): void {
      ids = emitterIds;
      panel.setTools(ids);
      redraw();
    },
    show(u: ParticleStates): void {
      if (!ids.includes(u.toolId)) return;
      const particles = u.particles.map((p): ParticleState => ({
        id: p.id, position: [p.position?.x ?? 0, p.position?.y ?? 0, p.position?.z ?? 0] }));
      const before = previous.get(u.toolId);
      if (before && before.iteration === u.iteration) return;  // nothing moved
      previous.set(u.toolId, { iteration: u.iteration, particles });
      const steps = before ? Number(u.iteration - before.iteration) : 0;
      panel.setReading(u.toolId, {
        iteration: u.iteration, alive: particles.length, spawned: u.spawned,
        stepDistance: before ? meanStepDistance(before.particles, particles, steps) : null });
      overlay.setStates(u.toolId, u);
    },
  };
}
