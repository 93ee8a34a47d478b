// The cube-map cross: each face lands in its cell, scaled so the brightest 1 % is white.
import { describe, expect, it } from 'vitest';
import { cubeCross } from '../../src/cubeMap';

describe('cube map cross', () => {
  it('places the six faces as -X +Z +X -Z with +Y above and -Y below +Z', () => {
    const n = 2;
    // Face f has grey level (f + 1) / 6, linear; +Z (4) and -Z (5) brightest.
    const rgb = Float32Array.from({ length: 6 * n * n * 3 }, (_, k) => (Math.floor(k / (3 * n * n)) + 1) / 6);
    const { width, height, rgba } = cubeCross(rgb, n);
    expect([width, height]).toEqual([8, 6]);
    const at = (col: number, row: number) => rgba[4 * ((row * n) * width + col * n)];
    expect(at(2, 1)).toBe(Math.round(255 * (1.055 * (1 / 6) ** (1 / 2.4) - 0.055)));  // +X, 1/6 of white
    expect(at(1, 1)).toBe(Math.round(255 * (1.055 * (5 / 6) ** (1 / 2.4) - 0.055)));  // +Z
    expect(at(3, 1)).toBe(255);                                                       // -Z
    expect(at(1, 0)).toBe(Math.round(255 * (1.055 * (3 / 6) ** (1 / 2.4) - 0.055)));  // +Y
    expect(at(1, 2)).toBe(Math.round(255 * (1.055 * (4 / 6) ** (1 / 2.4) - 0.055)));  // -Y
    expect(at(0, 0)).toBe(0);
    expect(rgba[3]).toBe(0);  // outside the cross: transparent
  });
});
