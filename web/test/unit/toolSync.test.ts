// ToolSync against a scripted GetSession: the session's definitions enter the UI state, the
// session's wins over a different one the page held and not over the same tool, a change made
// here while GetSession was on its way survives its answer, answers come one at a time and in
// order, an update of an unlisted tool brings the list once, and a ToolsChanged brings it only
// when it is newer than the list shown.
import { create, fromBinary, toBinary } from '@bufbuild/protobuf';
import { describe, expect, it } from 'vitest';
import type { Api } from '../../src/api/client';
import { probeDefinition } from '../../src/api/convert';
import { SessionInfoSchema, ToolKind, type SessionInfo } from '../../src/gen/lightscope/v1/sessions_pb';
import { Store } from '../../src/state/store';
import { defaultSelection, defaultState, type ProbeDef } from '../../src/state/uiState';
import { ToolSync } from '../../src/toolSync';

const bounds = { min: [0, 0, 0] as [number, number, number], max: [1, 1, 1] as [number, number, number] };
const probe = (x: number, selection = defaultSelection()): ProbeDef =>
  ({ kind: 'sphere', centre: [x, 0.5, 0.5], radius: 0.25, selection });
// A GetSession answer listing these probes, through the wire (numbers as float32).
const session = (probes: Record<number, ProbeDef>, toolsVersion = 0n) => fromBinary(SessionInfoSchema, toBinary(SessionInfoSchema,
  create(SessionInfoSchema, { sessionId: 's', toolsVersion, tools: Object.entries(probes).map(([id, def]) => ({
    toolId: Number(id), kind: ToolKind.PROBE, definition: { case: 'probe' as const, value: probeDefinition(def) } })) })));

// GetSession answers when the test says: `answer(info)` settles the oldest call waiting.
function scripted() {
  const waiting: Array<(info: SessionInfo) => void> = [];
  const api = { sessions: { getSession: () => new Promise<SessionInfo>((resolve) => waiting.push(resolve)) } };
  const store = new Store(defaultState());
  const shown: number[][] = [];
  const sync = new ToolSync(api as unknown as Api, 's', store, bounds,
                            (info) => shown.push(info.tools.map((t) => t.toolId)));
  const answer = async (info: SessionInfo) => {
    waiting.shift()!(info);
    for (let i = 0; i < 5; ++i) await Promise.resolve();  // let the answer be applied
  };
  return { sync, store, shown, waiting, answer };
}

describe('ToolSync', () => {
  it('takes the session\'s tools into the UI state and shows the list', async () => {
    const { sync, store, shown, answer } = scripted();
    const done = sync.refresh();
    await answer(session({ 3: probe(0.2), 4: probe(0.7) }));
    await done;
    expect(shown).toEqual([[3, 4]]);
    expect(store.get().tools[3]).toMatchObject({ kind: 'sphere', centre: [Math.fround(0.2), 0.5, 0.5] });
    expect(store.get().tools[4]).toMatchObject({ centre: [Math.fround(0.7), 0.5, 0.5] });
  });

  it('keeps the page\'s definition of the same tool and takes the session\'s of a changed one', async () => {
    const { sync, store, answer } = scripted();
    const filtered = probe(0.2, { ...defaultSelection(), light: 'lamp' });
    const moved = probe(0.9);
    store.set({ tools: { 3: filtered, 4: moved } });
    const done = sync.refresh();
    await answer(session({ 3: filtered, 4: probe(0.1) }));
    await done;
    expect(store.get().tools[3]).toBe(filtered);  // its light filter, not the expression
    expect(store.get().tools[4]).toMatchObject({ centre: [Math.fround(0.1), 0.5, 0.5] });
  });

  it('does not undo a change made here while GetSession was on its way', async () => {
    const { sync, store, answer } = scripted();
    const done = sync.refresh();
    const edited = probe(0.6);
    store.set({ tools: { 3: edited } });  // e.g. UpdateProbe answered meanwhile
    await answer(session({ 3: probe(0.2), 4: probe(0.3) }));
    await done;
    expect(store.get().tools[3]).toBe(edited);
    expect(store.get().tools[4]).toBeDefined();
  });

  it('asks again after a GetSession already on its way, one call at a time', async () => {
    const { sync, shown, waiting, answer } = scripted();
    const first = sync.refresh();
    let secondDone = false;
    const second = sync.refresh().then(() => { secondDone = true; });
    void sync.refresh();  // joins the second
    expect(waiting.length).toBe(1);
    await answer(session({ 3: probe(0.2) }));
    await first;
    expect(secondDone).toBe(false);
    expect(waiting.length).toBe(1);  // the second call left after the first answer
    await answer(session({ 3: probe(0.2), 5: probe(0.4) }));
    await second;
    expect(shown).toEqual([[3], [3, 5]]);
    expect(waiting.length).toBe(0);
  });

  it('brings the list once for updates of a tool it does not list', async () => {
    const { sync, waiting, answer } = scripted();
    const done = sync.refresh();
    await answer(session({ 3: probe(0.2) }));
    await done;
    sync.noticed(3);
    expect(waiting.length).toBe(0);
    sync.noticed(8);
    sync.noticed(8);
    expect(waiting.length).toBe(1);
    await answer(session({ 3: probe(0.2), 8: probe(0.8) }));
    sync.noticed(8);
    expect(waiting.length).toBe(0);
  });

  it('reads the list for a ToolsChanged newer than the one shown, and only then', async () => {
    const { sync, shown, waiting, answer } = scripted();
    expect(sync.version).toBe(0n);
    const done = sync.refresh();
    await answer(session({ 3: probe(0.2) }, 4n));
    await done;
    expect(sync.version).toBe(4n);
    sync.changed(4n);  // the page's own change, already listed
    sync.changed(3n);  // an older one, from a stream opened before the list
    expect(waiting.length).toBe(0);
    sync.changed(5n);  // another viewer's
    expect(waiting.length).toBe(1);
    await answer(session({ 3: probe(0.2), 6: probe(0.6) }, 5n));
    expect(shown).toEqual([[3], [3, 6]]);
    expect(sync.version).toBe(5n);
  });
});
