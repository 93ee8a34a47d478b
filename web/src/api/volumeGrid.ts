// Owns reading a VolumeUpdate's voxel grid: the Watch stream's LOG8_ZLIB bytes (zlib, then one
// log-coded byte per channel) or ExportVolume's float32, as linear RGB radiance per voxel, and
// the grid's totals: the flux scattered per pass (what the CLI prints as "deposited"), the peak
// voxel and how many voxels any light reached.
import { VolumeEncoding, type VolumeUpdate } from '../gen/lightscope/v1/events_pb';

// The LOG8 code spans 2^-16 .. 1 of max_radiance (events.proto).
export const LOG8_STOPS = 16;

export const luminanceOf = (r: number, g: number, b: number) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

async function inflate(bytes: Uint8Array, expected: number): Promise<Uint8Array> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream()
    .pipeThrough(new DecompressionStream('deflate'));  // 'deflate' is the zlib format
  const out = new Uint8Array(await new Response(stream).arrayBuffer());
  if (out.length !== expected) {
    throw new Error(`volume payload inflates to ${out.length} bytes, not ${expected} (3 per voxel)`);
  }
  return out;
}

export function decodeLog8(codes: Uint8Array, maxRadiance: number): Float32Array {
  const table = new Float32Array(256); // code 0 is 0
  for (let c = 1; c < 256; ++c) table[c] = maxRadiance * 2 ** ((c / 255 - 1) * LOG8_STOPS);
  const out = new Float32Array(codes.length);
  for (let i = 0; i < codes.length; ++i) out[i] = table[codes[i]];
  return out;
}

// RGB radiance per voxel, W/(m^2 sr m), x fastest, then y, then z.
export async function voxelRadiance(u: VolumeUpdate): Promise<Float32Array> {
  const values = 3 * u.resolution ** 3;
  if (u.encoding === VolumeEncoding.LOG8_ZLIB) {
    return decodeLog8(await inflate(u.radiance, values), u.maxRadiance);
  }
  if (u.encoding === VolumeEncoding.FLOAT32) {
    if (u.radiance.length !== 4 * values) throw new Error(`float32 volume of ${u.radiance.length} bytes, not ${4 * values}`);
    const copy = u.radiance.slice();  // aligned
    return new Float32Array(copy.buffer, 0, values);
  }
  throw new Error(`unknown volume encoding ${u.encoding}`);
}

export interface VolumeTotals {
  scatteredPerPass: [number, number, number];  // W per pass, RGB: radiance x 4 pi x voxel volume
  scatteredLuminance: number;                   // the same, Rec. 709 luminance weights (W)
  peakLuminance: number;                        // W/(m^2 sr m), the brightest voxel
  litVoxels: number;
  voxels: number;
}

// Box edge lengths (m) from the update's half extents.
export function voxelVolume(u: Pick<VolumeUpdate, 'resolution' | 'halfExtent'>): number {
  const h = u.halfExtent, n = u.resolution;
  return ((2 * (h?.x ?? 0)) / n) * ((2 * (h?.y ?? 0)) / n) * ((2 * (h?.z ?? 0)) / n);
}

export function volumeTotals(u: Pick<VolumeUpdate, 'resolution' | 'halfExtent'>,
                             radiance: Float32Array): VolumeTotals {
  const sum = [0, 0, 0];
  let peak = 0, lit = 0;
  for (let i = 0; i < radiance.length; i += 3) {
    const r = radiance[i], g = radiance[i + 1], b = radiance[i + 2];
    sum[0] += r; sum[1] += g; sum[2] += b;
    const y = luminanceOf(r, g, b);
    if (y > peak) peak = y;
    if (r > 0 || g > 0 || b > 0) ++lit;
  }
  const scale = 4 * Math.PI * voxelVolume(u);
  const rgb: [number, number, number] = [sum[0] * scale, sum[1] * scale, sum[2] * scale];
  return { scatteredPerPass: rgb, scatteredLuminance: luminanceOf(...rgb), peakLuminance: peak,
           litVoxels: lit, voxels: radiance.length / 3 };
}

// Each voxel's luminance as a byte for the 3D texture: 0 below max x 2^-stops, else 1..255
// along log2 of the fraction of `max` (the legend's range).
export function logBytes(radiance: Float32Array, max: number, stops: number): Uint8Array {
  const out = new Uint8Array(radiance.length / 3);
  if (!(max > 0)) return out;
  for (let v = 0; v < out.length; ++v) {
    const y = luminanceOf(radiance[3 * v], radiance[3 * v + 1], radiance[3 * v + 2]);
    const t = 1 + Math.log2(y / max) / stops;
    out[v] = t > 0 ? Math.max(1, Math.min(255, Math.round(255 * t))) : 0;
  }
  return out;
}
