// Owns the selection editor every tool uses: the six presets, light and object filters (names
// from the scene) and a light-path expression field validated by the server as it is typed
// (ValidateSelection), with the server's message and a caret at the position it names. Presets
// and filters apply at once; a typed expression on Enter or when the field loses focus, and only
// when the server accepts it (every change restarts a session's accumulation).
import type { Selection } from '../gen/lightscope/v1/common_pb';
import type { ValidateSelectionResponse } from '../gen/lightscope/v1/sessions_pb';
import { filterExpression, selectionMessage } from '../api/convert';
import { presetNames, type SelectionState } from '../state/uiState';
import { h, segmented, select } from './dom';

export interface SelectionContext {
  lights: string[];
  objects: string[];
  validate(selection: Selection): Promise<ValidateSelectionResponse>;
}

export class SelectionEditor {
  readonly element = h('div', { class: 'selection' });
  private input: HTMLInputElement;
  private message = h('div', { class: 'lpe-message', 'data-testid': 'lpe-message' });
  private timer: ReturnType<typeof setTimeout> | null = null;
  private checking = 0;

  constructor(private context: SelectionContext, private state: SelectionState,
              private onChange: (s: SelectionState) => void, testid: string) {
    this.input = h('input', {
      type: 'text', spellcheck: false, placeholder: 'light-path expression, e.g. L .* S D',
      value: state.expression, 'data-testid': `${testid}-lpe`,
      oninput: () => this.typed(),
      onchange: () => this.commit(),
    });
    this.element.dataset.testid = testid;
    this.render();
  }

  private render(): void {
    const s = this.state;
    const free = s.expression.trim() !== '';
    const presets = segmented(presetNames.map((p) => [p, p]), free ? '' : s.preset,
                              (p) => this.change({ ...s, preset: p as SelectionState['preset'], expression: '' }));
    const any: [string, string] = ['', 'any'];
    const lights = select([any, ...this.context.lights.map((n): [string, string] => [n, n])], s.light,
                          (light) => this.change({ ...s, light, expression: '' }), { disabled: free });
    const objects = select([any, ...this.context.objects.map((n): [string, string] => [n, n])], s.object,
                           (object) => this.change({ ...s, object, expression: '' }),
                           { disabled: free || s.preset === 'direct',
                             title: 'the object the light last left' });
    this.input.placeholder = filterExpression(s) || `preset ${s.preset}; or type an expression`;
    this.element.replaceChildren(
      h('div', { class: 'row' }, presets),
      h('div', { class: 'row' }, h('label', {}, 'from light'), lights, h('label', {}, 'via'), objects),
      h('div', { class: 'row' }, h('span', { class: 'lpe' }, this.input)),
      this.message);
  }

  private change(s: SelectionState): void {
    this.state = s;
    this.render();
    void this.check(true);
  }

  private typed(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.check(false), 150);
  }

  private commit(): void {
    if (this.timer) clearTimeout(this.timer);
    this.state = { ...this.state, expression: this.input.value };
    this.render();
    void this.check(true);
  }

  // Validates what the field and buttons say; passes it on when valid and `apply`.
  private async check(apply: boolean): Promise<void> {
    const s = { ...this.state, expression: this.input.value };
    const ticket = ++this.checking;
    const selection = selectionMessage(s);
    const expression = selection.expression;
    let answer: ValidateSelectionResponse;
    try {
      answer = await this.context.validate(selection);
    } catch (e) {
      if (ticket !== this.checking) return;
      this.show(false, `${e instanceof Error ? e.message : e}`);
      return;
    }
    if (ticket !== this.checking) return;
    this.input.classList.toggle('invalid', !answer.valid);
    this.input.classList.toggle('valid', answer.valid && expression !== '');
    if (!answer.valid) {
      const caret = expression ? `${expression}\n${' '.repeat(answer.position)}^\n` : '';
      this.show(false, `${caret}${answer.message}`);
      this.message.dataset.position = String(answer.position);
      return;
    }
    const pending = apply ? '' : '  (Enter applies it)';
    this.show(true, expression ? `${expression}  ✓ ${answer.eventAtoms} event atoms${pending}` : '');
    if (apply) this.onChange(s);
  }

  private show(ok: boolean, text: string): void {
    this.message.className = `lpe-message${ok ? ' ok' : ''}`;
    this.message.textContent = text;
    if (ok) delete this.message.dataset.position;
  }
}
