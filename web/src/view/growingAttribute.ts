// Owns one vertex attribute of a geometry refilled often (particle trails and heads): its typed
// array and BufferAttribute are kept from one fill to the next and replaced, at twice the size,
// only when a fill outgrows them; the geometry draws the vertices of the latest fill only.
import * as THREE from 'three';

export class GrowingAttribute {
  private attribute: THREE.BufferAttribute;

  constructor(private geometry: THREE.BufferGeometry, private name: string, private itemSize: number,
              capacity = 64) {
    this.attribute = this.allocate(capacity);
    geometry.setDrawRange(0, 0);
  }

  // The array to write `count` vertices into (its first count × itemSize values).
  reserve(count: number): Float32Array {
    let capacity = this.attribute.count;
    if (count > capacity) {
      while (capacity < count) capacity *= 2;
      this.geometry.dispose();  // frees the GPU buffers of the outgrown arrays; the next draw uploads anew
      this.attribute = this.allocate(capacity);
    }
    return this.attribute.array as Float32Array;
  }

  // Uploads the first `count` vertices written and draws just those (what an earlier fill not
  // yet drawn left past them is drawn no more, so it need not be uploaded).
  commit(count: number): void {
    if (count) {
      this.attribute.clearUpdateRanges();
      this.attribute.addUpdateRange(0, count * this.itemSize);
      this.attribute.needsUpdate = true;
    }
    this.geometry.setDrawRange(0, count);
  }

  private allocate(capacity: number): THREE.BufferAttribute {
    const attribute = new THREE.BufferAttribute(new Float32Array(capacity * this.itemSize), this.itemSize)
      .setUsage(THREE.DynamicDrawUsage);
    this.geometry.setAttribute(this.name, attribute);
    return attribute;
  }
}
