// Owns the always-visible status: connection state (with the error and the retry delay),
// iterations, photons per second, time since the last reset, and the camera-follow toggle.
import type { Progress } from '../gen/lightscope/v1/events_pb';
import type { ConnectionState } from '../api/sessionStream';
import { formatDuration, withPrefix } from '../format';
import { h } from './dom';

export class StatusBar {
  private connection = h('span', { 'data-testid': 'connection' });
  private iterations = h('span', { class: 'num', 'data-testid': 'iterations' }, '–');
  private rate = h('span', { class: 'num', 'data-testid': 'photon-rate' }, '–');
  private elapsed = h('span', { class: 'num' }, '');
  private follow: HTMLInputElement;

  constructor(root: HTMLElement, follow: boolean, onFollow: (on: boolean) => void) {
    this.follow = h('input', { type: 'checkbox', checked: follow, 'data-testid': 'follow',
                               onchange: () => onFollow(this.follow.checked) });
    root.append(this.connection, this.iterations, this.rate, this.elapsed,
                h('label', { title: "adopt the session's camera when another viewer moves it" },
                  this.follow, ' follow camera'));
    this.setConnection({ kind: 'connecting' });
  }

  setFollow(on: boolean): void { this.follow.checked = on; }

  setConnection(s: ConnectionState): void {
    const text = s.kind === 'live' ? 'live'
      : s.kind === 'connecting' ? 'connecting…'
      : s.kind === 'reconnecting' ? `reconnecting in ${s.seconds.toFixed(1)} s — ${s.error}`
      : s.error;
    this.connection.className = s.kind;
    this.connection.title = text;
    this.connection.replaceChildren(h('span', { class: 'dot' }),
                                    text.length > 90 ? `${text.slice(0, 90)}…` : text);
  }

  setProgress(p: Progress): void {
    this.iterations.textContent = `${p.iteration} iterations`;
    this.rate.textContent = withPrefix(p.photonsPerSecond, 'photons/s');
    this.elapsed.textContent = formatDuration(p.elapsedSeconds);
  }
}
