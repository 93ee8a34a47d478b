// Owns the volume boxes drawn over the image: each box's outline and its voxel grid as a 3D
// texture, ray-marched front to back in a shader (colour = the page's viridis legend of the
// voxel's log luminance, opacity growing with it), blended over the SPPM image and stopped
// at the scene's surfaces (the viewer's scene depth); and the gizmo that moves and resizes the
// selected box along the world axes.
import * as THREE from 'three';
import { viridisTable } from '../colourMap';
import type { Vec3Tuple, VolumeDef } from '../state/uiState';
import { ToolOverlay } from './toolOverlay';

const unitBox = new THREE.BoxGeometry(1, 1, 1);
const unitEdges = new THREE.EdgesGeometry(unitBox);

function paletteTexture(): THREE.DataTexture {
  const rgb = viridisTable();
  const rgba = new Uint8Array(256 * 4);
  for (let i = 0; i < 256; ++i) rgba.set([rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], 255], 4 * i);
  const t = new THREE.DataTexture(rgba, 256, 1, THREE.RGBAFormat);
  t.minFilter = t.magFilter = THREE.LinearFilter;
  t.needsUpdate = true;
  return t;
}

const vertexShader = /* glsl */`
out vec3 vOrigin;
out vec3 vDirection;
void main() {
  vOrigin = (inverse(modelMatrix) * vec4(cameraPosition, 1.0)).xyz;
  vDirection = position - vOrigin;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

// In the unit box [-0.5, 0.5]^3: march from where the view ray enters (or the camera) to where
// it leaves or meets a surface of the scene, in steps of 1/steps; `grid` holds 0 (no light) or
// the legend position in (0, 1].
const fragmentShader = /* glsl */`
precision highp float;
precision highp sampler3D;
uniform sampler3D grid;
uniform sampler2D palette;
uniform sampler2D sceneDepth;
uniform vec2 bufferSize;
uniform mat4 inverseViewProjection;
uniform mat4 inverseModel;
uniform float steps;
uniform float opacity;
in vec3 vOrigin;
in vec3 vDirection;
out vec4 colour;
void main() {
  vec3 dir = normalize(vDirection);
  vec3 inv = 1.0 / dir;
  vec3 t0 = (vec3(-0.5) - vOrigin) * inv, t1 = (vec3(0.5) - vOrigin) * inv;
  vec3 lo = min(t0, t1), hi = max(t0, t1);
  float enter = max(max(max(lo.x, lo.y), lo.z), 0.0), leave = min(min(hi.x, hi.y), hi.z);
  vec2 uv = gl_FragCoord.xy / bufferSize;
  float depth = texture(sceneDepth, uv).r;
  if (depth < 1.0) {  // the surface seen here, in box coordinates
    vec4 world = inverseViewProjection * vec4(vec3(uv, depth) * 2.0 - 1.0, 1.0);
    vec3 surface = (inverseModel * vec4(world.xyz / world.w, 1.0)).xyz;
    leave = min(leave, dot(surface - vOrigin, dir));
  }
  if (enter >= leave) discard;
  float dt = 1.0 / steps;
  vec4 sum = vec4(0.0);
  float t = enter + 0.5 * dt;
  for (int i = 0; i < 1024; ++i) {
    if (t > leave || sum.a > 0.98) break;
    float v = texture(grid, vOrigin + t * dir + 0.5).r;
    if (v > 0.0) {
      float a = 1.0 - exp(-opacity * v * v * v * dt);
      sum += (1.0 - sum.a) * a * vec4(texture(palette, vec2(v, 0.5)).rgb, 1.0);
    }
    t += dt;
  }
  colour = sum;
}`;

interface VolumeObjects {
  def: VolumeDef;
  handle: THREE.Group;  // at the centre, scaled by the edge lengths; what the gizmo moves
  march: THREE.Mesh<THREE.BoxGeometry, THREE.ShaderMaterial>;
  texture: THREE.Data3DTexture | null;
}

export class VolumeOverlay extends ToolOverlay<VolumeDef, VolumeObjects> {
  protected readonly drawnKey = 'drawnVolumes';
  private palette = paletteTexture();

  // A grid of n^3 legend positions (logBytes), x fastest.
  setGrid(id: number, bytes: Uint8Array, n: number): void {
    const o = this.items.get(id);
    if (!o) return;
    if (!o.texture || o.texture.image.width !== n) {
      o.texture?.dispose();
      o.texture = new THREE.Data3DTexture(bytes, n, n, n);
      o.texture.format = THREE.RedFormat;
      o.texture.type = THREE.UnsignedByteType;
      o.texture.minFilter = o.texture.magFilter = THREE.LinearFilter;
      o.texture.unpackAlignment = 1;
      o.march.material.uniforms.grid.value = o.texture;
      o.march.material.uniforms.steps.value = Math.min(1024, Math.max(64, n));  // a step per voxel
    } else {
      o.texture.image.data = bytes;
    }
    o.texture.needsUpdate = true;
    o.march.visible = true;
    this.viewer.redraw();
  }

  protected create(_id: number, def: VolumeDef): VolumeObjects {
    const handle = new THREE.Group();
    const march = new THREE.Mesh(unitBox, new THREE.ShaderMaterial({
      glslVersion: THREE.GLSL3, vertexShader, fragmentShader, side: THREE.BackSide,
      transparent: true, premultipliedAlpha: true, depthTest: false, depthWrite: false,
      uniforms: { grid: { value: null }, palette: { value: this.palette },
                  sceneDepth: { value: this.viewer.sceneDepth(true) },
                  bufferSize: { value: this.viewer.bufferSize },
                  inverseViewProjection: { value: new THREE.Matrix4() },
                  inverseModel: { value: new THREE.Matrix4() },
                  steps: { value: 64 }, opacity: { value: 12 } },
    }));
    march.onBeforeRender = (_renderer, _scene, camera) => {
      const u = march.material.uniforms;
      u.inverseViewProjection.value.multiplyMatrices(camera.matrixWorld, camera.projectionMatrixInverse);
      u.inverseModel.value.copy(march.matrixWorld).invert();
    };
    march.visible = false;  // until the first grid
    const outline = new THREE.LineSegments(unitEdges, new THREE.LineBasicMaterial({
      color: 0x9fd4ff, transparent: true, opacity: 0.7 }));
    handle.add(march, outline);
    this.viewer.scene.add(handle);
    return { def, handle, march, texture: null };
  }

  protected place(o: VolumeObjects): void {
    o.handle.position.set(...o.def.centre);
    o.handle.scale.set(...o.def.halfExtent.map((h) => 2 * h) as Vec3Tuple);
  }

  protected dispose(o: VolumeObjects): void {
    this.viewer.sceneDepth(false);
    o.texture?.dispose();
    o.march.material.dispose();
    this.viewer.scene.remove(o.handle);
  }

  protected edited(o: VolumeObjects): VolumeDef {
    const h = o.handle, least = 1e-3;
    const halfExtent: Vec3Tuple = [Math.max(least, Math.abs(h.scale.x) / 2),
                                   Math.max(least, Math.abs(h.scale.y) / 2),
                                   Math.max(least, Math.abs(h.scale.z) / 2)];
    return { ...o.def, centre: [h.position.x, h.position.y, h.position.z], halfExtent };
  }
}
