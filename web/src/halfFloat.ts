// Owns reading HALF frames (FrameEncoding.HALF: linear RGB binary16, little-endian, row 0 at the
// top, W/(m^2 sr)) and the photometric value of one of their pixels as the server's false
// colour computes it: luminance (Rec. 709 weights) or the mean of R, G and B, x 683 lm/W.
import type { QuantityName } from './state/uiState';

const LUMENS_PER_WATT = 683;

export function halfToFloat(h: number): number {
  const sign = h & 0x8000 ? -1 : 1, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  if (exponent === 0) return sign * mantissa * 2 ** -24;
  if (exponent === 31) return mantissa ? NaN : sign * Infinity;
  return sign * (1 + mantissa / 1024) * 2 ** (exponent - 15);
}

export function decodeHalf(bytes: Uint8Array): Float32Array {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = new Float32Array(bytes.byteLength >> 1);
  for (let i = 0; i < out.length; ++i) out[i] = halfToFloat(view.getUint16(2 * i, true));
  return out;
}

export interface HalfImage { width: number; height: number; rgb: Float32Array }

// The quantity at (u, v) in [0, 1)^2 from the top left, cd/m^2; null outside or for
// illuminance (which is not in the image's radiance).
export function photometricValue(image: HalfImage, u: number, v: number,
                                 quantity: QuantityName): number | null {
  if (quantity === 'illuminance' || u < 0 || v < 0 || u >= 1 || v >= 1) return null;
  const i = 3 * (Math.floor(v * image.height) * image.width + Math.floor(u * image.width));
  const r = image.rgb[i], g = image.rgb[i + 1], b = image.rgb[i + 2];
  const radiance = quantity === 'luminance' ? 0.2126 * r + 0.7152 * g + 0.0722 * b : (r + g + b) / 3;
  return radiance * LUMENS_PER_WATT;
}
