// Owns the page's own colour map for tools the server does not colour (the volume): viridis as
// 256 sRGB colours (a polynomial fit of matplotlib's table, within 4/255 of it).

const coefficients = [
  [0.2777273272234177, 0.005407344544966578, 0.3340998053353061],
  [0.1050930431085774, 1.404613529898575, 1.384590162594685],
  [-0.3308618287255563, 0.214847559468213, 0.09509516302823659],
  [-4.634230498983486, -5.799100973351585, -19.33244095627987],
  [6.228269936347081, 14.17993336680509, 56.69055260068105],
  [4.776384997670288, -13.74514537774601, -65.35303263337234],
  [-5.435455855934631, 4.645852612178535, 26.3124352495832],
];

// The sRGB colour at t in [0, 1], each channel 0..255.
export function viridis(t: number): [number, number, number] {
  const x = Math.min(1, Math.max(0, t));
  return [0, 1, 2].map((c) => {
    let v = 0;
    for (let k = coefficients.length - 1; k >= 0; --k) v = v * x + coefficients[k][c];
    return Math.round(255 * Math.min(1, Math.max(0, v)));
  }) as [number, number, number];
}

// 256 colours, 768 bytes, as a Frame's legend_rgb.
export function viridisTable(): Uint8Array {
  const out = new Uint8Array(768);
  for (let i = 0; i < 256; ++i) out.set(viridis(i / 255), 3 * i);
  return out;
}
