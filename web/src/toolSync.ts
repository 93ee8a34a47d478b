// Owns keeping the page's tools in step with the session's: GetSession's list (every viewer's
// tools), read every 2 s, after the page's own changes, and when the stream brings an update of
// a tool the list lacks (the stream has no event for tools added or changed). Each answer goes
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

const pollMs = 2000;

export class ToolSync {
  private listed = new Set<number>();
  private asked = new Set<number>();  // unlisted tools whose updates already asked for a list
  private running: Promise<void> | null = null;
  private again: Promise<void> | null = null;

  constructor(private api: Api, private sessionId: string, private store: Store,
              private bounds: SceneBounds, private show: (info: SessionInfo) => void) {}

  // Reads the session's tools every 2 s from now on.
  poll(): void {
    setInterval(() => void this.refresh().catch(() => {}), pollMs);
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
