// Owns rate limiting: a call at most every `interval` ms, the last call always delivered.

export function throttle<A extends unknown[]>(fn: (...args: A) => void, interval: number,
                                              now: () => number = () => Date.now()) {
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let pending: A | null = null;
  const fire = () => {
    timer = null;
    last = now();
    const args = pending!;
    pending = null;
    fn(...args);
  };
  return (...args: A) => {
    pending = args;
    if (timer) return;
    const wait = last + interval - now();
    if (wait <= 0) fire(); else timer = setTimeout(fire, wait);
  };
}
