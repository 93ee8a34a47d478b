// Owns how a light path reads on the page: "30 % Lamp → Mirror (S) → probe", from the path's
// points and the scene's light and object names.
import { InteractionEvent, type LightPath } from './gen/lightscope/v1/events_pb';
import { formatPercent } from './format';

export interface SceneNames {
  light(id: number | undefined): string;
  object(id: number | undefined): string;
}

const letters: Partial<Record<InteractionEvent, string>> = {
  [InteractionEvent.DIFFUSE]: 'D', [InteractionEvent.GLOSSY]: 'G',
  [InteractionEvent.SPECULAR]: 'S', [InteractionEvent.TRANSMISSION]: 'T',
};

// The name of one point of a path: the light, "object (X)" for an interaction, or "probe".
export function pointLabel(path: LightPath, index: number, names: SceneNames): string {
  const point = path.points[index];
  if (point.event === InteractionEvent.PROBE) return 'probe';
  if (point.event === InteractionEvent.EMISSION) return names.light(path.lightId);
  return `${names.object(point.objectId)} (${letters[point.event] ?? '?'})`;
}

// "Lamp → Mirror (S) → probe"; a path longer than its stored interactions still names its
// light: "Lamp → … → Shade (S) → Shade (T) → probe".
export function pathChain(path: LightPath, names: SceneNames): string {
  const labels = path.points.map((_, i) => pointLabel(path, i, names));
  if (path.points.length > 0 && path.points[0].event !== InteractionEvent.EMISSION) {
    labels.unshift(names.light(path.lightId), '…');
  }
  return labels.join(' → ');
}

export function pathLabel(path: LightPath, names: SceneNames): string {
  return `${formatPercent(path.share)} ${pathChain(path, names)}`;
}
