// Owns rate limiting: a call at most every `interval` ms, the last call always delivered, and
// flush() to deliver a waiting call now (when what it rate-limits has ended).

export interface Throttled<A extends unknown[]> {
  (...args: A): void;
  flush(): void;
}

export function throttle<A extends unknown[]>(fn: (...args: A) => void, interval: number,
                                              now: () => number = () => Date.now()): Throttled<A> {
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let pending: A | null = null;
  const fire = () => {
    if (timer) clearTimeout(timer);
    timer = null;
    last = now();
    const args = pending!;
    pending = null;
    fn(...args);
  };
  const throttled = (...args: A) => {
    pending = args;
    if (timer) return;
    const wait = last + interval - now();
    if (wait <= 0) fire(); else timer = setTimeout(fire, wait);
  };
  return Object.assign(throttled, { flush: () => { if (pending) fire(); } });
}
