// Number formatting, legend placement and reading values back from false-colour pixels.
import { describe, expect, it } from 'vitest';
import { formatDuration, formatNumber, formatPercent, logTicks, withPrefix, withUnit } from '../../src/format';
import { legendPosition, legendValue, valueOfColour, type Legend } from '../../src/falseColourValue';
import { viridis, viridisTable } from '../../src/colourMap';

describe('format', () => {
  it('writes 3 significant digits with units', () => {
    expect(formatNumber(24.512)).toBe('24.5');
    expect(formatNumber(0.035551)).toBe('0.0356');
    expect(formatNumber(1200)).toBe('1200');
    expect(formatNumber(2.5e6)).toBe('2.5e6');
    expect(withUnit(24.51, 'lx')).toBe('24.5 lx');
    expect(withPrefix(1.66e6, 'photons/s')).toBe('1.66 M photons/s');
    expect(withPrefix(281000, 'photons/s')).toBe('281 k photons/s');
    expect(withPrefix(12, 'photons/s')).toBe('12 photons/s');
  });
  it('writes shares as percentages', () => {
    expect(formatPercent(0.58)).toBe('58 %');
    expect(formatPercent(1)).toBe('100 %');
    expect(formatPercent(0.045)).toBe('4.5 %');
  });
  it('writes durations', () => {
    expect(formatDuration(12.34)).toBe('12.3 s');
    expect(formatDuration(245)).toBe('4 min 05 s');
  });
});

function ramp(min: number, max: number, log: boolean): Legend {
  const rgb = new Uint8Array(768);
  for (let i = 0; i < 256; ++i) rgb.set([i, 255 - i, (i * 7) % 256], 3 * i);
  return { rgb, min, max, log, unit: 'lx' };
}

describe('legend', () => {
  it('places values linearly or logarithmically', () => {
    expect(legendPosition(50, ramp(0, 100, false))).toBeCloseTo(0.5);
    expect(legendPosition(10, ramp(1, 100, true))).toBeCloseTo(0.5);
    expect(legendPosition(1000, ramp(1, 100, true))).toBe(1);
    expect(legendValue(0.5, ramp(1, 100, true))).toBeCloseTo(10);
  });
  it('reads a value back from a legend colour', () => {
    const legend = ramp(0, 255, false);
    expect(valueOfColour(100, 155, 700 % 256, legend)).toEqual({ value: 100, clamp: null });
    expect(valueOfColour(0, 255, 0, legend)?.clamp).toBe('below');
    expect(valueOfColour(255, 0, (255 * 7) % 256, legend)?.clamp).toBe('above');
  });
});

describe('log ticks', () => {
  it('puts 1, 2 and 5 times powers of ten inside the range, thinned to decades', () => {
    expect(logTicks(0.3, 30)).toEqual([0.5, 1, 2, 5, 10, 20]);
    expect(logTicks(1e-4, 10)).toEqual([1e-4, 1e-3, 0.01, 0.1, 1, 10]);
    expect(logTicks(1, 1)).toEqual([]);
  });
});

describe('the page\'s viridis', () => {
  it('runs from matplotlib\'s first colour to its last, through its middle', () => {
    const near = (a: number[], b: number[]) => a.every((v, i) => Math.abs(v - b[i]) <= 4);
    expect(near(viridis(0), [0x44, 0x01, 0x54])).toBe(true);
    expect(near(viridis(0.5), [0x21, 0x91, 0x8c])).toBe(true);
    expect(near(viridis(1), [0xfd, 0xe7, 0x25])).toBe(true);
    expect(viridisTable().length).toBe(768);
  });
});
