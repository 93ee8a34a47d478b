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
