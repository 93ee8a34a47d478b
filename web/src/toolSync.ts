// Owns keeping the page's tools in step with the session's: GetSession's list (every viewer's
// tools), read after the page's own changes, when the stream says the tools changed (ToolsChanged,
// for a version newer than the one shown) and when it brings an update of a tool the list lacks
// (a stream opened before the page's first list). Each answer goes
// to `show` (the panels and overlays), after the definitions the page can draw and edit are
// taken into the UI state: another viewer's tools are drawn as the page's own, and the session's
// definition wins over one this page held, unless the two make the same tool (the page's keeps
// the light and object filters it was made with). Answers are applied in order, one GetSession
// at a time.
import type { Api } from './api/client';
import { sameTool, toolDef, type SceneBounds } from './api/toolDefinitions';
import type { SessionInfo, ToolInfo } from './gen/lightscope/v1/sessions_pb';
import type { Store } from './state/store';
import type { UiState } from './state/uiState';

export class ToolSync {
  private listed = new Set<number>();
  private asked = new Set<number>();  // unlisted tools whose updates already asked for a list
  private running: Promise<void> | null = null;
  private again: Promise<void> | null = null;
  private shown = 0n;  // the newest tools version shown (SessionInfo.tools_version)

  constructor(private api: Api, private sessionId: string, private store: Store,
              private bounds: SceneBounds, private show: (info: SessionInfo) => void) {}

  // The tools version of the list shown: what a new Watch stream says it has
  // (WatchRequest.tools_version), so that it hears of the changes since.
  get version(): bigint { return this.shown; }

  // The stream said the session's tools are at `version` now.
  changed(version: bigint): void {
    if (version > this.shown) void this.refresh().catch(() => {});
  }

  // Resolves once a list asked for after this call is shown: a GetSession already on its way
  // may have left before the caller's change, so one more follows it.
  refresh(): Promise<void> {
    if (!this.running) {
      this.running = this.read().finally(() => { this.running = null; });
      return this.running;
    }
    this.again ??= this.running.catch(() => {}).then(() => {
      this.again = null;
      return this.refresh();
    });
    return this.again;
  }

  // An update of tool `id` came on the stream: the first of a tool the page does not list
  // brings the list.
  noticed(id: number): void {
    if (this.listed.has(id) || this.asked.has(id)) return;
    this.asked.add(id);
    void this.refresh().catch(() => {});
  }

  private async read(): Promise<void> {
    const before = this.store.get().tools;
    const info = await this.api.sessions.getSession({ sessionId: this.sessionId });
    if (info.toolsVersion > this.shown) this.shown = info.toolsVersion;
    this.listed = new Set(info.tools.map((t) => t.toolId));
    this.adopt(info.tools, before);
    this.show(info);
  }

  // Takes in the session's definitions, except where this page changed a tool since it asked
  // (the answer may predate the change).
  private adopt(tools: ToolInfo[], before: UiState['tools']): void {
    const current = this.store.get().tools;
    const next = { ...current };
    let changed = false;
    for (const tool of tools) {
      const id = tool.toolId, mine = current[id];
      if (mine !== before[id]) continue;
      const theirs = toolDef(tool, this.bounds);
      if (!theirs || (mine && sameTool(mine, theirs))) continue;
      next[id] = theirs;
      changed = true;
    }
    if (changed) this.store.set({ tools: next });
  }
}
