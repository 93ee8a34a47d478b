// URL codec: a full state survives the round trip; defaults stay out of the URL; bad values
// fall back to defaults.
import { describe, expect, it } from 'vitest';
import { decodeState, encodeState } from '../../src/state/url';
import { defaultState, type UiState } from '../../src/state/uiState';

describe('URL state', () => {
  it('round-trips every field', () => {
    const s: UiState = {
      ...defaultState(),
      session: 's1-abc', follow: false,
      camera: { position: [0.1, 0.5, 2.25], forward: [0, 0, -1], up: [0, 1, 0], fov: 0.698 },
      exposure: -1.5,
      falseColour: { on: true, quantity: 'luminance', map: 'turbo', min: 0.5, max: 120, log: true, bands: 8 },
      selected: 3, epsilon: 0.05, clusterBy: 'object',
      tools: {
        3: { kind: 'sphere', centre: [0.53, 0.03, 0.4], radius: 0.05,
             selection: { preset: 'caustic', light: 'area_light', object: '', expression: '' } },
        4: { kind: 'disc', centre: [0, 0, 0], normal: [0, 1, 0], radius: 0.1, side: 'both',
             selection: { preset: 'all', light: '', object: '', expression: 'L (S|T)+ D, <x>' } },
        5: { kind: 'volume', centre: [0, 1, 0], halfExtent: [1, 0.5, 1], resolution: 96, density: 2,
             selection: { preset: 'caustic', light: '', object: '', expression: '' } },
        6: { kind: 'emitter', centre: [0, 1.5, 0], radius: 0.08, spawn: 10, speed: 0.04, lifetime: 100,
             trail: 32, attract: true, reflections: false,
             selection: { preset: 'all', light: 'area_light', object: '', expression: '' } },
      },
    };
    expect(decodeState(encodeState(s))).toEqual(s);
  });

  it('leaves defaults out', () => {
    expect(encodeState(defaultState())).toBe('');
    expect(encodeState({ ...defaultState(), session: 'a' })).toBe('session=a');
  });

  it('ignores bad values', () => {
    const s = decodeState('cam=1,2,3&fc=nope,viridis,0,0,lin,0&eps=2&tool=-1&t5={bad&t6=' +
                          encodeURIComponent(JSON.stringify({ kind: 'sphere', centre: [0, 0], radius: 1 })));
    expect(s).toEqual(defaultState());
    const selection = { preset: 'all', light: '', object: '', expression: '' };
    const volume = { kind: 'volume', centre: [0, 0, 0], halfExtent: [1, 1, 1], resolution: 64, density: 1, selection };
    const emitter = { kind: 'emitter', centre: [0, 0, 0], radius: 0.1, spawn: 10, speed: 0.1, lifetime: 10,
                      trail: 8, attract: false, reflections: false, selection };
    const bad = [{ ...volume, resolution: 16 }, { ...volume, halfExtent: [1, 0, 1] }, { ...volume, density: -1 },
                 { ...emitter, trail: 1 }, { ...emitter, lifetime: 2.5 }, { ...emitter, attract: 'yes' }];
    const query = bad.map((t, i) => `t${i + 1}=${encodeURIComponent(JSON.stringify(t))}`).join('&');
    expect(decodeState(query).tools).toEqual({});
  });
});
