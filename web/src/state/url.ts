// Owns the URL codec of the UI state: short readable query parameters for everything but the
// tool definitions (one JSON parameter per probe, volume box or emitter), defaults left out,
// bad values ignored, so that a link a reviewer sends opens the same view.
import {
  defaultState, presetNames, type CameraState, type ColourMapName, type FalseColourState,
  type QuantityName, type SelectionState, type ToolDef, type UiState,
} from './uiState';

const quantities: QuantityName[] = ['illuminance', 'luminance', 'rgb_mean'];
const maps: ColourMapName[] = ['viridis', 'rainbow', 'heated_body', 'locs', 'hue', 'turbo'];

const num = (v: number) => String(Number(v.toPrecision(6)));

function numbers(text: string | null, count: number): number[] | null {
  if (text === null) return null;
  const values = text.split(',').map(Number);
  return values.length === count && values.every(Number.isFinite) ? values : null;
}

function encodeCamera(c: CameraState): string {
  return [...c.position, ...c.forward, ...c.up, c.fov].map(num).join(',');
}

function decodeCamera(text: string | null): CameraState | null {
  const v = numbers(text, 10);
  if (!v || !(v[9] > 0 && v[9] < Math.PI)) return null;
  return { position: [v[0], v[1], v[2]], forward: [v[3], v[4], v[5]], up: [v[6], v[7], v[8]],
           fov: v[9] };
}

function encodeFalseColour(f: FalseColourState): string {
  return [f.quantity, f.map, num(f.min), num(f.max), f.log ? 'log' : 'lin', String(f.bands)].join(',');
}

function decodeFalseColour(text: string | null): FalseColourState {
  const off = defaultState().falseColour;
  if (text === null) return off;
  const [quantity, map, min, max, scale, bands] = text.split(',');
  const q = quantities.find((x) => x === quantity);
  const m = maps.find((x) => x === map);
  const lo = Number(min), hi = Number(max), b = Number(bands);
  if (!q || !m || !Number.isFinite(lo) || !Number.isFinite(hi) || !(Number.isInteger(b) && b >= 0)) {
    return off;
  }
  return { on: true, quantity: q, map: m, min: lo, max: hi, log: scale === 'log', bands: b };
}

function isVec3(v: unknown): v is [number, number, number] {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

function decodeSelection(v: unknown): SelectionState | null {
  if (typeof v !== 'object' || v === null) return null;
  const s = v as Record<string, unknown>;
  const preset = presetNames.find((p) => p === s.preset);
  if (!preset || typeof s.light !== 'string' || typeof s.object !== 'string' ||
      typeof s.expression !== 'string') return null;
  return { preset, light: s.light, object: s.object, expression: s.expression };
}

const positive = (v: unknown): v is number => typeof v === 'number' && v > 0 && Number.isFinite(v);

function decodeTool(text: string): ToolDef | null {
  let v: Record<string, unknown>;
  try { v = JSON.parse(text); } catch { return null; }
  const selection = decodeSelection(v.selection);
  if (!selection || !isVec3(v.centre)) return null;
  const centre = v.centre;
  if (v.kind === 'volume') {
    const { halfExtent: h, resolution: n, density } = v;
    if (!isVec3(h) || !h.every(positive) || !positive(density) || !Number.isInteger(n) ||
        (n as number) < 32 || (n as number) > 256) return null;
    return { kind: 'volume', centre, halfExtent: h, resolution: n as number, density, selection };
  }
  if (!positive(v.radius)) return null;
  const radius = v.radius;
  if (v.kind === 'emitter') {
    const { spawn, speed, lifetime, trail, attract, reflections } = v;
    if (!positive(spawn) || !positive(speed) || !Number.isInteger(lifetime) || !positive(lifetime) ||
        !Number.isInteger(trail) || (trail as number) < 2 || typeof attract !== 'boolean' ||
        typeof reflections !== 'boolean') return null;
    return { kind: 'emitter', centre, radius, spawn, speed, lifetime: lifetime as number,
             trail: trail as number, attract, reflections, selection };
  }
  if (v.kind === 'sphere') return { kind: 'sphere', centre, radius, selection };
  if (v.kind === 'disc' && isVec3(v.normal) && (v.side === 'front' || v.side === 'back' || v.side === 'both')) {
    return { kind: 'disc', centre, normal: v.normal, radius, side: v.side, selection };
  }
  return null;
}

export function encodeState(s: UiState): string {
  const p = new URLSearchParams();
  const d = defaultState();
  if (s.session) p.set('session', s.session);
  if (s.follow !== d.follow) p.set('follow', '0');
  if (s.camera) p.set('cam', encodeCamera(s.camera));
  if (s.exposure !== null) p.set('ev', num(s.exposure));
  if (s.falseColour.on) p.set('fc', encodeFalseColour(s.falseColour));
  if (s.selected) p.set('tool', String(s.selected));
  if (s.epsilon !== d.epsilon) p.set('eps', num(s.epsilon));
  if (s.clusterBy !== d.clusterBy) p.set('by', s.clusterBy);
  for (const [id, tool] of Object.entries(s.tools)) p.set(`t${id}`, JSON.stringify(tool));
  return p.toString().replace(/%2C/g, ',');  // commas are fine in a query and easier to read
}

export function decodeState(query: string): UiState {
  const p = new URLSearchParams(query);
  const s = defaultState();
  s.session = p.get('session') ?? '';
  s.follow = p.get('follow') !== '0';
  s.camera = decodeCamera(p.get('cam'));
  const ev = Number(p.get('ev') ?? 'NaN');
  s.exposure = p.has('ev') && Number.isFinite(ev) ? ev : null;
  s.falseColour = decodeFalseColour(p.get('fc'));
  const tool = Number(p.get('tool'));
  s.selected = Number.isInteger(tool) && tool > 0 ? tool : 0;
  const eps = Number(p.get('eps') ?? 'NaN');
  if (eps >= 0 && eps < 1) s.epsilon = eps;
  if (p.get('by') === 'object') s.clusterBy = 'object';
  for (const [key, value] of p) {
    const id = /^t(\d+)$/.exec(key);
    const def = id ? decodeTool(value) : null;
    if (id && def) s.tools[Number(id[1])] = def;
  }
  return s;
}
