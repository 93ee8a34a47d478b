// Owns showing a probe's cube map: the six faces of ProbeUpdate.radiance (OpenGL order +X -X +Y
// -Y +Z -Z, texel (i, j) at index (face N + j) N + i) laid out as a horizontal cross (-X +Z +X
// -Z in the middle row, +Y above +Z, -Y below), scaled so the brightest 1 % saturates, in sRGB.

// Cell (column, row) of each face in the 4 x 3 cross.
const cells: Array<[number, number]> = [[2, 1], [0, 1], [1, 0], [1, 2], [1, 1], [3, 1]];

const srgb = (v: number) => Math.round(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055));

// RGBA pixels of the cross, 4N x 3N, transparent outside the faces.
export function cubeCross(rgb: Float32Array, n: number): { width: number; height: number; rgba: Uint8ClampedArray } {
  const width = 4 * n, height = 3 * n;
  const rgba = new Uint8ClampedArray(width * height * 4);
  const luminances = [];
  for (let t = 0; t < rgb.length; t += 3) luminances.push(0.2126 * rgb[t] + 0.7152 * rgb[t + 1] + 0.0722 * rgb[t + 2]);
  luminances.sort((a, b) => a - b);
  const white = luminances[Math.floor(0.99 * (luminances.length - 1))] || luminances.at(-1) || 1;
  for (let face = 0; face < 6; ++face) {
    const [cx, cy] = cells[face];
    for (let j = 0; j < n; ++j) {
      for (let i = 0; i < n; ++i) {
        const t = 3 * ((face * n + j) * n + i);
        const p = 4 * ((cy * n + j) * width + cx * n + i);
        for (let c = 0; c < 3; ++c) rgba[p + c] = srgb(Math.min(1, Math.max(0, rgb[t + c] / white)));
        rgba[p + 3] = 255;
      }
    }
  }
  return { width, height, rgba };
}
