// Owns the arithmetic of drawing particles: trails smoothed into Catmull-Rom curves through the
// server's positions, heads moved smoothly from one streamed state to the next, and the mean
// distance a particle travels per step (what the emitter panel reads out).

export type Point = [number, number, number];

// Uniform Catmull-Rom through the points (flat xyz, oldest first), `subdivisions` points per
// segment; the curve passes through every given point and ends at the last one.
export function smoothTrail(xyz: ArrayLike<number>, subdivisions = 3): number[] {
  const n = Math.floor(xyz.length / 3);
  if (n < 3 || subdivisions < 2) return Array.from(xyz);
  const p = (i: number, c: number) => xyz[3 * Math.min(n - 1, Math.max(0, i)) + c];
  const out: number[] = [];
  for (let i = 0; i + 1 < n; ++i) {
    for (let s = 0; s < subdivisions; ++s) {
      const t = s / subdivisions, t2 = t * t, t3 = t2 * t;
      for (let c = 0; c < 3; ++c) {
        const p0 = p(i - 1, c), p1 = p(i, c), p2 = p(i + 1, c), p3 = p(i + 2, c);
        out.push(0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                        (3 * p1 - p0 - 3 * p2 + p3) * t3));
      }
    }
  }
  for (let c = 0; c < 3; ++c) out.push(p(n - 1, c));
  return out;
}

export interface ParticleState { id: number; position: Point }

// Mean distance per step (m) of the particles present in both states, `steps` apart; null
// when they share none or no step passed.
export function meanStepDistance(before: ParticleState[], after: ParticleState[],
                                 steps: number): number | null {
  if (!(steps > 0)) return null;
  const old = new Map(before.map((p) => [p.id, p.position]));
  let sum = 0, count = 0;
  for (const p of after) {
    const q = old.get(p.id);
    if (!q) continue;
    sum += Math.hypot(p.position[0] - q[0], p.position[1] - q[1], p.position[2] - q[2]);
    ++count;
  }
  return count ? sum / count / steps : null;
}

// Where each particle's head is drawn a fraction `f` in [0, 1] of the way from its previous
// position (if it had one) to its new one.
export function headsAt(previous: Map<number, Point>, next: ParticleState[], f: number): Point[] {
  const k = Math.min(1, Math.max(0, f));
  return next.map(({ id, position }) => {
    const q = previous.get(id);
    return q ? [q[0] + (position[0] - q[0]) * k, q[1] + (position[1] - q[1]) * k,
                q[2] + (position[2] - q[2]) * k] as Point
             : position;
  });
}
