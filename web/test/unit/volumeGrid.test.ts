// Volume grids: the stream's LOG8_ZLIB bytes (made here as the server makes them) decode to
// the radiance within half a code step; totals follow the closed form of a uniform grid; the
// texture's log bytes span the legend.
import { create } from '@bufbuild/protobuf';
import { describe, expect, it } from 'vitest';
import {
  LOG8_STOPS, logBytes, voxelRadiance, volumeTotals,
} from '../../src/api/volumeGrid';
import { VolumeEncoding, VolumeUpdateSchema } from '../../src/gen/lightscope/v1/events_pb';

// server/event_builder.cpp's encoding: 0 at or below max x 2^-16, else round(255 (1 + log2(l) / 16)).
function log8(values: Float32Array, max: number): Uint8Array {
  return Uint8Array.from(values, (v) => {
    const l = v / max;
    return l > 2 ** -LOG8_STOPS ? Math.min(255, Math.max(0, Math.round(255 * (1 + Math.log2(l) / LOG8_STOPS)))) : 0;
  });
}

async function zlib(bytes: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

async function update(values: Float32Array, n: number, encoding: VolumeEncoding, half = 0.5) {
  const max = values.reduce((m, v) => Math.max(m, v), 0);
  const radiance = encoding === VolumeEncoding.FLOAT32
    ? new Uint8Array(values.buffer.slice(0)) : await zlib(log8(values, max));
  return create(VolumeUpdateSchema, { resolution: n, encoding, radiance, maxRadiance: max,
                                      halfExtent: { x: half, y: half, z: 2 * half } });
}

describe('volume grids', () => {
  const n = 16;  // the decoder does not care about the server's lower limit of 32
  const values = Float32Array.from({ length: 3 * n ** 3 }, (_, i) => (i % 7 === 0 ? 0 : 0.01 + ((i * 7919) % 1000) / 250));

  it('decodes LOG8_ZLIB within half a code step (1/32 stop) of the radiance', async () => {
    const decoded = await voxelRadiance(await update(values, n, VolumeEncoding.LOG8_ZLIB));
    let worst = 1, zerosKept = true;
    for (let i = 0; i < values.length; ++i) {
      if (values[i] === 0) zerosKept &&= decoded[i] === 0;
      else worst = Math.max(worst, decoded[i] / values[i], values[i] / decoded[i]);
    }
    expect(zerosKept).toBe(true);
    expect(worst).toBeGreaterThan(1.001);  // the codes do round
    expect(worst).toBeLessThanOrEqual(2 ** (0.5 * LOG8_STOPS / 255) * (1 + 1e-6));
  });

  it('reads FLOAT32 exactly and refuses a payload of the wrong size', async () => {
    expect(Array.from(await voxelRadiance(await update(values, n, VolumeEncoding.FLOAT32)))).toEqual(Array.from(values));
    const bad = await update(values, n, VolumeEncoding.LOG8_ZLIB);
    bad.resolution = n + 1;
    await expect(voxelRadiance(bad)).rejects.toThrow(/3 per voxel/);
  });

  it('totals a uniform grid as radiance x 4 pi x the box volume', () => {
    const L = [0.5, 1, 2];
    const uniform = Float32Array.from({ length: 3 * n ** 3 }, (_, i) => L[i % 3]);
    const t = volumeTotals({ resolution: n, halfExtent: { x: 0.5, y: 0.5, z: 1 } as never }, uniform);
    const box = 1 * 1 * 2;
    t.scatteredPerPass.forEach((v, c) => expect(v).toBeCloseTo(L[c] * 4 * Math.PI * box, 3));
    expect(t.scatteredLuminance).toBeCloseTo((0.2126 * 0.5 + 0.7152 + 0.0722 * 2) * 4 * Math.PI * box, 3);
    expect(t.peakLuminance).toBeCloseTo(0.2126 * 0.5 + 0.7152 + 0.0722 * 2, 6);
    expect(t.litVoxels).toBe(n ** 3);
  });

  it('agrees between the stream and the export within 1 % on a varied grid', async () => {
    const h = { resolution: n, halfExtent: { x: 0.5, y: 0.5, z: 1 } as never };
    const streamed = volumeTotals(h, await voxelRadiance(await update(values, n, VolumeEncoding.LOG8_ZLIB)));
    const exported = volumeTotals(h, values);
    expect(Math.abs(streamed.scatteredLuminance / exported.scatteredLuminance - 1)).toBeLessThan(0.01);
  });

  it('maps luminance to texture bytes over the legend: the peak 255, stops below it 0', () => {
    const grey = (v: number) => [v, v, v];
    const bytes = logBytes(Float32Array.from([...grey(8), ...grey(8 / 2 ** 5), ...grey(8 / 2 ** 10), ...grey(0)]), 8, 10);
    expect(Array.from(bytes)).toEqual([255, 128, 0, 0]);
  });
});
