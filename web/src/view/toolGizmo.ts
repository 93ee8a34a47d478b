// Owns the gizmo every tool overlay uses to move, resize or turn its selected tool: a three.js
// TransformControls that pauses the orbit controls while dragged and reports the release.
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { Viewer } from './viewer';

export type GizmoMode = 'translate' | 'scale' | 'rotate';

export function createGizmo(viewer: Viewer, onRelease: () => void): TransformControls {
  const gizmo = new TransformControls(viewer.camera, viewer.renderer.domElement);
  gizmo.setSize(0.8);
  gizmo.addEventListener('change', () => viewer.redraw());
  gizmo.addEventListener('dragging-changed', (e) => {
    viewer.controls.enabled = !e.value;
    if (!e.value) onRelease();
  });
  viewer.scene.add(gizmo.getHelper());
  return gizmo;
}

// Whether the pointer is on the gizmo (then a click is not a pick).
export const gizmoActive = (gizmo: TransformControls) => gizmo.dragging || gizmo.axis !== null;
