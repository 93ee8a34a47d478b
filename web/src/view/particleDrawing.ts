// Owns how one emitter's particles are drawn: their trails as smooth line segments fading with
// age, each trail's last segment (the tip) to its moving head, and the heads as points, all in
// vertex buffers kept from one update to the next (see GrowingAttribute).
import * as THREE from 'three';
import { smoothTrail, type Point } from '../particleMotion';
import { GrowingAttribute } from './growingAttribute';

export const trailColour = new THREE.Color(0xffc14d);

export class ParticleDrawing {
  readonly trails = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({
    vertexColors: true, transparent: true, depthWrite: false }));
  readonly tips = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({
    color: trailColour, transparent: true, opacity: 0.9, depthWrite: false }));
  readonly heads = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({
    color: 0xfff1c4, size: 4, sizeAttenuation: false }));
  readonly objects: THREE.Object3D[] = [this.trails, this.tips, this.heads];
  private trailPositions = new GrowingAttribute(this.trails.geometry, 'position', 3);
  private trailColours = new GrowingAttribute(this.trails.geometry, 'color', 4);
  private tipPositions = new GrowingAttribute(this.tips.geometry, 'position', 3);
  private headPositions = new GrowingAttribute(this.heads.geometry, 'position', 3);
  private tails: Point[] = [];  // per particle: where its tip segment starts

  constructor() {
    for (const o of this.objects) o.frustumCulled = false;
  }

  // A new state's trails, per particle flat xyz oldest first, ending at its head `positions[i]`:
  // all but that last point, smoothed, fading from the oldest; the tips start where they end.
  setTrails(trails: number[][], positions: Point[]): void {
    const bodies = trails.map((trail) => {
      const points = Math.floor(trail.length / 3);
      return points >= 2 ? smoothTrail(trail.slice(0, 3 * (points - 1))) : [];
    });
    const vertices = bodies.reduce((n, body) => n + 2 * Math.max(0, body.length / 3 - 1), 0);
    const xyz = this.trailPositions.reserve(vertices), rgba = this.trailColours.reserve(vertices);
    let v = 0;
    this.tails = bodies.map((body, i) => {
      const m = body.length / 3;
      for (let k = 0; k + 1 < m; ++k) {
        for (let end = k; end <= k + 1; ++end, ++v) {
          for (let c = 0; c < 3; ++c) xyz[3 * v + c] = body[3 * end + c];
          rgba[4 * v] = trailColour.r;
          rgba[4 * v + 1] = trailColour.g;
          rgba[4 * v + 2] = trailColour.b;
          rgba[4 * v + 3] = 0.1 + 0.8 * (end / m);
        }
      }
      return m ? body.slice(3 * m - 3) as Point : positions[i];
    });
    this.trailPositions.commit(vertices);
    this.trailColours.commit(vertices);
  }

  // The heads drawn at `heads`, one per particle of the latest trails, with their tips.
  setHeads(heads: Point[]): void {
    const points = this.headPositions.reserve(heads.length), tips = this.tipPositions.reserve(2 * heads.length);
    heads.forEach((head, i) => {
      points.set(head, 3 * i);
      tips.set(this.tails[i], 6 * i);
      tips.set(head, 6 * i + 3);
    });
    this.headPositions.commit(heads.length);
    this.tipPositions.commit(2 * heads.length);
  }
}
