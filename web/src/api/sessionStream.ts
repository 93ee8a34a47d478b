// Owns the page's one Watch stream of a session: (re)subscribes when what the page wants
// changes, reconnects with exponential backoff when the stream breaks, and reports the
// connection state (connecting / live / reconnecting in N s / error).
import type { MessageInitShape } from '@bufbuild/protobuf';
import type { Event, WatchRequestSchema } from '../gen/lightscope/v1/events_pb';
import { errorText, isCancel, isPermanent, isUnauthenticated, type Api } from './client';

export type WatchInit = MessageInitShape<typeof WatchRequestSchema>;

export type ConnectionState =
  | { kind: 'connecting' }
  | { kind: 'live' }
  | { kind: 'reconnecting'; seconds: number; error: string }
  | { kind: 'error'; error: string; unauthenticated?: boolean };

// Backoff after the n-th failure in a row: 0.5 s, 1 s, 2 s ... at most 10 s.
export function backoffSeconds(failures: number): number {
  return Math.min(10, 0.5 * 2 ** Math.max(0, failures - 1));
}

export class SessionStream {
  private abort: AbortController | null = null;
  private retry: ReturnType<typeof setTimeout> | null = null;
  private request: WatchInit | null = null;
  private failures = 0;

  constructor(private api: Api, private onEvent: (e: Event) => void,
              private onState: (s: ConnectionState) => void) {}

  // Replaces the subscription: the old stream ends, a new one opens at once.
  watch(request: WatchInit): void {
    this.request = request;
    this.failures = 0;
    this.open();
  }

  // Ends the stream; no reconnects until the next watch().
  close(): void {
    this.request = null;
    this.stop();
  }

  private stop(): void {
    if (this.retry) clearTimeout(this.retry);
    this.retry = null;
    this.abort?.abort();
    this.abort = null;
  }

  private open(): void {
    this.stop();
    const request = this.request;
    if (!request) return;
    const abort = new AbortController();
    this.abort = abort;
    this.onState({ kind: 'connecting' });
    void (async () => {
      try {
        let live = false;
        for await (const event of this.api.sessions.watch(request, { signal: abort.signal })) {
          if (!live) { live = true; this.failures = 0; this.onState({ kind: 'live' }); }
          this.onEvent(event);
        }
        throw new Error('the server ended the stream');
      } catch (e) {
        if (abort.signal.aborted || isCancel(e)) return;
        const error = errorText('Watch', e);
        if (isPermanent(e)) {
          this.onState({ kind: 'error', error, unauthenticated: isUnauthenticated(e) });
          return;
        }
        const seconds = backoffSeconds(++this.failures);
        this.onState({ kind: 'reconnecting', seconds, error });
        this.retry = setTimeout(() => this.open(), seconds * 1000);
      }
    })();
  }
}
