// Owns the particle panel: placing an emitter, the session's emitters, the selected emitter's
// rate, speed, lifetime, trail length, attract and follow-reflections switches, size, gizmo mode
// and selection, and its readings from the latest streamed state: particles alive, spawned,
// and the mean distance a particle moved per step.
import { selectionLabel } from '../api/convert';
import { formatNumber } from '../format';
import type { Store } from '../state/store';
import type { EmitterDef } from '../state/uiState';
import { checkbox, h, numberRow } from './dom';
import { SelectionEditor, type SelectionContext } from './selectionEditor';
import { ToolPanel, type ToolPanelActions } from './toolPanel';

export interface EmitterActions extends ToolPanelActions {
  place(): void;
  update(id: number, def: EmitterDef): void;  // replaces the emitter (the API has no update)
}

export interface EmitterReading {
  iteration: bigint;
  alive: number;
  spawned: bigint;
  stepDistance: number | null;  // m per step, mean over particles seen in two states
}

export class EmitterPanel extends ToolPanel<EmitterReading> {
  private placeButton: HTMLButtonElement;

  constructor(store: Store, private selection: SelectionContext, private actions: EmitterActions) {
    const placeButton = h('button', { 'data-testid': 'place-emitter', onclick: () => actions.place(),
                                      title: 'click a surface to place a particle emitter above it' },
                          '+ emitter');
    super(store, 'Emitter', 'Particles', h('div', { class: 'row' }, placeButton), 'emitter-readings', actions);
    this.placeButton = placeButton;
    this.renderList();
  }

  setPlacing(on: boolean): void { this.placeButton.classList.toggle('active', on); }

  protected listItem(id: number) {
    const def = this.store.get().tools[id];
    const r = this.latest.get(id);
    return { id, label: def?.kind === 'emitter' ? `emitter, ${selectionLabel(def.selection)}`
                                                 : 'emitter (set up elsewhere, not drawn here)',
             reading: r ? `${r.alive} particles` : '' };
  }

  protected emptyList(): string { return 'no emitters: place one on a surface'; }

  protected renderReadings(): void {
    const r = this.latest.get(this.store.get().selected);
    if (!r) { this.showReadings(null, 'waiting for the first particles…'); return; }
    Object.assign(this.readings.dataset, {
      alive: String(r.alive), spawned: String(r.spawned), iteration: String(r.iteration),
      stepDistance: r.stepDistance === null ? '' : String(r.stepDistance) });
    this.showReadings([
      ['particles', `${r.alive} alive, ${r.spawned} spawned`],
      ['moving', r.stepDistance === null ? '–' : `${formatNumber(r.stepDistance)} m per step (mean)`],
      ['iteration', `${r.iteration}`],
    ], '');
  }

  protected detailRows(id: number): HTMLElement[] {
    const def = this.store.get().tools[id];
    if (def?.kind !== 'emitter') {
      return [this.readings, h('div', { class: 'muted' },
        'set up elsewhere with a particle size or count this page does not edit: listed, not drawn')];
    }
    const edit = (patch: Partial<EmitterDef>) => {
      const current = this.store.get().tools[id];
      if (current?.kind === 'emitter') this.actions.update(id, { ...current, ...patch });
    };
    const whole = (v: number) => Number.isInteger(v) && v >= 1;
    return [
      this.readings,
      h('div', { class: 'row' }, h('label', {}, 'gizmo'), this.gizmoButtons()),
      numberRow('radius', def.radius, 'm', (radius) => edit({ radius })),
      numberRow('rate', def.spawn, 'particles per step', (spawn) => edit({ spawn })),
      numberRow('speed', def.speed, 'm per step', (speed) => edit({ speed }), { 'data-testid': 'emitter-speed' }),
      numberRow('lifetime', def.lifetime, 'steps', (lifetime) => edit({ lifetime }), { step: 1 }, whole),
      numberRow('trail', def.trail, 'positions', (trail) => edit({ trail }), { step: 1 }, (v) => whole(v) && v >= 2),
      h('div', { class: 'row' },
        checkbox('follow reflections', def.reflections, (reflections) => edit({ reflections })),
        checkbox('attract', def.attract, (attract) => edit({ attract }),
                 { title: 'move towards the light sources instead of with the light' })),
      new SelectionEditor(this.selection, def.selection, (selection) => edit({ selection }),
                          'emitter-selection').element,
    ];
  }
}
