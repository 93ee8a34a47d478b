// Owns the probe panel: placing sphere and disc probes, the session's probes (every viewer's),
// the selected probe's readings (illuminance, irradiance, flux) and cube map, size, gizmo mode,
// side and selection, and its light paths as a list ("30 % Lamp → Mirror (S) → probe") with
// the ε slider and clustering; hovering an entry highlights its arrow.
import type { LightPaths, ProbeUpdate } from '../gen/lightscope/v1/events_pb';
import { selectionLabel } from '../api/convert';
import { cubeCross } from '../cubeMap';
import { IrradianceKind, RadianceEncoding } from '../gen/lightscope/v1/events_pb';
import { decodeHalf } from '../halfFloat';
import { formatNumber, formatPercent, withUnit } from '../format';
import { pathChain, type SceneNames } from '../lightPaths';
import type { Store } from '../state/store';
import { isProbe, type ProbeDef } from '../state/uiState';
import type { GizmoMode } from '../view/toolGizmo';
import { h, panel, renderToolList, segmented } from './dom';
import { SelectionEditor, type SelectionContext } from './selectionEditor';

export interface ProbeActions {
  place(kind: 'sphere' | 'disc'): void;
  remove(id: number): void;
  update(id: number, def: ProbeDef): void;
  setMode(mode: GizmoMode): void;
  highlight(id: number, index: number | null): void;
}

const rgbCss = (r: number, g: number, b: number) =>
  `rgb(${[r, g, b].map((c) => Math.round(255 * Math.min(1, c) ** (1 / 2.2))).join(',')})`;

export class ProbePanel {
  readonly element: HTMLElement;
  private placeButtons: HTMLButtonElement[];
  private list = h('ul', { class: 'tools', 'data-testid': 'probe-list' });
  private details = h('div');
  private readings = h('dl', { class: 'kv', 'data-testid': 'probe-readings' });
  private cube = h('canvas', { class: 'cube-map', 'data-testid': 'probe-cube', width: 128, height: 96,
                               title: 'the light arriving at the probe: -X +Z +X -Z, +Y above, -Y below' });
  private paths = h('ul', { class: 'paths', 'data-testid': 'light-paths' });
  private pathsNote = h('div', { class: 'muted' });
  private ids: number[] = [];
  private latest = new Map<number, ProbeUpdate>();
  private mode: GizmoMode = 'translate';

  constructor(private store: Store, private selection: SelectionContext,
              private names: SceneNames, private actions: ProbeActions) {
    this.placeButtons = (['sphere', 'disc'] as const).map((kind) => h('button', {
      'data-testid': `place-${kind}`, title: `click a surface to place a ${kind} probe`,
      onclick: () => actions.place(kind) }, `+ ${kind} probe`));
    this.element = panel('Probes', h('div', { class: 'row' }, ...this.placeButtons), this.list, this.details);
    store.subscribe((s, p) => {
      if (s.selected !== p.selected || s.tools !== p.tools) this.renderList();
      if (s.selected !== p.selected) this.renderDetails();
    });
    this.renderDetails();
  }

  // Which button waits for a click on the scene ('' = none).
  setPlacing(kind: string): void {
    this.placeButtons.forEach((b, i) => b.classList.toggle('active', ['sphere', 'disc'][i] === kind));
  }

  setTools(ids: number[]): void {
    if (ids.join() === this.ids.join()) return;
    this.ids = ids;
    this.renderList();
    this.renderDetails();
  }

  setProbe(update: ProbeUpdate): void {
    this.latest.set(update.toolId, update);
    if (update.toolId === this.store.get().selected) { this.renderReadings(); this.renderCube(update); }
    this.renderList();
  }

  setPaths(update: LightPaths): void {
    if (update.toolId !== this.store.get().selected) return;
    this.pathsNote.textContent = update.paths.length ? '' : 'no light paths above ε yet';
    this.paths.replaceChildren(...update.paths.map((path, i) => {
      const c = path.segmentChroma.at(-1);
      return h('li', {
        'data-share': path.share, onmouseenter: () => this.actions.highlight(update.toolId, i),
        onmouseleave: () => this.actions.highlight(update.toolId, null) },
        h('span', { class: 'swatch', style: `background:${rgbCss(c?.r ?? 1, c?.g ?? 1, c?.b ?? 1)}` }),
        h('span', { class: 'share' }, formatPercent(path.share)),
        h('span', {}, pathChain(path, this.names)));
    }));
  }

  private renderList(): void {
    const { selected, tools } = this.store.get();
    renderToolList(this.list, this.ids.map((id) => {
      const def = tools[id];
      const lux = this.latest.get(id)?.illuminanceLux;
      return { id, label: isProbe(def) ? `${def.kind}, ${selectionLabel(def.selection)}`
                                       : 'probe (placed by another viewer)',
               reading: lux === undefined ? '' : withUnit(lux, 'lx') };
    }), selected, (id) => this.store.set({ selected: id }), (id) => this.actions.remove(id),
    'no probes: place one on a surface');
  }

  private renderCube(u: ProbeUpdate): void {
    const n = u.resolution;
    if (u.radianceEncoding !== RadianceEncoding.HALF || u.radiance.length !== 6 * n * n * 3 * 2) return;
    const { width, height, rgba } = cubeCross(decodeHalf(u.radiance), n);
    this.cube.width = width;
    this.cube.height = height;
    this.cube.getContext('2d')!.putImageData(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, width, height), 0, 0);
  }

  private renderReadings(): void {
    const u = this.latest.get(this.store.get().selected);
    // A sphere gathers from all directions: flux over πr² is scalar irradiance (fluence rate).
    const scalar = u?.irradianceKind === IrradianceKind.SCALAR ? 'scalar ' : '';
    const rows: Array<[string, string]> = u ? [
      [`${scalar}illuminance`, withUnit(u.illuminanceLux, 'lx')],
      [`${scalar}irradiance`, withUnit(((u.irradiance?.r ?? 0) + (u.irradiance?.g ?? 0) + (u.irradiance?.b ?? 0)) / 3, 'W/m²')],
      ['flux', withUnit(((u.totalFlux?.r ?? 0) + (u.totalFlux?.g ?? 0) + (u.totalFlux?.b ?? 0)) / 3, 'W per pass')],
      ['iteration', `${u.iteration}`],
    ] : [['', 'waiting for the first update…']];
    this.readings.replaceChildren(...rows.flatMap(([k, v]) => [h('dt', {}, k), h('dd', {}, v)]));
  }

  private renderDetails(): void {
    const state = this.store.get();
    const id = state.selected;
    const known = state.tools[id];
    const def = isProbe(known) ? known : undefined;
    // Details of a probe: one this page knows, or another viewer's (its shape unknown).
    if (!id || (!def && (known || !this.ids.includes(id)))) { this.details.replaceChildren(); return; }
    const edit = (patch: Partial<ProbeDef>) => {
      const current = this.store.get().tools[id];
      if (current) this.actions.update(id, { ...current, ...patch } as ProbeDef);
    };
    const shape = def ? [
      h('div', { class: 'row' }, h('label', {}, 'radius'),
        h('input', { type: 'number', step: 'any', min: 0.001, value: formatNumber(def.radius),
                     onchange: (e: Event) => {
                       const r = Number((e.target as HTMLInputElement).value);
                       if (r > 0) edit({ radius: r });
                     } }),
        h('span', { class: 'muted' }, 'm'),
        segmented([['translate', 'move'], ['scale', 'resize'], ...(def.kind === 'disc' ? [['rotate', 'turn'] as [string, string]] : [])],
                  this.mode, (m) => { this.mode = m as GizmoMode; this.actions.setMode(this.mode); this.renderDetails(); })),
      ...(def.kind === 'disc' ? [h('div', { class: 'row' }, h('label', {}, 'counts light'),
        segmented([['front', 'front'], ['back', 'back'], ['both', 'both']], def.side,
                  (side) => edit({ side: side as 'front' | 'back' | 'both' })))] : []),
      new SelectionEditor(this.selection, def.selection, (selection) => edit({ selection }),
                          'probe-selection').element,
    ] : [h('div', { class: 'muted' }, 'placed by another viewer: its shape is not known to this page')];
    const epsilon = h('input', { type: 'range', min: 0, max: 0.5, step: 0.01, value: state.epsilon,
                                 'data-testid': 'epsilon',
                                 oninput: () => { epsilonText.textContent = formatPercent(Number(epsilon.value)); },
                                 onchange: () => this.store.set({ epsilon: Number(epsilon.value) }) });
    const epsilonText = h('span', { class: 'num' }, formatPercent(state.epsilon));
    this.details.replaceChildren(
      h('h2', { style: 'margin-top:12px' }, `Probe #${id}`),
      this.readings, this.cube, ...shape,
      h('h2', { style: 'margin-top:12px' }, 'Light paths'),
      h('div', { class: 'row' }, h('label', { title: 'paths under this share of the flux are dropped' }, 'ε'),
        epsilon, epsilonText,
        segmented([['interaction', 'by event'], ['object', 'by object']], state.clusterBy,
                  (by) => this.store.set({ clusterBy: by as 'interaction' | 'object' }))),
      this.pathsNote, this.paths);
    this.paths.replaceChildren();
    this.renderReadings();
  }
}
