// Owns building DOM elements in the panels: one small helper instead of innerHTML strings.

type Attrs = Record<string, string | number | boolean | ((e: Event) => void) | undefined>;

export function h<K extends keyof HTMLElementTagNameMap>(
    tag: K, attrs: Attrs = {}, ...children: Array<Node | string | null>): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    if (typeof value === 'function') element.addEventListener(key.replace(/^on/, ''), value);
    else if (key in element && typeof value !== 'string') (element as unknown as Record<string, unknown>)[key] = value;
    else element.setAttribute(key, value === true ? '' : String(value));
  }
  for (const child of children) if (child !== null) element.append(child);
  return element;
}

// A <select> of (value, label) pairs.
export function select(options: Array<[string, string]>, value: string,
                       onChange: (value: string) => void, attrs: Attrs = {}): HTMLSelectElement {
  const element = h('select', { ...attrs, onchange: () => onChange(element.value) },
                    ...options.map(([v, label]) => h('option', { value: v }, label)));
  element.value = value;
  return element;
}

// A row of toggle buttons, one pressed.
export function segmented(options: Array<[string, string]>, value: string,
                          onChange: (value: string) => void, testid = ''): HTMLElement {
  return h('span', { class: 'segmented', 'data-testid': testid || undefined },
           ...options.map(([v, label]) => h('button', {
             'aria-pressed': String(v === value), 'data-value': v, onclick: () => onChange(v),
           }, label)));
}

export function panel(title: string, ...children: Array<Node | null>): HTMLElement {
  return h('section', { class: 'panel' }, h('h2', {}, title), ...children);
}

// A labelled number field with its unit; `onChange` hears values that pass `valid`.
export function numberRow(label: string, value: number, unit: string,
                          onChange: (v: number) => void, attrs: Attrs = {},
                          valid: (v: number) => boolean = (v) => v > 0): HTMLElement {
  return h('div', { class: 'row' }, h('label', {}, label),
    h('input', { type: 'number', step: 'any', value: String(Number(value.toPrecision(4))), ...attrs,
                 onchange: (e: Event) => {
                   const v = Number((e.target as HTMLInputElement).value);
                   if (Number.isFinite(v) && valid(v)) onChange(v);
                 } }),
    h('span', { class: 'muted' }, unit));
}

// A checkbox with its label.
export function checkbox(label: string, checked: boolean, onChange: (on: boolean) => void,
                         attrs: Attrs = {}): HTMLElement {
  return h('label', {}, h('input', { type: 'checkbox', checked, ...attrs,
                                     onchange: (e: Event) => onChange((e.target as HTMLInputElement).checked) }),
           ` ${label}`);
}

export interface ToolListItem { id: number; label: string; reading: string }

// The tools of one kind as a list: click selects, × removes; `empty` when there is none.
export function renderToolList(list: HTMLElement, items: ToolListItem[], selected: number,
                               onSelect: (id: number) => void, onRemove: (id: number) => void,
                               empty: string): void {
  list.replaceChildren(...items.map(({ id, label, reading }) =>
    h('li', { class: id === selected ? 'selected' : '', 'data-tool': id, onclick: () => onSelect(id) },
      h('span', {}, `#${id}`), h('span', { class: 'grow' }, label),
      h('span', { class: 'muted', 'data-reading': true }, reading),
      h('button', { title: 'remove', onclick: (e: Event) => { e.stopPropagation(); onRemove(id); } }, '×'))));
  if (!items.length) list.append(h('li', { class: 'muted' }, empty));
}

// Shows a new reading of tool `id` in a list renderToolList made, in place: the entries stay,
// so that a click on one is not lost to a list redrawn between press and release.
export function setToolListReading(list: HTMLElement, id: number, reading: string): void {
  const span = list.querySelector(`li[data-tool="${id}"] [data-reading]`);
  if (span) span.textContent = reading;
}
