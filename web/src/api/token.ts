// Owns where the page keeps the server's bearer token: this tab's sessionStorage (gone when the
// tab closes, never in a link). A ?token= in the address is moved there and taken out of the
// address, so that it does not stay in the history or in links a reviewer copies.
const key = 'lightscope-token';

export interface TokenStore { getItem(k: string): string | null; setItem(k: string, v: string): void; removeItem(k: string): void }

// The token to send (null: none), and the address without ?token=.
export function takeToken(storage: TokenStore, href: string): { token: string | null; href: string } {
  const url = new URL(href);
  const given = url.searchParams.get('token');
  if (given !== null) {
    url.searchParams.delete('token');
    if (given.trim()) storage.setItem(key, given.trim());
  }
  return { token: storage.getItem(key), href: url.toString() };
}

// Keeps a pasted token (surrounding blanks and a "Bearer " prefix dropped); '' forgets it.
export function keepToken(storage: TokenStore, pasted: string): string | null {
  const token = pasted.trim().replace(/^bearer\s+/i, '');
  if (token) storage.setItem(key, token); else storage.removeItem(key);
  return token || null;
}
