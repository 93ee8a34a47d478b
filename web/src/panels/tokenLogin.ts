// Owns the token login: a password field where a user pastes the bearer token of a server
// started with --token-file, with the reason it is asked for (none sent, or the one sent was
// refused and the server's message). Using or forgetting a token reloads the page with it.
import { h } from './dom';

export class TokenLogin {
  readonly element: HTMLFormElement;
  private reason = h('div', { class: 'login-reason', 'data-testid': 'token-reason' });
  private input = h('input', { type: 'password', autocomplete: 'off', spellcheck: false,
                               placeholder: 'paste the access token', 'data-testid': 'token-input' });

  constructor(private hasToken: boolean, onToken: (pasted: string) => void) {
    this.element = h('form', { class: 'login', 'data-testid': 'token-login', hidden: true,
                               onsubmit: (e: Event) => { e.preventDefault(); onToken(this.input.value); } },
      this.reason,
      h('div', { class: 'row' }, this.input, h('button', { type: 'submit', 'data-testid': 'token-use' }, 'use token'),
        hasToken ? h('button', { type: 'button', onclick: () => onToken('') }, 'forget it') : null,
        h('button', { type: 'button', onclick: () => { this.element.hidden = true; } }, 'close')));
  }

  // Shows the field; `refused` is the server's message when it turned a call down.
  open(refused = ''): void {
    this.reason.textContent = refused
      ? this.hasToken
        ? `The server refused this tab's token: ${refused}. Paste a valid one.`
        : `This server needs an access token (it runs with --token-file): ${refused}. Paste yours.`
      : 'The access token of a server started with --token-file; it stays in this tab only.';
    this.reason.classList.toggle('error-text', refused !== '');
    this.element.hidden = false;
    this.input.focus();
  }
}
