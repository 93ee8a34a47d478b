// Owns putting the page together: the token login, picks the session (?session=ID or the first
// running one), loads its scene, wires the Watch stream to the image, status, panels and
// overlays (probes, volumes, emitters; the session's tools from ToolSync), sends camera moves
// (throttled) and tool edits, and keeps the URL in step with the UI state.
import './style.css';
import * as THREE from 'three';
import { connectApi, errorText, isUnauthenticated } from './api/client';
import {
  cameraMessage, cameraState, frameSubscription, probeDefinition, selectionMessage, selectionState,
} from './api/convert';
import { ExactValues } from './api/exactValues';
import { SessionStream, type WatchInit } from './api/sessionStream';
import { keepToken, takeToken } from './api/token';
import type { SceneBounds } from './api/toolDefinitions';
import { setupEmitters } from './emitterTool';
import { ClusterBy, type Event } from './gen/lightscope/v1/events_pb';
import type { SceneInfo } from './gen/lightscope/v1/scenes_pb';
import { SessionState, ToolKind, type SessionInfo } from './gen/lightscope/v1/sessions_pb';
import { valueOfColour } from './falseColourValue';
import { withUnit } from './format';
import type { SceneNames } from './lightPaths';
import { h } from './panels/dom';
import { ImagePanel } from './panels/imagePanel';
import { ProbePanel } from './panels/probePanel';
import { ScenePanel } from './panels/scenePanel';
import type { SelectionContext } from './panels/selectionEditor';
import { StatusBar } from './panels/statusBar';
import { TokenLogin } from './panels/tokenLogin';
import { Store } from './state/store';
import type { ProbeDef, SelectionState } from './state/uiState';
import { decodeState, encodeState } from './state/url';
import { throttle } from './throttle';
import { addTool, knownDefs, removeTool, updateTool, type ToolContext } from './toolContext';
import { ToolSync } from './toolSync';
import { applyCamera, readCamera } from './view/cameraSync';
import { ImageLayer } from './view/imageLayer';
import { ProbeOverlay } from './view/probeOverlay';
import { SceneModel } from './view/sceneModel';
import { Viewer } from './view/viewer';
import { setupVolumes } from './volumeTool';

const $ = (id: string) => document.getElementById(id)!;
const { token, href } = takeToken(sessionStorage, location.href);
if (href !== location.href) history.replaceState(null, '', href);
const api = connectApi(location.origin, token);
const store = new Store(decodeState(location.search));
store.subscribe((s) => {
  const query = encodeState(s);
  history.replaceState(null, '', query ? `?${query}` : location.pathname);
});
const login = new TokenLogin(token !== null, (pasted) => {
  keepToken(sessionStorage, pasted);
  location.reload();
});
$('topbar').append(login.element,
                   h('button', { 'data-testid': 'token-button', title: 'the access token of a server with --token-file',
                                 onclick: () => login.open() }, token ? 'token ✓' : 'token'));

const noticeElement = $('notice');
let noticeTimer: ReturnType<typeof setTimeout> | null = null;
function notice(text: string, kind: 'error' | 'info' = 'error', ...actions: HTMLElement[]): void {
  noticeElement.hidden = false;
  noticeElement.className = `notice ${kind}`;
  noticeElement.dataset.testid = 'notice';
  noticeElement.replaceChildren(h('span', {}, text), ...actions,
                                h('button', { onclick: () => { noticeElement.hidden = true; } }, 'dismiss'));
  if (noticeTimer) clearTimeout(noticeTimer);
  if (kind === 'error') noticeTimer = setTimeout(() => { noticeElement.hidden = true; }, 12000);
}

// Runs a call; a failure shows the server's message and yields null.
async function call<T>(what: string, run: () => Promise<T>): Promise<T | null> {
  try { return await run(); } catch (e) { notice(errorText(what, e)); return null; }
}

async function pickSession(wanted: string): Promise<SessionInfo> {
  if (wanted) return api.sessions.getSession({ sessionId: wanted });
  const { sessions } = await api.sessions.listSessions({});
  const running = sessions.find((s) => s.state === SessionState.RUNNING) ?? sessions[0];
  if (!running) throw new Error('the server has no session; start it with --demo or create one (lightscope CLI)');
  return running;
}

// A new session on a stored scene, and the page moved to it.
async function openScene(sceneId: string): Promise<void> {
  const session = await call('CreateSession', () => api.sessions.createSession({ sceneId }));
  if (session) location.assign(`${location.pathname}?session=${session.sessionId}`);
}

async function start(): Promise<void> {
  const viewport = $('viewport');
  const viewer = new Viewer(viewport, $('overlay') as HTMLCanvasElement, $('labels'));
  const image = new ImageLayer($('image') as HTMLCanvasElement);
  const status = new StatusBar($('status'), store.get().follow, (follow) => store.set({ follow }));
  store.subscribe((s) => status.setFollow(s.follow));

  let info: SessionInfo;
  let scene: SceneInfo;
  try {
    info = await pickSession(store.get().session);
    scene = await api.scenes.getScene({ sceneId: info.sceneId });
  } catch (e) {
    status.setConnection({ kind: 'error', error: errorText('open session', e) });
    if (isUnauthenticated(e)) login.open(errorText('open session', e));
    else {
      notice(errorText('open session', e));
      $('panels').append(new ScenePanel(api, '', openScene, document.body).element);
    }
    return;
  }
  const sessionId = info.sessionId;
  store.set({ session: sessionId });
  $('session-name').textContent = `${scene.name} · session ${sessionId}`;
  document.title = `Lightscope · ${scene.name}`;
  viewer.setAspect((info.settings?.width || 512) / (info.settings?.height || 512));

  const names: SceneNames = {
    light: (id) => scene.lights.find((l) => l.id === id)?.name ?? (id === undefined ? 'several lights' : `light ${id}`),
    object: (id) => scene.objects.find((o) => o.id === id)?.name || 'surface',
  };
  const selectionContext: SelectionContext = {
    lights: scene.lights.map((l) => l.name).filter(Boolean),
    objects: scene.objects.map((o) => o.name).filter(Boolean),
    validate: (selection) => api.sessions.validateSelection({ sessionId, selection }),
  };
  const bmin = scene.boundsMin!, bmax = scene.boundsMax!;
  const sceneCentre = new THREE.Vector3((bmin.x + bmax.x) / 2, (bmin.y + bmax.y) / 2, (bmin.z + bmax.z) / 2);
  const diagonal = new THREE.Vector3(bmax.x - bmin.x, bmax.y - bmin.y, bmax.z - bmin.z).length();

  // The camera: the link's, sent to the session, or the session's.
  const linked = store.get().camera;
  if (linked) {
    const answer = await call('SetCamera', () => api.sessions.setCamera({ sessionId, camera: cameraMessage(linked) }));
    if (answer) image.expectVersion(answer.sceneVersion);
  }
  let sessionVersion = info.sceneVersion;
  applyCamera(linked ?? cameraState(info.camera!), viewer.camera, viewer.controls, sceneCentre);

  // The stream: rebuilt when what the page wants changes.
  let moving = false;
  let size = viewer.longSide();
  const stream = new SessionStream(api, (e) => onEvent(e), (s) => {
    status.setConnection(s);
    if (s.kind === 'error' && s.unauthenticated) login.open(s.error);
  });
  let streamTimer: ReturnType<typeof setTimeout> | null = null;
  // The changes of one moment (a panel's several fields) open one new stream; `now` opens it at
  // once (a drag's previews, wanted before its first camera change reaches the server).
  const subscribe = (now = false) => {
    if (streamTimer) clearTimeout(streamTimer);
    const watch = () => {
      streamTimer = null;
      const s = store.get();
      image.logScale = s.falseColour.log;
      const request: WatchInit = {
        sessionId, progress: true, toolsVersion: sync.version,
        frames: frameSubscription(s.falseColour, s.exposure, moving ? Math.max(96, Math.round(size / 4)) : size, moving),
        probes: { plot: true, cubeMap: true, maxRateHz: 4 },
        lightPaths: { epsilon: s.epsilon, maxRateHz: 2,
                      clusterBy: s.clusterBy === 'object' ? ClusterBy.OBJECT : ClusterBy.INTERACTION },
        volumes: { maxRateHz: 2 },
        particles: { maxRateHz: 10 },
      };
      stream.watch(request);
    };
    if (now) watch(); else streamTimer = setTimeout(watch, 30);
  };
  viewer.onResize((side) => { if (Math.abs(side - size) > 16) { size = side; subscribe(); } });
  store.subscribe((s, p) => {
    if (s.falseColour !== p.falseColour || s.exposure !== p.exposure || s.epsilon !== p.epsilon ||
        s.clusterBy !== p.clusterBy) subscribe();
  });

  // Panels.
  const imagePanel = new ImagePanel(store, selectionContext, selectionState(info.settings?.selection),
    (selection) => void call('SetRenderSettings', async () => {
      const current = await api.sessions.getSession({ sessionId });
      const answer = await api.sessions.setRenderSettings({
        sessionId, settings: { ...current.settings!, selection: selectionMessage(selection) } });
      image.expectVersion(answer.sceneVersion);
    }));
  image.onShown = () => imagePanel.showLegend(image.legend, image.ticks);

  const overlay = new ProbeOverlay(viewer);
  overlay.setSceneDiagonal(diagonal);
  // What a click on the scene places ('' = nothing: clicks only pick).
  let placing: 'sphere' | 'disc' | 'emitter' | '' = '';
  const setPlacing = (kind: typeof placing) => {
    placing = placing === kind ? '' : kind;
    viewport.classList.toggle('placing', placing !== '');
    probePanel.setPlacing(placing);
    emitters.panel.setPlacing(placing === 'emitter');
  };
  let probeIds: number[] = [];
  const bounds: SceneBounds = { min: [bmin.x, bmin.y, bmin.z], max: [bmax.x, bmax.y, bmax.z] };
  const sync = new ToolSync(api, sessionId, store, bounds, (current) => showTools(current));
  const tools: ToolContext = {
    api, sessionId, store, viewer, selection: selectionContext, diagonal, call, bounds,
    refreshTools: () => sync.refresh(),
  };
  const updateProbe = (id: number, def: ProbeDef) => void updateTool(tools, 'UpdateProbe', id, def,
    () => api.sessions.updateProbe({ sessionId, toolId: id, probe: probeDefinition(def) }));
  const probePanel = new ProbePanel(store, selectionContext, names, {
    place: (kind) => setPlacing(kind),
    remove: (id) => void removeTool(tools, id),
    update: updateProbe,
    setMode: (mode) => overlay.setMode(mode),
    highlight: (id, index) => overlay.highlight(id, index),
  });
  overlay.onEdit = updateProbe;
  const volumes = setupVolumes(tools);
  const emitters = setupEmitters(tools, () => setPlacing('emitter'));
  const scenePanel = new ScenePanel(api, info.sceneId, openScene, document.body);
  $('panels').append(scenePanel.element, imagePanel.element, probePanel.element, volumes.panel.element,
                     emitters.panel.element);
  const showProbes = () => overlay.setTools(knownDefs(store, probeIds, ['sphere', 'disc']), store.get().selected);
  store.subscribe((s, p) => { if (s.tools !== p.tools || s.selected !== p.selected) showProbes(); });

  // The session's tools (every viewer's), from ToolSync.
  function showTools(current: SessionInfo): void {
    const ofKind = (kind: ToolKind) => current.tools.filter((t) => t.kind === kind).map((t) => t.toolId);
    probeIds = ofKind(ToolKind.PROBE);
    probePanel.setTools(probeIds);
    showProbes();
    volumes.setTools(ofKind(ToolKind.VOLUME));
    emitters.setTools(ofKind(ToolKind.EMITTER));
    const selected = store.get().selected;
    if (selected && !current.tools.some((t) => t.toolId === selected)) store.set({ selected: 0 });
  }
  await call('GetSession', () => sync.refresh());

  // Another viewer moved the camera: follow it, or offer to.
  async function sessionCameraChanged(): Promise<void> {
    const current = await api.sessions.getSession({ sessionId });
    if (!current.camera || moving) return;
    const theirs = cameraState(current.camera);
    if (store.get().follow) {
      applyCamera(theirs, viewer.camera, viewer.controls, sceneCentre);
      store.set({ camera: theirs });
    } else {
      notice('Another viewer moved the camera; the image shows their view.', 'info',
             h('button', { onclick: () => { noticeElement.hidden = true; sendCamera(); } }, 'take it back'),
             h('button', { onclick: () => { noticeElement.hidden = true; store.set({ follow: true }); void sessionCameraChanged(); } }, 'follow'));
    }
  }

  function onEvent(e: Event): void {
    const event = e.event;
    switch (event.case) {
      case 'progress': status.setProgress(event.value); break;
      case 'frame': image.show(event.value); break;
      case 'probe':
        sync.noticed(event.value.toolId);
        probePanel.setReading(event.value.toolId, event.value);
        overlay.setPlot(event.value.toolId, event.value.plot);
        break;
      case 'lightPaths':
        probePanel.setPaths(event.value);
        if (event.value.toolId === store.get().selected) overlay.setPaths(event.value.toolId, event.value, names);
        break;
      case 'volume':
        sync.noticed(event.value.toolId);
        volumes.show(event.value).catch((e) => notice(errorText('volume', e)));
        break;
      case 'particles':
        sync.noticed(event.value.toolId);
        emitters.show(event.value);
        break;
      case 'sceneChanged':
        if (event.value.sceneVersion > sessionVersion) {
          sessionVersion = event.value.sceneVersion;
          if (!ownVersions.has(sessionVersion)) void sessionCameraChanged();
        }
        break;
      case 'toolsChanged': sync.changed(event.value.toolsVersion); break;
      case 'error': notice(`server: ${event.value.message}`); break;
      default: break;
    }
  }

  // Camera moves: SetCamera at most 15 times a second while a drag lasts, and the one waiting
  // sent at once when it ends (its view is the one the user waits for); previews while moving.
  // The viewport's data-cameras-sent and data-cameras-answered count the calls,
  // data-camera-sent-ms and data-camera-answered-ms time the latest (performance.now(), for
  // the benchmark).
  const ownVersions = new Set<bigint>();
  const count = (what: 'Sent' | 'Answered') => {
    viewport.dataset[`cameras${what}`] = String(Number(viewport.dataset[`cameras${what}`] ?? 0) + 1);
    viewport.dataset[`camera${what}Ms`] = performance.now().toFixed(1);
  };
  const sendCamera = throttle(() => {
    const camera = readCamera(viewer.camera);
    count('Sent');
    void call('SetCamera', async () => {
      const answer = await api.sessions.setCamera({ sessionId, camera: cameraMessage(camera) });
      ownVersions.add(answer.sceneVersion);
      image.expectVersion(answer.sceneVersion);
    }).finally(() => count('Answered'));
  }, 1000 / 15);
  let settle: ReturnType<typeof setTimeout> | null = null;
  let userMoving = false;
  viewer.controls.addEventListener('start', () => {
    userMoving = true;
    if (settle) clearTimeout(settle);
    if (!moving) { moving = true; subscribe(true); }
  });
  viewer.controls.addEventListener('change', () => { if (userMoving) sendCamera(); });
  viewer.controls.addEventListener('end', () => {
    userMoving = false;
    sendCamera.flush();
    if (settle) clearTimeout(settle);
    settle = setTimeout(() => {
      moving = false;
      store.set({ camera: readCamera(viewer.camera) });
      subscribe();
    }, 300);
  });

  // Pointer: a click (not a drag) places a probe or emitter in placing mode; hovering shows the
  // object and the false-colour value (from the float image where the quantity allows).
  let down: { x: number; y: number } | null = null;
  let model: SceneModel | null = null;
  const canvas = viewer.renderer.domElement;
  const onGizmo = () => overlay.gizmoActive() || volumes.gizmoActive() || emitters.gizmoActive();
  canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
  canvas.addEventListener('pointerup', (e) => {
    const click = down && Math.hypot(e.clientX - down.x, e.clientY - down.y) < 5;
    down = null;
    if (!click || !placing || onGizmo()) return;
    if (!model) { notice('the scene geometry is still loading'); return; }
    const hit = model.pick(viewer.ndc(e), viewer.camera);
    if (!hit) { notice('no surface there: click on the scene', 'info'); return; }
    if (placing === 'emitter') emitters.place(hit.point, hit.normal);
    else void placeProbe(placing, hit.point, hit.normal);
    setPlacing('');
  });
  const hover = $('hover');
  const exact = new ExactValues(api, sessionId);
  const exactQuantity = () => store.get().falseColour.on && store.get().falseColour.quantity !== 'illuminance';
  store.subscribe((s, p) => { if (s.falseColour !== p.falseColour && !exactQuantity()) exact.want(false, 0); });
  canvas.addEventListener('pointerleave', () => { hover.hidden = true; exact.want(false, 0); });
  canvas.addEventListener('pointermove', (e) => {
    // While a button is held (orbiting, or moving a gizmo) the image under the cursor is passing:
    // no readout, and none of its cost (a pick, a pixel read) in the way of the drag.
    if (e.buttons) { hover.hidden = true; exact.want(false, 0); return; }
    const r = viewport.getBoundingClientRect();
    const u = (e.clientX - r.left) / r.width, v = (e.clientY - r.top) / r.height;
    const parts: string[] = [];
    const object = model?.pick(viewer.ndc(e), viewer.camera)?.object;
    if (object) parts.push(object);
    exact.want(exactQuantity() && !moving, size);
    const legend = image.legend, pixel = image.pixel(u, v);
    const float = legend ? exact.value(u, v, store.get().falseColour.quantity, image.shownVersion) : null;
    const unit = legend?.unit.replace('^2', '²') ?? '';
    if (legend && float !== null) {
      parts.push(withUnit(float, unit));
      hover.dataset.source = 'float';
    } else if (legend && pixel) {
      const value = valueOfColour(...pixel, legend);
      if (value) parts.push(`${value.clamp === 'below' ? '≤ ' : value.clamp === 'above' ? '≥ ' : ''}${withUnit(value.value, unit)}`);
      hover.dataset.source = 'colour';
    }
    hover.hidden = parts.length === 0;
    hover.textContent = parts.join(' · ');
    hover.style.left = `${Math.min(r.width - 160, e.clientX - r.left + 14)}px`;
    hover.style.top = `${e.clientY - r.top + 14}px`;
  });

  async function placeProbe(kind: 'sphere' | 'disc', point: THREE.Vector3, normal: THREE.Vector3): Promise<void> {
    const radius = Number((diagonal * 0.03).toPrecision(2));
    const selection: SelectionState = { preset: 'all', light: '', object: '', expression: '' };
    const centre = point.clone().addScaledVector(normal, kind === 'sphere' ? radius * 1.05 : radius * 0.02);
    const c: [number, number, number] = [centre.x, centre.y, centre.z];
    const def: ProbeDef = kind === 'sphere'
      ? { kind, centre: c, radius, selection }
      : { kind, centre: c, radius, normal: [normal.x, normal.y, normal.z], side: 'front', selection };
    await addTool(tools, 'AddProbe', def, () => api.sessions.addProbe({ sessionId, probe: probeDefinition(def) }));
  }

  subscribe();
  try {
    model = await SceneModel.load(api, info.sceneId);
    viewer.scene.add(model.root);
    viewport.dataset.scene = 'loaded';
    viewer.redraw();
  } catch (e) {
    notice(errorText('DownloadScene', e));
  }
}

void start();
