// Owns the volume panel: adding a box, the session's volumes, the selected box's resolution,
// density, gizmo mode and selection, the legend of its ray-marched view (voxel luminance on a
// log scale, W/(m² sr m)), and its totals from the latest streamed grid: the flux it scatters
// per pass, the peak voxel, the voxels lit, and the bytes it streamed.
import { selectionLabel } from '../api/convert';
import type { VolumeTotals } from '../api/volumeGrid';
import { viridisTable } from '../colourMap';
import { formatNumber, logTicks, withUnit } from '../format';
import type { Store } from '../state/store';
import type { VolumeDef } from '../state/uiState';
import { h, numberRow, select } from './dom';
import { LegendBar } from './legendBar';
import { SelectionEditor, type SelectionContext } from './selectionEditor';
import { ToolPanel, type ToolPanelActions } from './toolPanel';

export interface VolumeActions extends ToolPanelActions {
  add(): void;
  update(id: number, def: VolumeDef): void;  // replaces the box (the API has no UpdateVolume)
  setStops(stops: number): void;
}

export interface VolumeReading {
  iteration: bigint;
  resolution: number;
  maxRadiance: number;  // largest channel, W/(m^2 sr m)
  totals: VolumeTotals;
  streamedBytes: number;
  rawBytes: number;
}

const palette = viridisTable();
const unit = 'W/(m^2 sr m)';

export class VolumePanel extends ToolPanel<VolumeReading> {
  private legend = new LegendBar('volume-legend');
  stops = 10;  // the legend spans max x 2^-stops .. max

  constructor(store: Store, private selection: SelectionContext, private actions: VolumeActions) {
    super(store, 'Volume', 'Volumes',
          h('div', { class: 'row' }, h('button', {
            'data-testid': 'add-volume', onclick: () => actions.add(),
            title: 'a box around the scene; move and resize it with the gizmo' }, '+ volume box')),
          'volume-totals', actions);
    this.renderList();
  }

  protected listItem(id: number) {
    const def = this.store.get().tools[id];
    const r = this.latest.get(id);
    return { id, label: def?.kind === 'volume' ? `${def.resolution}³, ${selectionLabel(def.selection)}`
                                                : 'volume (set up elsewhere, not drawn here)',
             reading: r ? withUnit(r.totals.scatteredLuminance, 'W') : '' };
  }

  protected emptyList(): string { return 'no volumes'; }

  protected renderReadings(): void {
    const r = this.latest.get(this.store.get().selected);
    const lo = r ? r.maxRadiance * 2 ** -this.stops : 0;
    this.legend.show(r && r.maxRadiance > 0 ? { rgb: palette, min: lo, max: r.maxRadiance, log: true, unit } : null,
                     r ? logTicks(lo, r.maxRadiance) : [], 'voxel luminance, log scale');
    if (!r) { this.showReadings(null, 'waiting for the first grid…'); return; }
    const t = r.totals;
    this.readings.dataset.scattered = String(t.scatteredLuminance);
    this.readings.dataset.iteration = String(r.iteration);
    this.readings.dataset.resolution = String(r.resolution);
    this.showReadings([
      ['scattered', `${withUnit(t.scatteredLuminance, 'W')} per pass (luminance)`],
      ['RGB', `${t.scatteredPerPass.map((v) => formatNumber(v)).join(', ')} W`],
      ['peak voxel', withUnit(t.peakLuminance, unit.replace('^2', '²'))],
      ['lit voxels', `${t.litVoxels} of ${t.voxels} (${r.resolution}³)`],
      ['stream', `${formatNumber(r.streamedBytes / 1024)} KiB per grid (${formatNumber(r.rawBytes / 1024)} KiB raw)`],
      ['iteration', `${r.iteration}`],
    ], '');
  }

  protected detailRows(id: number): HTMLElement[] {
    const def = this.store.get().tools[id];
    const edit = (patch: Partial<VolumeDef>) => {
      const current = this.store.get().tools[id];
      if (current?.kind === 'volume') this.actions.update(id, { ...current, ...patch });
    };
    const shape = def?.kind === 'volume' ? [
      h('div', { class: 'row' }, h('label', {}, 'voxels'),
        select([32, 48, 64, 96, 128].map((n): [string, string] => [String(n), `${n}³`]), String(def.resolution),
               (n) => edit({ resolution: Number(n) }), { 'data-testid': 'volume-resolution' }),
        this.gizmoButtons()),
      numberRow('density', def.density, '1/m (scattering)', (density) => edit({ density })),
      h('div', { class: 'row muted' }, `box ${def.halfExtent.map((e) => formatNumber(2 * e)).join(' × ')} m`),
      new SelectionEditor(this.selection, def.selection, (selection) => edit({ selection }),
                          'volume-selection').element,
    ] : [h('div', { class: 'muted' },
           'set up elsewhere as a turned box, which this page does not edit: listed, not drawn')];
    return [...shape, this.legend.element,
      numberRow('range', this.stops, 'stops below the peak', (s) => {
        this.stops = Math.round(s);
        this.actions.setStops(this.stops);
        this.renderReadings();
      }, { min: 2, max: 16, step: 1, style: 'width:4em' }, (s) => s >= 2 && s <= 16),
      this.readings];
  }
}
