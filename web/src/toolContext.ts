// Owns what every tool's wiring shares: the session, the page's calls and messages, and the
// tool definitions kept in the UI state (and so in the URL; ToolSync adds the session's): add,
// update (the same id) and remove.
import type { Api } from './api/client';
import type { SceneBounds } from './api/toolDefinitions';
import type { ToolInfo } from './gen/lightscope/v1/sessions_pb';
import type { SelectionContext } from './panels/selectionEditor';
import type { Store } from './state/store';
import type { ToolDef } from './state/uiState';
import type { Viewer } from './view/viewer';

export interface ToolContext {
  api: Api;
  sessionId: string;
  store: Store;
  viewer: Viewer;
  selection: SelectionContext;
  bounds: SceneBounds;  // the scene's
  diagonal: number;     // of the scene bounds, m
  call<T>(what: string, run: () => Promise<T>): Promise<T | null>;
  refreshTools(): Promise<void>;
}

export function setToolDef(store: Store, id: number, def: ToolDef | null): void {
  const tools = { ...store.get().tools };
  if (def) tools[id] = def; else delete tools[id];
  store.set({ tools });
}

// The definitions of the session's tools `ids` that this page knows, of one kind.
export function knownDefs<K extends ToolDef['kind']>(store: Store, ids: number[], kinds: K[]):
    Map<number, Extract<ToolDef, { kind: K }>> {
  const tools = store.get().tools;
  return new Map(ids.filter((id) => (kinds as string[]).includes(tools[id]?.kind))
    .map((id) => [id, tools[id] as Extract<ToolDef, { kind: K }>]));
}

export async function removeTool(ctx: ToolContext, id: number): Promise<void> {
  await ctx.call('RemoveTool', async () => {
    await ctx.api.sessions.removeTool({ sessionId: ctx.sessionId, toolId: id });
    setToolDef(ctx.store, id, null);
    if (ctx.store.get().selected === id) ctx.store.set({ selected: 0 });
    await ctx.refreshTools();
  });
}

// Adds a tool with `add` and selects it.
export async function addTool(ctx: ToolContext, what: string, def: ToolDef,
                              add: () => Promise<ToolInfo>): Promise<void> {
  const tool = await ctx.call(what, add);
  if (!tool) return;
  setToolDef(ctx.store, tool.toolId, def);
  ctx.store.set({ selected: tool.toolId });
  await ctx.call('GetSession', () => ctx.refreshTools());
}

// Gives tool `id` the definition `def` with `update` (UpdateProbe, UpdateVolume or
// UpdateEmitter); a refused update leaves the tool as it was.
export async function updateTool(ctx: ToolContext, what: string, id: number, def: ToolDef,
                                 update: () => Promise<ToolInfo>): Promise<void> {
  if (await ctx.call(what, update)) setToolDef(ctx.store, id, def);
}
