// The token: a ?token= moves into the tab's storage and out of the address; a pasted one is
// trimmed of blanks and a "Bearer " prefix; an empty one forgets it.
import { describe, expect, it } from 'vitest';
import { keepToken, takeToken } from '../../src/api/token';

function memory() {
  const m = new Map<string, string>();
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v),
           removeItem: (k: string) => void m.delete(k) };
}

describe('token storage', () => {
  it('moves ?token= into storage and out of the address', () => {
    const s = memory();
    const r = takeToken(s, 'http://h/?session=a&token=abc&tool=2');
    expect(r).toEqual({ token: 'abc', href: 'http://h/?session=a&tool=2' });
    expect(takeToken(s, 'http://h/?session=a')).toEqual({ token: 'abc', href: 'http://h/?session=a' });
  });

  it('has no token until one is given', () => {
    expect(takeToken(memory(), 'http://h/').token).toBeNull();
  });

  it('keeps a pasted token without blanks or the scheme; empty forgets it', () => {
    const s = memory();
    expect(keepToken(s, '  Bearer  t0k3n \n')).toBe('t0k3n');
    expect(s.getItem('lightscope-token')).toBe('t0k3n');
    expect(keepToken(s, '   ')).toBeNull();
    expect(s.getItem('lightscope-token')).toBeNull();
  });
});
