// Particle buffers: trails, tips and heads are drawn from the same arrays and attributes update
// after update (new ones only when the particles outgrow them), and what is drawn is the
// particles' smoothed trails, fading with age, the tips from their ends to the heads.
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { smoothTrail, type Point } from '../../src/particleMotion';
import { ParticleDrawing } from '../../src/view/particleDrawing';

// The drawn part of an attribute, as plain numbers.
function drawn(object: THREE.LineSegments | THREE.Points, name = 'position'): number[] {
  const { geometry } = object;
  const a = geometry.getAttribute(name);
  return Array.from(a.array.subarray(geometry.drawRange.start * a.itemSize,
                                     (geometry.drawRange.start + geometry.drawRange.count) * a.itemSize));
}

const attributes = (d: ParticleDrawing) => [d.trails, d.tips, d.heads].flatMap((o) =>
  Object.values(o.geometry.attributes).flatMap((a) => [a, a.array]));

// A straight trail of `points` positions along x from `x0`, the last one the head.
const trail = (x0: number, points: number) => Array.from({ length: points }, (_, i) => [x0 + i, 1, 2]).flat();
const head = (t: number[]) => t.slice(-3) as Point;

describe('particle drawing', () => {
  it('draws the smoothed trails but their heads, fading from the oldest, and the tips to the heads', () => {
    const d = new ParticleDrawing();
    const trails = [trail(0, 5), trail(10, 2), trail(20, 1)];
    d.setTrails(trails, trails.map(head));
    const body = smoothTrail(trails[0].slice(0, 12));
    const m = body.length / 3;
    const segments = Array.from({ length: m - 1 }, (_, k) => body.slice(3 * k, 3 * k + 6)).flat();
    expect(drawn(d.trails)).toEqual(segments.map(Math.fround));
    const alpha = drawn(d.trails, 'color').filter((_, i) => i % 4 === 3);
    expect(alpha).toEqual(Array.from({ length: m - 1 }, (_, k) => [k / m, (k + 1) / m]).flat()
      .map((a) => Math.fround(0.1 + 0.8 * a)));

    const heads: Point[] = [[5, 1, 2], [11.5, 1, 2], [20, 1, 2]];
    d.setHeads(heads);
    expect(drawn(d.heads)).toEqual(heads.flat());
    // From the end of each trail drawn: the smoothed body's, the one point left, or the head's state.
    expect(drawn(d.tips)).toEqual([[3, 1, 2], heads[0], [10, 1, 2], heads[1], [20, 1, 2], heads[2]].flat());
  });

  it('refills the same arrays while the particles fit, and grows them when they do not', () => {
    const d = new ParticleDrawing();
    const many = Array.from({ length: 8 }, (_, i) => trail(10 * i, 4));
    d.setTrails(many, many.map(head));
    d.setHeads(many.map(head));
    const kept = attributes(d);

    const few = many.slice(0, 3).map((t) => t.map((v) => v + 0.5));
    d.setTrails(few, few.map(head));
    d.setHeads(few.map(head));
    attributes(d).forEach((a, i) => expect(a).toBe(kept[i]));
    expect(drawn(d.heads)).toEqual(few.map(head).flat());
    expect(drawn(d.tips)).toEqual(few.flatMap((t) => [...t.slice(-6, -3), ...head(t)]));
    expect(drawn(d.trails).length).toBe(3 * 3 * 2 * (smoothTrail(few[0].slice(0, 9)).length / 3 - 1));

    const lots = Array.from({ length: 100 }, (_, i) => trail(i, 4));
    d.setTrails(lots, lots.map(head));
    d.setHeads(lots.map(head));
    const grown = attributes(d);
    grown.forEach((a, i) => expect(a).not.toBe(kept[i]));
    expect(drawn(d.heads)).toEqual(lots.map(head).flat());
    expect(drawn(d.tips).slice(-6)).toEqual([101, 1, 2, 102, 1, 2]);
  });
});
