// Owns the shape of the page's UI state and its defaults: everything a reviewer's link carries.
// Tools themselves belong to the session; the state keeps which one is selected, how its light
// paths are listed, and the definitions this page knows (its own, and the session's that it can
// draw and edit, from SessionInfo.tools): probes, volume boxes and particle emitters.

export type Vec3Tuple = [number, number, number];

export interface CameraState {
  position: Vec3Tuple;  // m
  forward: Vec3Tuple;   // unit
  up: Vec3Tuple;        // unit
  fov: number;          // vertical, radians
}

export type PresetName = 'all' | 'direct' | 'indirect' | 'diffuse' | 'specular' | 'caustic';
export const presetNames: PresetName[] = ['all', 'direct', 'indirect', 'diffuse', 'specular', 'caustic'];

// One tool's selection as the user builds it: a preset with optional light and object filters,
// or a free light-path expression (which then wins).
export interface SelectionState {
  preset: PresetName;
  light: string;       // light name, '' = any
  object: string;      // object name the light last left, '' = any
  expression: string;  // '' = use the preset and filters
}

export type QuantityName = 'illuminance' | 'luminance' | 'rgb_mean';
export type ColourMapName = 'viridis' | 'rainbow' | 'heated_body' | 'locs' | 'hue' | 'turbo';

export interface FalseColourState {
  on: boolean;
  quantity: QuantityName;
  map: ColourMapName;
  min: number;  // unit of the quantity; min = max = 0: automatic
  max: number;
  log: boolean;
  bands: number;  // 0 = continuous
}

export type ProbeDef =
  | { kind: 'sphere'; centre: Vec3Tuple; radius: number; selection: SelectionState }
  | { kind: 'disc'; centre: Vec3Tuple; normal: Vec3Tuple; radius: number;
      side: 'front' | 'back' | 'both'; selection: SelectionState };

// A world-axis box of voxels (the page places boxes along the world axes).
export interface VolumeDef {
  kind: 'volume';
  centre: Vec3Tuple;      // m
  halfExtent: Vec3Tuple;  // m, > 0
  resolution: number;     // voxels per edge, [32, 256]
  density: number;        // scattering coefficient, 1/m, > 0
  selection: SelectionState;
}

export interface EmitterDef {
  kind: 'emitter';
  centre: Vec3Tuple;  // m
  radius: number;     // m, > 0
  spawn: number;      // particles per step, > 0
  speed: number;      // m per step, > 0
  lifetime: number;   // steps, >= 1
  trail: number;      // positions kept, >= 2
  attract: boolean;   // towards the lights instead of with the light
  reflections: boolean;  // mirrored at surfaces instead of ending there
  selection: SelectionState;
}

export type ToolDef = ProbeDef | VolumeDef | EmitterDef;

export const isProbe = (d: ToolDef | undefined): d is ProbeDef =>
  d?.kind === 'sphere' || d?.kind === 'disc';

export interface UiState {
  session: string;            // '' = the first running session
  follow: boolean;            // adopt the session's camera when another viewer moves it
  camera: CameraState | null; // null = the session's
  exposure: number | null;    // EV on cd/m^2; null = automatic
  falseColour: FalseColourState;
  selected: number;           // tool id, 0 = none
  epsilon: number;            // light paths under this share of the flux are dropped, [0, 1)
  clusterBy: 'interaction' | 'object';
  tools: Record<number, ToolDef>;
}

export const defaultSelection = (): SelectionState =>
  ({ preset: 'all', light: '', object: '', expression: '' });

export const defaultState = (): UiState => ({
  session: '',
  follow: true,
  camera: null,
  exposure: null,
  falseColour: { on: false, quantity: 'illuminance', map: 'viridis', min: 0, max: 0, log: false,
                 bands: 0 },
  selected: 0,
  epsilon: 0.1,
  clusterBy: 'interaction',
  tools: {},
});
