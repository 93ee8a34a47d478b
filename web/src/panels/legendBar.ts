// Owns drawing a legend: a colour bar of 256 colours, ticks placed along it (linear or log, as
// the legend says) and the unit, redrawn only when something in it changes.
import { legendPosition, type Legend } from '../falseColourValue';
import { formatNumber } from '../format';
import { h } from './dom';

export class LegendBar {
  private bar = h('canvas', { width: 256, height: 1 });
  private ticks = h('div', { class: 'ticks' });
  private unit: HTMLElement;
  readonly element: HTMLElement;
  private shown = '';

  constructor(testid: string) {
    this.unit = h('div', { class: 'unit', 'data-testid': `${testid}-unit` });
    this.element = h('div', { class: 'legend', 'data-testid': testid, hidden: true },
                     this.bar, this.ticks, this.unit);
  }

  // null hides it; `note` follows the unit (e.g. "log scale").
  show(legend: Legend | null, ticks: number[], note = ''): void {
    this.element.hidden = legend === null;
    if (!legend) return;
    const key = `${legend.min},${legend.max},${legend.log},${ticks},${legend.rgb.slice(0, 9)},${note}`;
    if (key === this.shown) return;
    this.shown = key;
    const context = this.bar.getContext('2d')!;
    const pixels = context.createImageData(256, 1);
    for (let i = 0; i < 256; ++i) {
      pixels.data.set([legend.rgb[3 * i], legend.rgb[3 * i + 1], legend.rgb[3 * i + 2], 255], 4 * i);
    }
    context.putImageData(pixels, 0, 0);
    this.ticks.replaceChildren(...ticks.map((t) =>
      h('span', { style: `left:${(legendPosition(t, legend) * 100).toFixed(2)}%` }, formatNumber(t))));
    this.unit.textContent = `${legend.unit.replace(/\^2/g, '²')}${note ? `, ${note}` : ''}`;
  }
}
