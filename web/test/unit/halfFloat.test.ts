// HALF frames: binary16 by hand (normal, subnormal, infinite values) and the photometric value
// of a pixel as the server's false colour computes it.
import { describe, expect, it } from 'vitest';
import { decodeHalf, halfToFloat, photometricValue } from '../../src/halfFloat';

describe('half floats', () => {
  it('decodes binary16', () => {
    expect([0x3c00, 0xc000, 0x7bff, 0x0001, 0x0000, 0x7c00, 0x3555].map(halfToFloat))
      .toEqual([1, -2, 65504, 2 ** -24, 0, Infinity, 0.333251953125]);
    expect(Array.from(decodeHalf(Uint8Array.from([0x00, 0x3c, 0x00, 0xc0])))).toEqual([1, -2]);
  });

  it('gives luminance and RGB mean in cd/m², and nothing for illuminance', () => {
    // 2 x 1 pixels: (1, 1, 1) and (1, 0, 0), W/(m^2 sr).
    const image = { width: 2, height: 1, rgb: Float32Array.from([1, 1, 1, 1, 0, 0]) };
    expect(photometricValue(image, 0.2, 0.5, 'luminance')).toBeCloseTo(683, 3);
    expect(photometricValue(image, 0.7, 0.5, 'luminance')).toBeCloseTo(0.2126 * 683, 3);
    expect(photometricValue(image, 0.7, 0.5, 'rgb_mean')).toBeCloseTo(683 / 3, 3);
    expect(photometricValue(image, 0.7, 0.5, 'illuminance')).toBeNull();
    expect(photometricValue(image, 1, 0.5, 'luminance')).toBeNull();
  });
});
