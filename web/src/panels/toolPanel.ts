// Owns what the probe, volume and particle panels share: the session's tools of one kind as a
// list (every viewer's) with the latest reading of each, the selected tool's details,
// re-rendered when the selection or the tools change, its readings, re-rendered with each new
// one, and the gizmo's move/resize (and turn) buttons.
import type { Store } from '../state/store';
import type { GizmoMode } from '../view/toolGizmo';
import { h, panel, renderToolList, segmented, setToolListReading, type ToolListItem } from './dom';

export interface ToolPanelActions {
  remove(id: number): void;
  setMode(mode: GizmoMode): void;
}

export abstract class ToolPanel<Reading> {
  readonly element: HTMLElement;
  protected list: HTMLUListElement;
  protected details = h('div');
  protected readings: HTMLElement;
  protected ids: number[] = [];
  protected latest = new Map<number, Reading>();
  private mode: GizmoMode = 'translate';

  // `name` titles the details ("Volume #3") and names the test ids ("volume-list").
  constructor(protected store: Store, private name: string, title: string, header: HTMLElement,
              readingsId: string, private toolActions: ToolPanelActions) {
    this.list = h('ul', { class: 'tools', 'data-testid': `${name.toLowerCase()}-list` });
    this.readings = h('dl', { class: 'kv', 'data-testid': readingsId });
    this.element = panel(title, header, this.list, this.details);
    store.subscribe((s, p) => {
      if (s.selected !== p.selected || s.tools !== p.tools) this.renderList();
      if (s.selected !== p.selected) this.renderDetails();
    });
  }

  setTools(ids: number[]): void {
    if (ids.join() === this.ids.join()) return;
    this.ids = ids;
    this.renderList();
    this.renderDetails();
  }

  setReading(id: number, reading: Reading): void {
    this.latest.set(id, reading);
    if (id === this.store.get().selected) this.renderReadings();
    setToolListReading(this.list, id, this.listItem(id).reading);
  }

  protected abstract listItem(id: number): ToolListItem;
  protected abstract emptyList(): string;
  // The selected tool's rows under its title; the readings are rendered after them.
  protected abstract detailRows(id: number): HTMLElement[];
  protected abstract renderReadings(): void;

  protected renderList(): void {
    renderToolList(this.list, this.ids.map((id) => this.listItem(id)), this.store.get().selected,
                   (id) => this.store.set({ selected: id }), (id) => this.toolActions.remove(id),
                   this.emptyList());
  }

  protected renderDetails(): void {
    const id = this.store.get().selected;
    if (!id || !this.ids.includes(id)) { this.details.replaceChildren(); return; }
    this.details.replaceChildren(h('h2', { style: 'margin-top:12px' }, `${this.name} #${id}`),
                                 ...this.detailRows(id));
    this.renderReadings();
  }

  // Key-value rows of the selected tool's reading, or `waiting` before its first.
  protected showReadings(rows: Array<[string, string]> | null, waiting: string): void {
    this.readings.replaceChildren(...(rows ?? [['', waiting]]).flatMap(([k, v]) => [h('dt', {}, k), h('dd', {}, v)]));
  }

  // With `turns`, a turn button too (for tools that have a direction).
  protected gizmoButtons(turns = false): HTMLElement {
    const modes: Array<[GizmoMode, string]> = [['translate', 'move'], ['scale', 'resize']];
    return segmented(turns ? [...modes, ['rotate', 'turn']] : modes, this.mode, (m) => {
      this.mode = m as GizmoMode;
      this.toolActions.setMode(this.mode);
      this.renderDetails();
    });
  }
}
