// The session's tool definitions read back into the page's: what a page sent comes back as the
// same tool (numbers as float32, filters as their expression), zero fields take the server's
// defaults, and settings the page does not model make a tool it lists but does not draw.
import { create, fromBinary, toBinary, type MessageInitShape } from '@bufbuild/protobuf';
import { describe, expect, it } from 'vitest';
import { emitterDefinition, probeDefinition, volumeDefinition } from '../../src/api/convert';
import { sameTool, toolDef } from '../../src/api/toolDefinitions';
import { ToolInfoSchema, ToolKind, type ToolInfo } from '../../src/gen/lightscope/v1/sessions_pb';
import { defaultSelection, type ProbeDef, type ToolDef } from '../../src/state/uiState';

const bounds = { min: [-1, 0, -2] as [number, number, number], max: [1, 2, 2] as [number, number, number] };
const tool = (definition: MessageInitShape<typeof ToolInfoSchema>['definition']): ToolInfo =>
  create(ToolInfoSchema, { toolId: 7, kind: ToolKind.PROBE, definition });

// A definition as the server stores and lists it: the page's message, through the wire.
function listed(def: ToolDef): ToolInfo {
  const info = create(ToolInfoSchema, { toolId: 7 });
  if (def.kind === 'volume') info.definition = { case: 'volume', value: volumeDefinition(def) };
  else if (def.kind === 'emitter') info.definition = { case: 'emitter', value: emitterDefinition(def) };
  else info.definition = { case: 'probe', value: probeDefinition(def) };
  return fromBinary(ToolInfoSchema, toBinary(ToolInfoSchema, info));
}

const sphere: ProbeDef = { kind: 'sphere', centre: [0.53, 0.09, 0.4], radius: 0.08,
                           selection: { ...defaultSelection(), preset: 'caustic' } };
const disc: ProbeDef = { kind: 'disc', centre: [0.1, 0.2, 0.3], normal: [0, 1, 0], radius: 0.05, side: 'both',
                         selection: defaultSelection() };
const volume: ToolDef = { kind: 'volume', centre: [0.1, 1, 0], halfExtent: [0.9, 1, 1.7], resolution: 96,
                          density: 2, selection: defaultSelection() };
const emitter: ToolDef = { kind: 'emitter', centre: [0, 1.5, 0], radius: 0.3, spawn: 20, speed: 0.04,
                           lifetime: 80, trail: 16, attract: true, reflections: false,
                           selection: { ...defaultSelection(), expression: 'L .* D' } };

describe('tool definitions from the session', () => {
  it('reads back what a page sent as the same tool, its numbers as float32', () => {
    for (const def of [sphere, disc, volume, emitter]) {
      const back = toolDef(listed(def), bounds);
      expect(back?.kind).toBe(def.kind);
      expect(sameTool(def, back!)).toBe(true);
      expect(back!.centre).toEqual(def.centre.map(Math.fround));
    }
    expect(toolDef(listed(disc), bounds)).toMatchObject({ side: 'both', normal: [0, 1, 0] });
    expect(toolDef(listed(sphere), bounds)?.selection.preset).toBe('caustic');
  });

  it('tells a moved or resized tool from the same one', () => {
    expect(sameTool(sphere, { ...sphere, centre: [0.53, 0.1, 0.4] })).toBe(false);
    expect(sameTool(sphere, { ...sphere, radius: 0.09 })).toBe(false);
    expect(sameTool(sphere, { ...sphere, selection: defaultSelection() })).toBe(false);
    expect(sameTool(sphere, disc)).toBe(false);
  });

  it('takes a light filter and the expression it stands for as the same selection', () => {
    const filtered: ProbeDef = { ...sphere, selection: { ...defaultSelection(), light: 'lamp' } };
    const back = toolDef(listed(filtered), bounds)!;
    expect(back.selection).toEqual({ ...defaultSelection(), expression: 'L<lamp> .*' });
    expect(sameTool(filtered, back)).toBe(true);
  });

  it('fills in the server\'s defaults for fields left at zero', () => {
    expect(toolDef(tool({ case: 'volume', value: {} }), bounds)).toMatchObject({
      kind: 'volume', centre: [0, 1, 0], halfExtent: [1, 1, 2], resolution: 64, density: 1 });
    expect(toolDef(tool({ case: 'volume', value: { centre: { x: 0.5, y: 1, z: 0 } } }), bounds))
      .toMatchObject({ centre: [0.5, 1, 0], halfExtent: [1, 1, 2] });
    const e = toolDef(tool({ case: 'emitter', value: { centre: { y: 1 }, radius: 0.2 } }), bounds);
    expect(e).toMatchObject({ kind: 'emitter', spawn: 10, lifetime: 100, trail: 32, attract: false });
    expect(e?.kind === 'emitter' && e.speed).toBeCloseTo(0.02 * Math.hypot(2, 2, 4));
    expect(toolDef(tool({ case: 'probe', value: { shape: { case: 'disc', value: { radius: 1, normal: { z: 1 } } } } }),
                   bounds)).toMatchObject({ kind: 'disc', side: 'front', selection: defaultSelection() });
  });

  it('lists but does not adopt tools with settings the page does not model', () => {
    const sphereShape = { case: 'sphere' as const, value: { radius: 0.1 } };
    expect(toolDef(tool({ case: 'probe', value: { shape: sphereShape, resolution: 64 } }), bounds)).toBeNull();
    expect(toolDef(tool({ case: 'probe', value: { shape: sphereShape, resolution: 32 } }), bounds)).not.toBeNull();
    expect(toolDef(tool({ case: 'probe', value: {} }), bounds)).toBeNull();  // no shape
    expect(toolDef(tool({ case: 'volume', value: { axisX: { x: 0.6, z: 0.8 }, axisY: { y: 1 } } }), bounds)).toBeNull();
    expect(toolDef(tool({ case: 'volume', value: { axisX: { x: 1 }, axisY: { y: 1 } } }), bounds)).not.toBeNull();
    expect(toolDef(tool({ case: 'emitter', value: { radius: 1, particleRadius: 0.1 } }), bounds)).toBeNull();
    expect(toolDef(tool({ case: 'emitter', value: { radius: 1, maxParticles: 500 } }), bounds)).toBeNull();
    expect(toolDef(tool({ case: 'emitter', value: { radius: 1, maxParticles: 1000 } }), bounds)).not.toBeNull();
    expect(toolDef(tool(undefined), bounds)).toBeNull();  // a server that lists no definitions
  });
});
