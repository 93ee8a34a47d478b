// Owns reading the session's tool definitions (SessionInfo.tools: every viewer's probes, volume
// boxes and emitters) back into the page's definitions, the server's defaults for fields left
// at zero filled in, and telling whether two definitions say the same on the wire. A tool with
// settings the page does not model (a turned box, a probe's cube-map resolution, an emitter's
// particle size or count) reads as null: the page lists it but neither draws nor edits it, as
// an edit from here would drop those settings.
import { toBinary } from '@bufbuild/protobuf';
import type { Vec3 } from '../gen/lightscope/v1/common_pb';
import {
  DiscSide, EmitterDefinitionSchema, ProbeDefinitionSchema, VolumeDefinitionSchema,
  type EmitterDefinition, type ProbeDefinition, type ToolInfo, type VolumeDefinition,
} from '../gen/lightscope/v1/sessions_pb';
import type { EmitterDef, ProbeDef, ToolDef, Vec3Tuple, VolumeDef } from '../state/uiState';
import {
  emitterDefinition, probeDefinition, selectionState, tuple, volumeDefinition,
} from './convert';

export interface SceneBounds { min: Vec3Tuple; max: Vec3Tuple }  // m

const sideNames: Partial<Record<DiscSide, 'back' | 'both'>> = { [DiscSide.BACK]: 'back', [DiscSide.BOTH]: 'both' };

function probeDef(p: ProbeDefinition): ProbeDef | null {
  if (p.resolution !== 0 && p.resolution !== 32) return null;  // 0 = 32
  const selection = selectionState(p.selection);
  const { shape } = p;
  if (shape.case === 'sphere') {
    return { kind: 'sphere', centre: tuple(shape.value.centre), radius: shape.value.radius, selection };
  }
  if (shape.case === 'disc') {
    return { kind: 'disc', centre: tuple(shape.value.centre), normal: tuple(shape.value.normal),
             radius: shape.value.radius, side: sideNames[shape.value.side] ?? 'front', selection };
  }
  return null;
}

const isAxis = (v: Vec3 | undefined, [x, y, z]: Vec3Tuple) => v?.x === x && v?.y === y && v?.z === z;

function volumeDef(v: VolumeDefinition, { min, max }: SceneBounds): VolumeDef | null {
  // Unset axes are the world's; the page's boxes lie along them.
  if ((v.axisX || v.axisY) && !(isAxis(v.axisX, [1, 0, 0]) && isAxis(v.axisY, [0, 1, 0]))) return null;
  // No half extent: the scene's bounds (around their centre, unless a centre is given).
  const whole = !v.halfExtent;
  const centre = whole && !v.centre ? [0, 1, 2].map((a) => (min[a] + max[a]) / 2) as Vec3Tuple : tuple(v.centre);
  const halfExtent = whole ? [0, 1, 2].map((a) => (max[a] - min[a]) / 2) as Vec3Tuple : tuple(v.halfExtent);
  return { kind: 'volume', centre, halfExtent, resolution: v.resolution || 64, density: v.density || 1,
           selection: selectionState(v.selection) };
}

function emitterDef(e: EmitterDefinition, { min, max }: SceneBounds): EmitterDef | null {
  if (e.particleRadius !== 0 || (e.maxParticles !== 0 && e.maxParticles !== 1000)) return null;  // 0 = 1000
  const diagonal = Math.max(1e-3, Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]));
  return { kind: 'emitter', centre: tuple(e.centre), radius: e.radius, spawn: e.spawnPerStep || 10,
           speed: e.speed || 0.02 * diagonal, lifetime: e.lifetimeSteps || 100, trail: e.trailLength || 32,
           attract: e.attract, reflections: e.followReflections, selection: selectionState(e.selection) };
}

// The page's definition of a session's tool, or null (see the top).
export function toolDef(info: ToolInfo, bounds: SceneBounds): ToolDef | null {
  const d = info.definition;
  switch (d.case) {
    case 'probe': return probeDef(d.value);
    case 'volume': return volumeDef(d.value, bounds);
    case 'emitter': return emitterDef(d.value, bounds);
    default: return null;
  }
}

function wire(def: ToolDef): Uint8Array {
  if (def.kind === 'volume') return toBinary(VolumeDefinitionSchema, volumeDefinition(def));
  if (def.kind === 'emitter') return toBinary(EmitterDefinitionSchema, emitterDefinition(def));
  return toBinary(ProbeDefinitionSchema, probeDefinition(def));
}

// Whether two definitions make the same tool: the same message, numbers as float32 (a
// selection's filters and the expression they stand for are the same).
export function sameTool(a: ToolDef, b: ToolDef): boolean {
  if (a.kind !== b.kind) return false;
  const [x, y] = [wire(a), wire(b)];
  return x.length === y.length && x.every((byte, i) => byte === y[i]);
}
