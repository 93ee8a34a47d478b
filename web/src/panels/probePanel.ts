// Owns the probe panel: placing sphere and disc probes, the session's probes (every viewer's),
// the selected probe's readings (illuminance, irradiance, flux) and cube map, size, gizmo mode,
// side and selection, and its light paths as a list ("30 % Lamp → Mirror (S) → probe") with
// the ε slider and clustering; hovering an entry highlights its arrow.
import type { LightPaths, ProbeUpdate } from '../gen/lightscope/v1/events_pb';
import { selectionLabel } from '../api/convert';
import { cubeCross } from '../cubeMap';
import { IrradianceKind, RadianceEncoding } from '../gen/lightscope/v1/events_pb';
import { decodeHalf } from '../halfFloat';
import { formatPercent, withUnit } from '../format';
import { pathChain, type SceneNames } from '../lightPaths';
import type { Store } from '../state/store';
import { isProbe, type ProbeDef } from '../state/uiState';
import { h, numberRow, segmented } from './dom';
import { SelectionEditor, type SelectionContext } from './selectionEditor';
import { ToolPanel, type ToolPanelActions } from './toolPanel';

export interface ProbeActions extends ToolPanelActions {
  place(kind: 'sphere' | 'disc'): void;
  update(id: number, def: ProbeDef): void;
  highlight(id: number, index: number | null): void;
}

const kinds = ['sphere', 'disc'] as const;

const rgbCss = (r: number, g: number, b: number) =>
  `rgb(${[r, g, b].map((c) => Math.round(255 * Math.min(1, c) ** (1 / 2.2))).join(',')})`;

export class ProbePanel extends ToolPanel<ProbeUpdate> {
  private placeButtons: HTMLButtonElement[];
  private cube = h('canvas', { class: 'cube-map', 'data-testid': 'probe-cube', width: 128, height: 96,
                               title: 'the light arriving at the probe: -X +Z +X -Z, +Y above, -Y below' });
  private paths = h('ul', { class: 'paths', 'data-testid': 'light-paths' });
  private pathsNote = h('div', { class: 'muted' });

  constructor(store: Store, private selection: SelectionContext, private names: SceneNames,
              private actions: ProbeActions) {
    const placeButtons = kinds.map((kind) => h('button', {
      'data-testid': `place-${kind}`, title: `click a surface to place a ${kind} probe`,
      onclick: () => actions.place(kind) }, `+ ${kind} probe`));
    super(store, 'Probe', 'Probes', h('div', { class: 'row' }, ...placeButtons), 'probe-readings', actions);
    this.placeButtons = placeButtons;
    this.renderList();
  }

  // Which button waits for a click on the scene ('' = none).
  setPlacing(kind: string): void {
    this.placeButtons.forEach((b, i) => b.classList.toggle('active', kinds[i] === kind));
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

  protected listItem(id: number) {
    const def = this.store.get().tools[id];
    const lux = this.latest.get(id)?.illuminanceLux;
    return { id, label: isProbe(def) ? `${def.kind}, ${selectionLabel(def.selection)}`
                                     : 'probe (set up elsewhere, not drawn here)',
             reading: lux === undefined ? '' : withUnit(lux, 'lx') };
  }

  protected emptyList(): string { return 'no probes: place one on a surface'; }

  protected renderReadings(): void {
    const u = this.latest.get(this.store.get().selected);
    if (!u) { this.showReadings(null, 'waiting for the first update…'); return; }
    // A sphere gathers from all directions: flux over πr² is scalar irradiance (fluence rate).
    const scalar = u.irradianceKind === IrradianceKind.SCALAR ? 'scalar ' : '';
    this.showReadings([
      [`${scalar}illuminance`, withUnit(u.illuminanceLux, 'lx')],
      [`${scalar}irradiance`, withUnit(((u.irradiance?.r ?? 0) + (u.irradiance?.g ?? 0) + (u.irradiance?.b ?? 0)) / 3, 'W/m²')],
      ['flux', withUnit(((u.totalFlux?.r ?? 0) + (u.totalFlux?.g ?? 0) + (u.totalFlux?.b ?? 0)) / 3, 'W per pass')],
      ['iteration', `${u.iteration}`],
    ], '');
    this.renderCube(u);
  }

  private renderCube(u: ProbeUpdate): void {
    const n = u.resolution;
    if (u.radianceEncoding !== RadianceEncoding.HALF || u.radiance.length !== 6 * n * n * 3 * 2) return;
    const { width, height, rgba } = cubeCross(decodeHalf(u.radiance), n);
    this.cube.width = width;
    this.cube.height = height;
    this.cube.getContext('2d')!.putImageData(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, width, height), 0, 0);
  }

  protected detailRows(id: number): HTMLElement[] {
    const state = this.store.get();
    const def = state.tools[id];
    const edit = (patch: Partial<ProbeDef>) => {
      const current = this.store.get().tools[id];
      if (isProbe(current)) this.actions.update(id, { ...current, ...patch } as ProbeDef);
    };
    const shape = isProbe(def) ? this.shapeRows(def, edit)
      : [h('div', { class: 'muted' },
           'set up elsewhere with a cube-map resolution this page does not edit: listed, not drawn')];
    const epsilon = h('input', { type: 'range', min: 0, max: 0.5, step: 0.01, value: state.epsilon,
                                 'data-testid': 'epsilon',
                                 oninput: () => { epsilonText.textContent = formatPercent(Number(epsilon.value)); },
                                 onchange: () => this.store.set({ epsilon: Number(epsilon.value) }) });
    const epsilonText = h('span', { class: 'num' }, formatPercent(state.epsilon));
    this.paths.replaceChildren();
    return [this.readings, this.cube, ...shape,
      h('h2', { style: 'margin-top:12px' }, 'Light paths'),
      h('div', { class: 'row' }, h('label', { title: 'paths under this share of the flux are dropped' }, 'ε'),
        epsilon, epsilonText,
        segmented([['interaction', 'by event'], ['object', 'by object']], state.clusterBy,
                  (by) => this.store.set({ clusterBy: by as 'interaction' | 'object' }))),
      this.pathsNote, this.paths];
  }

  // The rows that change a probe this page knows: size and gizmo, side (discs), selection.
  private shapeRows(def: ProbeDef, edit: (patch: Partial<ProbeDef>) => void): HTMLElement[] {
    const radius = numberRow('radius', def.radius, 'm', (r) => edit({ radius: r }), { min: 0.001 });
    radius.append(this.gizmoButtons(def.kind === 'disc'));
    return [radius,
      ...(def.kind === 'disc' ? [h('div', { class: 'row' }, h('label', {}, 'counts light'),
        segmented([['front', 'front'], ['back', 'back'], ['both', 'both']], def.side,
                  (side) => edit({ side: side as 'front' | 'back' | 'both' })))] : []),
      new SelectionEditor(this.selection, def.selection, (selection) => edit({ selection }),
                          'probe-selection').element];
  }
}
