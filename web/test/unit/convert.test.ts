// UI state to API messages: selections with filters become light-path expressions; light
// paths read "30 % Lamp → Mirror (S) → probe"; frames: previews at full rate, still views tapered;
// the throttle and the backoff.
import { create } from '@bufbuild/protobuf';
import { describe, expect, it, vi } from 'vitest';
import {
  emitterDefinition, filterExpression, frameSubscription, probeDefinition, selectionMessage,
  volumeDefinition,
} from '../../src/api/convert';
import { backoffSeconds } from '../../src/api/sessionStream';
import { SelectionPreset } from '../../src/gen/lightscope/v1/common_pb';
import { FrameEncoding, InteractionEvent, LightPathSchema } from '../../src/gen/lightscope/v1/events_pb';
import { pathLabel } from '../../src/lightPaths';
import { defaultSelection, defaultState } from '../../src/state/uiState';
import { throttle } from '../../src/throttle';

describe('selections', () => {
  it('sends a bare preset as a preset', () => {
    const m = selectionMessage({ ...defaultSelection(), preset: 'caustic' });
    expect(m.preset).toBe(SelectionPreset.CAUSTIC);
    expect(m.expression).toBe('');
  });
  it('turns filters into expressions', () => {
    const s = defaultSelection();
    expect(filterExpression({ ...s, light: 'lamp' })).toBe('L<lamp> .*');
    expect(filterExpression({ ...s, preset: 'specular', object: 'mirror' })).toBe('L .* S<mirror>');
    expect(filterExpression({ ...s, preset: 'all', light: 'lamp', object: 'floor' })).toBe('L<lamp> .* <floor>');
    expect(filterExpression({ ...s, preset: 'direct', object: 'floor' })).toBe('');
  });
  it('prefers a typed expression', () => {
    expect(selectionMessage({ ...defaultSelection(), light: 'lamp', expression: ' L D ' }).expression).toBe('L D');
  });
  it('builds a disc probe', () => {
    const p = probeDefinition({ kind: 'disc', centre: [1, 2, 3], normal: [0, 1, 0], radius: 0.2,
                                side: 'back', selection: defaultSelection() });
    expect(p.shape.case).toBe('disc');
    expect(p.shape.value?.radius).toBeCloseTo(0.2);
  });
});

describe('tool definitions', () => {
  it('builds a volume and an emitter with every setting', () => {
    const v = volumeDefinition({ kind: 'volume', centre: [0, 1, 0], halfExtent: [1, 0.5, 2], resolution: 96,
                                 density: 3, selection: { ...defaultSelection(), preset: 'caustic' } });
    expect([v.halfExtent?.x, v.halfExtent?.y, v.halfExtent?.z, v.resolution, v.density]).toEqual([1, 0.5, 2, 96, 3]);
    expect(v.selection?.preset).toBe(SelectionPreset.CAUSTIC);
    const e = emitterDefinition({ kind: 'emitter', centre: [0, 1, 0], radius: 0.25, spawn: 5, speed: 0.5,
                                  lifetime: 40, trail: 12, attract: true, reflections: true,
                                  selection: defaultSelection() });
    expect([e.radius, e.spawnPerStep, e.speed, e.lifetimeSteps, e.trailLength, e.attract, e.followReflections])
      .toEqual([0.25, 5, 0.5, 40, 12, true, true]);
  });
});

describe('frame subscriptions', () => {
  it('asks for JPEG previews at the full rate while moving, tapered PNG frames when still', () => {
    const still = frameSubscription(defaultState().falseColour, null, 640, false);
    expect(still).toMatchObject({ encoding: FrameEncoding.PNG, taperRate: true, maxRateHz: 0, maxWidth: 640 });
    const moving = frameSubscription(defaultState().falseColour, null, 160, true);
    expect(moving).toMatchObject({ encoding: FrameEncoding.JPEG, taperRate: false, maxRateHz: 30 });
  });
});

describe('light path labels', () => {
  it('names the light, the objects with their event, and the probe', () => {
    const path = create(LightPathSchema, {
      share: 0.3, lightId: 0,
      points: [{ event: InteractionEvent.EMISSION }, { event: InteractionEvent.SPECULAR, objectId: 2 },
               { event: InteractionEvent.PROBE }],
    });
    const names = { light: (id?: number) => (id === 0 ? 'Lamp' : '?'),
                    object: (id?: number) => (id === 2 ? 'Mirror' : '?') };
    expect(pathLabel(path, names)).toBe('30 % Lamp → Mirror (S) → probe');
  });

  it('names the light of a path that starts past the stored interactions', () => {
    const path = create(LightPathSchema, {
      share: 0.1, lightId: 0,
      points: [{ event: InteractionEvent.SPECULAR, objectId: 2 }, { event: InteractionEvent.PROBE }],
    });
    const names = { light: (id?: number) => (id === 0 ? 'Lamp' : '?'),
                    object: (id?: number) => (id === 2 ? 'Mirror' : '?') };
    expect(pathLabel(path, names)).toBe('10 % Lamp → … → Mirror (S) → probe');
  });
});

describe('rates', () => {
  it('throttles to one call per interval and delivers the last', () => {
    vi.useFakeTimers();
    const calls: number[] = [];
    const t = throttle((n: number) => calls.push(n), 100, () => Date.now());
    for (let i = 0; i < 10; ++i) { t(i); vi.advanceTimersByTime(10); }
    vi.advanceTimersByTime(200);
    expect(calls).toEqual([0, 9]);
    vi.useRealTimers();
  });
  it('flushes the waiting call at once, and only that call', () => {
    vi.useFakeTimers();
    const calls: number[] = [];
    const t = throttle((n: number) => calls.push(n), 100, () => Date.now());
    t(1); t(2);
    vi.advanceTimersByTime(10);
    t.flush();
    expect(calls).toEqual([1, 2]);
    vi.advanceTimersByTime(500);
    expect(calls).toEqual([1, 2]);  // the interval's end sends nothing more
    t.flush();
    expect(calls).toEqual([1, 2]);  // nothing waiting: nothing sent
    t(3); t(4);
    t.flush();
    expect(calls).toEqual([1, 2, 3, 4]);
    t(5);  // just after a flushed call: waits out the interval
    vi.advanceTimersByTime(99);
    expect(calls).toEqual([1, 2, 3, 4]);
    vi.advanceTimersByTime(1);
    expect(calls).toEqual([1, 2, 3, 4, 5]);
    vi.useRealTimers();
  });
  it('backs off exponentially up to 10 s', () => {
    expect([1, 2, 3, 4, 5, 6, 7].map(backoffSeconds)).toEqual([0.5, 1, 2, 4, 8, 10, 10]);
  });
});
