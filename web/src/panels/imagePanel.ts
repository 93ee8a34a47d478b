// Owns the image panel: exposure, false colour (quantity, colour map, range auto or min/max,
// log scale, bands), the legend with its unit drawn from the frame, and the selection the
// session's image shows (a session setting, shared by every viewer).
import { formatNumber } from '../format';
import type { Legend } from '../falseColourValue';
import type { ColourMapName, FalseColourState, QuantityName, SelectionState } from '../state/uiState';
import type { Store } from '../state/store';
import { h, panel, select } from './dom';
import { LegendBar } from './legendBar';
import { SelectionEditor, type SelectionContext } from './selectionEditor';

const quantities: Array<[QuantityName, string]> = [
  ['illuminance', 'illuminance (lx)'], ['luminance', 'luminance (cd/m²)'],
  ['rgb_mean', 'RGB mean (cd/m²)']];
const maps: ColourMapName[] = ['viridis', 'turbo', 'rainbow', 'heated_body', 'locs', 'hue'];

export class ImagePanel {
  readonly element: HTMLElement;
  private legend = new LegendBar('legend');
  private controls = h('div');

  constructor(private store: Store, selection: SelectionContext, imageSelection: SelectionState,
              onImageSelection: (s: SelectionState) => void) {
    const editor = new SelectionEditor(selection, imageSelection, onImageSelection, 'image-selection');
    this.element = panel('Image', this.controls, this.legend.element,
                         h('div', { class: 'row' }, h('label', {}, 'image shows')), editor.element);
    this.render();
    store.subscribe((s, p) => {
      if (s.falseColour !== p.falseColour || s.exposure !== p.exposure) this.render();
    });
  }

  private setFalseColour(patch: Partial<FalseColourState>): void {
    this.store.set({ falseColour: { ...this.store.get().falseColour, ...patch } });
  }

  private render(): void {
    const { falseColour: f, exposure } = this.store.get();
    const number = (value: number, onChange: (v: number) => void, attrs = {}) =>
      h('input', { type: 'number', step: 'any', value: String(value), ...attrs,
                   onchange: (e: Event) => {
                     const v = Number((e.target as HTMLInputElement).value);
                     if (Number.isFinite(v)) onChange(v);
                   } });
    const unit = f.quantity === 'illuminance' ? 'lx' : 'cd/m²';
    const auto = f.min === 0 && f.max === 0;
    const rows: HTMLElement[] = [
      h('div', { class: 'row' }, h('label', {}, 'exposure'),
        h('label', {}, h('input', { type: 'checkbox', checked: exposure === null,
                                    onchange: (e: Event) => this.store.set({
                                      exposure: (e.target as HTMLInputElement).checked ? null : 0 }) }),
          ' auto'),
        exposure === null ? null : number(exposure, (v) => this.store.set({ exposure: v }), { step: 0.5 }),
        exposure === null ? null : h('span', { class: 'muted' }, 'EV (0: 1 cd/m² is white)')),
      h('div', { class: 'row' }, h('label', {}, 'false colour'),
        h('input', { type: 'checkbox', checked: f.on, 'data-testid': 'false-colour',
                     onchange: (e: Event) => this.setFalseColour({ on: (e.target as HTMLInputElement).checked }) }),
        select(quantities, f.quantity, (q) => this.setFalseColour({ quantity: q as QuantityName }),
               { 'data-testid': 'quantity', disabled: !f.on })),
    ];
    if (f.on) {
      rows.push(
        h('div', { class: 'row' }, h('label', {}, 'map'),
          select(maps.map((m): [string, string] => [m, m.replace('_', ' ')]), f.map,
                 (m) => this.setFalseColour({ map: m as ColourMapName })),
          h('label', {}, h('input', { type: 'checkbox', checked: f.log,
                                      onchange: (e: Event) => this.setFalseColour({ log: (e.target as HTMLInputElement).checked }) }),
            ' log')),
        h('div', { class: 'row' }, h('label', {}, 'bands'),
          number(f.bands, (v) => this.setFalseColour({ bands: Math.max(0, Math.round(v)) }),
                 { min: 0, max: 32, step: 1, style: 'width:4em' }),
          h('span', { class: 'muted' }, '0 = continuous')),
        h('div', { class: 'row' }, h('label', {}, 'range'),
          h('label', {}, h('input', { type: 'checkbox', checked: auto,
                                      onchange: (e: Event) => this.setFalseColour((e.target as HTMLInputElement).checked
                                        ? { min: 0, max: 0 } : this.autoRange()) }),
            ' auto'),
          auto ? null : number(f.min, (min) => this.setFalseColour({ min }), { 'data-testid': 'range-min' }),
          auto ? null : h('span', {}, '–'),
          auto ? null : number(f.max, (max) => this.setFalseColour({ max }), { 'data-testid': 'range-max' }),
          h('span', { class: 'muted' }, unit)));
    }
    this.controls.replaceChildren(...rows);
  }

  private lastLegend: Legend | null = null;

  // Switching the range from auto to manual starts from the range the image shows now.
  private autoRange(): Partial<FalseColourState> {
    const l = this.lastLegend;
    return l ? { min: Number(formatNumber(l.min)), max: Number(formatNumber(l.max)) } : { min: 0, max: 1 };
  }

  // The legend of the frame on screen (null: a beauty frame, no legend).
  showLegend(legend: Legend | null, ticks: number[]): void {
    this.lastLegend = legend;
    this.legend.show(legend, ticks, legend?.log ? 'log scale' : '');
  }
}
