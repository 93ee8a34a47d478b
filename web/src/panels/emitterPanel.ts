// Owns the particle panel: placing an emitter, the session's emitters (every viewer's), the
// selected emitter's rate, speed, lifetime, trail length, attract and follow-reflections
// switches, size, gizmo mode and selection, and its readings from the latest streamed state:
// particles alive, spawned, and the mean distance a particle moved per step.
import { selectionLabel } from '../api/convert';
import { formatNumber } from '../format';
import type { Store } from '../state/store';
import type { EmitterDef } from '../state/uiState';
import type { GizmoMode } from '../view/toolGizmo';
import { checkbox, h, numberRow, panel, renderToolList, segmented } from './dom';
import { SelectionEditor, type SelectionContext } from './selectionEditor';

export interface EmitterActions {
  place(): void;
  remove(id: number): void;
  update(id: number, def: EmitterDef): void;  // replaces the emitter (the API has no update)
  setMode(mode: GizmoMode): void;
}

export interface EmitterReading {
  iteration: bigint;
  alive: number;
  spawned: bigint;
  stepDistance: number | null;  // m per step, mean over particles seen in two states
}

export class EmitterPanel {
  readonly element: HTMLElement;
  private placeButton: HTMLButtonElement;
  private list = h('ul', { class: 'tools', 'data-testid': 'emitter-list' });
  private details = h('div');
  private readings = h('dl', { class: 'kv', 'data-testid': 'emitter-readings' });
  private ids: number[] = [];
  private latest = new Map<number, EmitterReading>();
  private mode: GizmoMode = 'translate';

  constructor(private store: Store, private selection: SelectionContext,
              private actions: EmitterActions) {
    this.placeButton = h('button', { 'data-testid': 'place-emitter', onclick: () => actions.place(),
                                     title: 'click a surface to place a particle emitter above it' },
                         '+ emitter');
    this.element = panel('Particles', h('div', { class: 'row' }, this.placeButton), this.list, this.details);
    store.subscribe((s, p) => {
      if (s.selected !== p.selected || s.tools !== p.tools) this.renderList();
      if (s.selected !== p.selected) this.renderDetails();
    });
    this.renderList();
  }

  setPlacing(on: boolean): void { this.placeButton.classList.toggle('active', on); }

  setTools(ids: number[]): void {
    if (ids.join() === this.ids.join()) return;
    this.ids = ids;
    this.renderList();
    this.renderDetails();
  }

  setReading(id: number, reading: EmitterReading): void {
    this.latest.set(id, reading);
    if (id === this.store.get().selected) this.renderReadings();
  }

  private renderList(): void {
    const { selected, tools } = this.store.get();
    renderToolList(this.list, this.ids.map((id) => {
      const def = tools[id];
      const r = this.latest.get(id);
      return { id, label: def?.kind === 'emitter' ? `emitter, ${selectionLabel(def.selection)}`
                                                   : 'emitter (placed by another viewer)',
               reading: r ? `${r.alive} particles` : '' };
    }), selected, (id) => this.store.set({ selected: id }), (id) => this.actions.remove(id),
    'no emitters: place one on a surface');
  }

  private renderReadings(): void {
    const r = this.latest.get(this.store.get().selected);
    if (!r) {
      this.readings.replaceChildren(h('dt', {}, ''), h('dd', {}, 'waiting for the first particles…'));
      return;
    }
    Object.assign(this.readings.dataset, {
      alive: String(r.alive), spawned: String(r.spawned), iteration: String(r.iteration),
      stepDistance: r.stepDistance === null ? '' : String(r.stepDistance) });
    const rows: Array<[string, string]> = [
      ['particles', `${r.alive} alive, ${r.spawned} spawned`],
      ['moving', r.stepDistance === null ? '–' : `${formatNumber(r.stepDistance)} m per step (mean)`],
      ['iteration', `${r.iteration}`],
    ];
    this.readings.replaceChildren(...rows.flatMap(([k, v]) => [h('dt', {}, k), h('dd', {}, v)]));
  }

  private renderDetails(): void {
    const id = this.store.get().selected;
    const def = this.store.get().tools[id];
    if (!id || !this.ids.includes(id)) { this.details.replaceChildren(); return; }
    const edit = (patch: Partial<EmitterDef>) => {
      const current = this.store.get().tools[id];
      if (current?.kind === 'emitter') this.actions.update(id, { ...current, ...patch });
    };
    const whole = (v: number) => Number.isInteger(v) && v >= 1;
    const settings = def?.kind === 'emitter' ? [
      h('div', { class: 'row' }, h('label', {}, 'gizmo'),
        segmented([['translate', 'move'], ['scale', 'resize']], this.mode,
                  (m) => { this.mode = m as GizmoMode; this.actions.setMode(this.mode); this.renderDetails(); })),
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
    ] : [h('div', { class: 'muted' }, 'placed by another viewer: its settings are not known to this page')];
    this.details.replaceChildren(h('h2', { style: 'margin-top:12px' }, `Emitter #${id}`),
                                 this.readings, ...settings);
    this.renderReadings();
  }
}
