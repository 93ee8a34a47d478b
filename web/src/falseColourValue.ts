// Owns reading a value back from a false-colour pixel: the nearest of the frame's 256 legend
// colours, placed on the legend's range (linear or logarithmic) as the server mapped it.

export interface Legend {
  rgb: Uint8Array;  // 256 sRGB colours, range_min to range_max
  min: number;
  max: number;
  log: boolean;
  unit: string;
}

// Where a value sits along the legend, in [0, 1].
export function legendPosition(value: number, legend: Legend): number {
  const { min, max, log } = legend;
  const t = log && min > 0 ? Math.log(value / min) / Math.log(max / min) : (value - min) / (max - min);
  return Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0));
}

export function legendValue(t: number, legend: Legend): number {
  const { min, max, log } = legend;
  return log && min > 0 ? min * Math.pow(max / min, t) : min + t * (max - min);
}

// The value of an sRGB pixel: `below`/`above` when it is the first or last legend colour
// (the value may lie outside the range); null when no legend colour is near (not a
// false-colour pixel, e.g. the image is black outside the scene).
export function valueOfColour(r: number, g: number, b: number, legend: Legend):
    { value: number; clamp: 'below' | 'above' | null } | null {
  let best = 0, bestDistance = Infinity;
  for (let i = 0; i < 256; ++i) {
    const dr = legend.rgb[3 * i] - r, dg = legend.rgb[3 * i + 1] - g, db = legend.rgb[3 * i + 2] - b;
    const distance = dr * dr + dg * dg + db * db;
    if (distance < bestDistance) { bestDistance = distance; best = i; }
  }
  if (bestDistance > 3 * 24 * 24) return null;
  return { value: legendValue(best / 255, legend),
           clamp: best === 0 ? 'below' : best === 255 ? 'above' : null };
}
