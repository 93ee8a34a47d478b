// Owns the three.js side of the viewport: the transparent overlay canvas above the server's
// image, its scene and camera, orbit/pan/zoom controls, HTML labels, resizing, and drawing on
// demand. The scene geometry is drawn depth-only (see sceneModel), so overlays hide behind
// surfaces while the SPPM image shows through; for overlays that march rays through space
// (volumes), the depth of the scene's surfaces alone is also rendered into a texture.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';

// The layer of the scene's own geometry (besides layer 0): what the scene depth texture holds.
export const SCENE_LAYER = 1;

export class Viewer {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  readonly controls: OrbitControls;
  private labels = new CSS2DRenderer();
  private pending = false;
  private resizeListeners: Array<(longSide: number) => void> = [];
  private depthTarget = new THREE.WebGLRenderTarget(1, 1, { depthTexture: new THREE.DepthTexture(1, 1) });
  private depthUsers = 0;
  readonly bufferSize = new THREE.Vector2(1, 1);  // the drawing buffer, device pixels

  constructor(readonly element: HTMLElement, canvas: HTMLCanvasElement, labels: HTMLElement) {
    // preserveDrawingBuffer: the overlay can be read back (the tests compare what it shows).
    this.renderer = new THREE.WebGLRenderer({ canvas, alpha: true, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.labels.domElement.style.position = 'absolute';
    this.labels.domElement.style.inset = '0';
    labels.appendChild(this.labels.domElement);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.redraw());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 2.5));
    new ResizeObserver(() => this.resize()).observe(element);
  }

  // The render's aspect (width / height): the viewport keeps it so the image fits exactly.
  setAspect(aspect: number): void {
    this.element.style.aspectRatio = String(aspect);
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
    this.redraw();
  }

  // Called with the viewport's longer side in device pixels whenever it changes.
  onResize(listener: (longSide: number) => void): void { this.resizeListeners.push(listener); }

  longSide(): number {
    const r = this.element.getBoundingClientRect();
    return Math.round(Math.max(r.width, r.height) * window.devicePixelRatio);
  }

  // The depth of the scene's surfaces (layer SCENE_LAYER) at each drawing-buffer pixel, 1 where
  // there is none; kept up to date from the next redraw while `use` holds.
  sceneDepth(use: boolean): THREE.DepthTexture {
    this.depthUsers += use ? 1 : -1;
    this.redraw();
    return this.depthTarget.depthTexture!;
  }

  redraw(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      if (this.depthUsers > 0) {
        this.camera.layers.set(SCENE_LAYER);
        this.renderer.setRenderTarget(this.depthTarget);
        this.renderer.clear();
        this.renderer.render(this.scene, this.camera);
        this.renderer.setRenderTarget(null);
        this.camera.layers.set(0);
      }
      this.renderer.render(this.scene, this.camera);
      this.labels.render(this.scene, this.camera);
    });
  }

  // Normalised device coordinates of a pointer event over the viewport.
  ndc(event: { clientX: number; clientY: number }): THREE.Vector2 {
    const r = this.element.getBoundingClientRect();
    return new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1,
                             -((event.clientY - r.top) / r.height) * 2 + 1);
  }

  private resize(): void {
    const r = this.element.getBoundingClientRect();
    if (r.width < 1 || r.height < 1) return;
    this.renderer.setSize(r.width, r.height, false);
    this.renderer.getDrawingBufferSize(this.bufferSize);
    this.depthTarget.setSize(this.bufferSize.x, this.bufferSize.y);
    this.labels.setSize(r.width, r.height);
    this.redraw();
    const side = this.longSide();
    for (const listener of this.resizeListeners) listener(side);
  }
}
