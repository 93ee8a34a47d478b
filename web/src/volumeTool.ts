// Owns the volume tool's wiring: "+ volume box" adds a box around the scene, the gizmo and the
// panel update it, and each streamed VolumeUpdate is decoded (in order, per volume) into the
// panel's totals and the overlay's 3D texture.
import { volumeDefinition } from './api/convert';
import { logBytes, voxelRadiance, volumeTotals } from './api/volumeGrid';
import type { VolumeUpdate } from './gen/lightscope/v1/events_pb';
import { VolumePanel } from './panels/volumePanel';
import { defaultSelection, type VolumeDef } from './state/uiState';
import { addTool, knownDefs, removeTool, updateTool, type ToolContext } from './toolContext';
import { VolumeOverlay } from './view/volumeOverlay';

export function setupVolumes(ctx: ToolContext) {
  const overlay = new VolumeOverlay(ctx.viewer);
  const grids = new Map<number, { update: VolumeUpdate; radiance: Float32Array }>();
  const newest = new Map<number, bigint>();
  let ids: number[] = [];

  const update = (id: number, def: VolumeDef) => void updateTool(ctx, 'UpdateVolume', id, def,
    () => ctx.api.sessions.updateVolume({ sessionId: ctx.sessionId, toolId: id, volume: volumeDefinition(def) }));
  const texture = (id: number) => {
    const g = grids.get(id);
    if (g) overlay.setGrid(id, logBytes(g.radiance, g.update.maxRadiance, panel.stops), g.update.resolution);
  };
  const panel = new VolumePanel(ctx.store, ctx.selection, {
    add: () => {
      const { min, max } = ctx.bounds;
      const least = 0.005 * ctx.diagonal;
      const def: VolumeDef = {
        kind: 'volume', centre: [0, 1, 2].map((a) => (min[a] + max[a]) / 2) as VolumeDef['centre'],
        halfExtent: [0, 1, 2].map((a) => Math.max(least, (max[a] - min[a]) / 2)) as VolumeDef['halfExtent'],
        resolution: 64, density: 1, selection: defaultSelection() };
      void addTool(ctx, 'AddVolume', def,
                   () => ctx.api.sessions.addVolume({ sessionId: ctx.sessionId, volume: volumeDefinition(def) }));
    },
    remove: (id) => void removeTool(ctx, id),
    update,
    setMode: (mode) => overlay.setMode(mode),
    setStops: () => { for (const id of grids.keys()) texture(id); },
  });
  overlay.onEdit = update;
  const redraw = () => overlay.setTools(knownDefs(ctx.store, ids, ['volume']), ctx.store.get().selected);
  ctx.store.subscribe((s, p) => { if (s.tools !== p.tools || s.selected !== p.selected) redraw(); });

  return {
    panel,
    gizmoActive: () => overlay.gizmoActive(),
    setTools(volumeIds: number[]): void {
      ids = volumeIds;
      for (const id of grids.keys()) if (!ids.includes(id)) grids.delete(id);
      panel.setTools(ids);
      redraw();
    },
    async show(u: VolumeUpdate): Promise<void> {
      newest.set(u.toolId, u.iteration);
      const radiance = await voxelRadiance(u);
      if (newest.get(u.toolId) !== u.iteration || !ids.includes(u.toolId)) return;  // a newer one came
      grids.set(u.toolId, { update: u, radiance });
      panel.setReading(u.toolId, {
        iteration: u.iteration, resolution: u.resolution, maxRadiance: u.maxRadiance,
        totals: volumeTotals(u, radiance), streamedBytes: u.radiance.length, rawBytes: Number(u.rawBytes) });
      texture(u.toolId);
    },
  };
}
