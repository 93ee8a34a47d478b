// Owns the translation between the page's UI state and the API's messages: cameras, selections
// (presets with light and object filters become light-path expressions, and come back as
// those), probe, volume and emitter definitions (read back in toolDefinitions.ts), and the
// frame subscription.
import { create } from '@bufbuild/protobuf';
import {
  CameraSchema, SelectionPreset, SelectionSchema, type Camera, type Selection, type Vec3,
} from '../gen/lightscope/v1/common_pb';
import {
  ColourMap, FalseColourQuantity, FrameEncoding, FrameKind, type FrameSubscription,
  FrameSubscriptionSchema,
} from '../gen/lightscope/v1/events_pb';
import {
  DiscSide, EmitterDefinitionSchema, ProbeDefinitionSchema, VolumeDefinitionSchema,
  type EmitterDefinition, type ProbeDefinition, type VolumeDefinition,
} from '../gen/lightscope/v1/sessions_pb';
import {
  presetNames, type CameraState, type EmitterDef, type FalseColourState, type PresetName,
  type ProbeDef, type SelectionState, type Vec3Tuple, type VolumeDef,
} from '../state/uiState';

export const tuple = (v: Vec3 | undefined): Vec3Tuple => [v?.x ?? 0, v?.y ?? 0, v?.z ?? 0];
const vec = ([x, y, z]: Vec3Tuple) => ({ x, y, z });

export function cameraState(c: Camera): CameraState {
  return { position: tuple(c.position), forward: tuple(c.forward), up: tuple(c.up),
           fov: c.verticalFovRadians > 0 ? c.verticalFovRadians : 0.698 };
}

export function cameraMessage(c: CameraState): Camera {
  return create(CameraSchema, { position: vec(c.position), forward: vec(c.forward), up: vec(c.up),
                                verticalFovRadians: c.fov });
}

// Each preset as an expression (engine/select/LPE.md): the light's atom, then the rest, whose
// last atom is the event the light last left (where an object filter applies).
const presetExpression: Record<PresetName, { head: string; middle: string; last: string }> = {
  all: { head: 'L', middle: ' .*', last: '' },
  direct: { head: 'L', middle: '', last: '' },
  indirect: { head: 'L', middle: ' .*', last: ' .' },
  diffuse: { head: 'L', middle: ' .*', last: ' D' },
  specular: { head: 'L', middle: ' .*', last: ' S' },
  caustic: { head: 'L', middle: ' .*', last: ' [ST]' },
};

const presetValue: Record<PresetName, SelectionPreset> = {
  all: SelectionPreset.ALL, direct: SelectionPreset.DIRECT, indirect: SelectionPreset.INDIRECT,
  diffuse: SelectionPreset.DIFFUSE, specular: SelectionPreset.SPECULAR,
  caustic: SelectionPreset.CAUSTIC,
};

// The expression a preset with filters stands for; '' when the preset alone says it.
export function filterExpression(s: SelectionState): string {
  if (!s.light && (!s.object || s.preset === 'direct')) return '';
  const p = presetExpression[s.preset];
  const light = s.light ? `<${s.light}>` : '';
  // Direct light has met no object, so the object filter does not apply to it.
  if (!s.object || s.preset === 'direct') return `${p.head}${light}${p.middle}${p.last}`;
  // The object is where the photon last interacted: the last atom, or any event there.
  const last = p.last ? `${p.last}<${s.object}>` : ` <${s.object}>`;
  return `${p.head}${light}${p.middle}${last}`;
}

export function selectionMessage(s: SelectionState): Selection {
  const expression = s.expression.trim() || filterExpression(s);
  return create(SelectionSchema, expression ? { expression }
                                            : { preset: presetValue[s.preset] });
}

// A selection from the API as the page edits it: its preset, or its expression (where light
// and object filters were, they are part of it).
export function selectionState(s: Selection | undefined): SelectionState {
  const preset = presetNames[Math.max(0, (s?.preset ?? SelectionPreset.ALL) - 1)] ?? 'all';
  return { preset, light: '', object: '', expression: s?.expression ?? '' };
}

// The text a selection shows in a list: "caustic", "L<lamp> .* D".
export function selectionLabel(s: SelectionState): string {
  return s.expression.trim() || filterExpression(s) || s.preset;
}

const sides = { front: DiscSide.FRONT, back: DiscSide.BACK, both: DiscSide.BOTH } as const;

export function probeDefinition(t: ProbeDef): ProbeDefinition {
  const shape = t.kind === 'sphere'
    ? { case: 'sphere' as const, value: { centre: vec(t.centre), radius: t.radius } }
    : { case: 'disc' as const,
        value: { centre: vec(t.centre), normal: vec(t.normal), radius: t.radius, side: sides[t.side] } };
  return create(ProbeDefinitionSchema, { shape, selection: selectionMessage(t.selection) });
}

export function volumeDefinition(t: VolumeDef): VolumeDefinition {
  return create(VolumeDefinitionSchema, {
    centre: vec(t.centre), halfExtent: vec(t.halfExtent), resolution: t.resolution,
    density: t.density, selection: selectionMessage(t.selection) });
}

export function emitterDefinition(t: EmitterDef): EmitterDefinition {
  return create(EmitterDefinitionSchema, {
    centre: vec(t.centre), radius: t.radius, spawnPerStep: t.spawn, speed: t.speed,
    lifetimeSteps: t.lifetime, trailLength: t.trail, attract: t.attract,
    followReflections: t.reflections, selection: selectionMessage(t.selection) });
}

const quantityValue = {
  illuminance: FalseColourQuantity.ILLUMINANCE, luminance: FalseColourQuantity.LUMINANCE,
  rgb_mean: FalseColourQuantity.RGB_MEAN,
} as const;

const mapValue = {
  viridis: ColourMap.VIRIDIS, rainbow: ColourMap.RAINBOW, heated_body: ColourMap.HEATED_BODY,
  locs: ColourMap.LOCS, hue: ColourMap.HUE, turbo: ColourMap.TURBO,
} as const;

// Frames sized to the canvas (`size` device pixels on the longer side): JPEG previews while
// the camera moves, PNG otherwise (false colour always PNG: its colours are read back). A still
// view's frames taper off as it converges (FrameSubscription.taper_rate); previews come at the
// server's full rate.
export function frameSubscription(f: FalseColourState, exposure: number | null, size: number,
                                  preview: boolean): FrameSubscription {
  const common = { maxWidth: size, maxHeight: size, maxRateHz: preview ? 30 : 0, taperRate: !preview };
  if (f.on) {
    return create(FrameSubscriptionSchema, {
      ...common, kind: FrameKind.FALSE_COLOUR, encoding: FrameEncoding.PNG,
      quantity: quantityValue[f.quantity], colourMap: mapValue[f.map],
      rangeMin: f.min, rangeMax: f.max, logarithmic: f.log, bands: f.bands,
    });
  }
  return create(FrameSubscriptionSchema, {
    ...common, kind: FrameKind.BEAUTY, encoding: preview ? FrameEncoding.JPEG : FrameEncoding.PNG,
    exposureEv: exposure ?? 0, fixedExposure: exposure !== null,
  });
}
