// Particle drawing: smoothed trails pass through the server's points; heads glide between
// states; the distance per step averages over the particles seen twice.
import { describe, expect, it } from 'vitest';
import { headsAt, meanStepDistance, smoothTrail, type Point } from '../../src/particleMotion';

describe('particle motion', () => {
  it('smooths a trail through every given point, ending at the last', () => {
    const points = [0, 0, 0, 1, 0, 0, 2, 1, 0, 3, 1, 1];
    const curve = smoothTrail(points, 3);
    expect(curve.length).toBe(3 * (3 * 3 + 1));
    for (let i = 0; i < 4; ++i) expect(curve.slice(9 * i, 9 * i + 3)).toEqual(points.slice(3 * i, 3 * i + 3));
  });

  it('keeps a straight trail on its line, going one way', () => {
    const curve = smoothTrail([0, 0, 0, 1, 2, 3, 2, 4, 6], 4);
    for (let k = 0; k < curve.length / 3; ++k) {
      expect(curve[3 * k + 1]).toBeCloseTo(2 * curve[3 * k], 9);
      expect(curve[3 * k + 2]).toBeCloseTo(3 * curve[3 * k], 9);
      if (k) expect(curve[3 * k]).toBeGreaterThan(curve[3 * k - 3]);
    }
  });

  it('leaves short trails as they are', () => {
    expect(smoothTrail([1, 2, 3, 4, 5, 6])).toEqual([1, 2, 3, 4, 5, 6]);
  });

  it('averages the distance per step over particles seen in both states', () => {
    const before = [{ id: 1, position: [0, 0, 0] as Point }, { id: 2, position: [1, 1, 1] as Point }];
    const after = [{ id: 1, position: [0.3, 0.4, 0] as Point }, { id: 3, position: [9, 9, 9] as Point }];
    expect(meanStepDistance(before, after, 1)).toBeCloseTo(0.5);
    expect(meanStepDistance(before, after, 5)).toBeCloseTo(0.1);
    expect(meanStepDistance(before, [{ id: 3, position: [0, 0, 0] }], 1)).toBeNull();
    expect(meanStepDistance(before, after, 0)).toBeNull();
  });

  it('glides heads from where they were; new ones appear where they are', () => {
    const previous = new Map<number, Point>([[1, [0, 0, 0]]]);
    const next = [{ id: 1, position: [2, 4, 6] as Point }, { id: 2, position: [1, 1, 1] as Point }];
    expect(headsAt(previous, next, 0.5)).toEqual([[1, 2, 3], [1, 1, 1]]);
    expect(headsAt(previous, next, 7)).toEqual([[2, 4, 6], [1, 1, 1]]);
  });
});
