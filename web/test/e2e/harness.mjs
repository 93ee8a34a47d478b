// Owns what the page's browser tests share: a real lightscope-server serving web/dist (--demo,
// free loopback ports, a scratch data folder), Debian's Chromium headless with software WebGL
// (playwright-core), pages that collect their errors, polling with a timeout, reading the
// image and overlay canvases, and an independent gRPC client (@grpc/grpc-js from the Node
// client test's packages, the .proto files loaded at run time) to check the page against.
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { requiredEnv, startServer, stopServer } from '../../../tests/server/node/server_process.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const web = path.resolve(here, '..', '..');
const dist = path.join(web, 'dist');
const root = path.resolve(web, '..');
export const shots = path.join(web, 'test-results');

// A server for the page (extra arguments after --demo --web-root dist --threads 1).
export async function startPageServer(args = []) {
  assert.ok(existsSync(path.join(dist, 'index.html')), 'web/dist is built (npm run build)');
  mkdirSync(shots, { recursive: true });
  const tmp = mkdtempSync(path.join(tmpdir(), 'lightscope-webtest-'));
  const server = await startServer(requiredEnv('LIGHTSCOPE_SERVER'), path.join(tmp, 'data'), {
    http: true, args: ['--demo', '--web-root', dist, '--threads', '1', ...args],
  });
  return { tmp, server, base: `http://127.0.0.1:${server.httpPort}` };
}

export async function stopPageServer(s) {
  const code = s?.server ? await stopServer(s.server) : 0;
  if (s?.tmp) rmSync(s.tmp, { recursive: true, force: true });
  assert.equal(code, 0, 'lightscope-server exit code after SIGTERM');
}

export function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true,
    args: ['--headless=new', '--no-sandbox', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--disable-quic',
           '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
  });
}

// A page of its own context (fresh sessionStorage) that collects uncaught errors in `errors`.
export async function openPage(browser, url, viewport = { width: 1280, height: 800 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // Not waiting for 'load': on a loaded machine software WebGL can hold it back for long; the
  // tests wait for what they need to see instead.
  await page.goto(url, { waitUntil: 'domcontentloaded', timeout: 120000 });
  page.errors = errors;
  return page;
}

export async function waitFor(what, fn, timeout = 30000) {
  const start = Date.now();
  for (;;) {
    const value = await fn();
    if (value) return value;
    if (Date.now() - start > timeout) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 200));
  }
}

// The data-* attributes of the element with this test id, or null while there is none (unlike a
// locator, which waits for it and throws).
export const dataOf = (page, testid) => page.evaluate(
  (id) => { const e = document.querySelector(`[data-testid="${id}"]`); return e ? { ...e.dataset } : null; },
  testid);

// Pauses a session and waits until no pass is still finishing (its iteration holds for 1 s).
export async function pauseSettled(sessions, sessionId) {
  await sessions.call('PauseSession', { session_id: sessionId });
  let last = -1;
  await waitFor('the paused session to settle', async () => {
    const { progress } = await sessions.call('GetSession', { session_id: sessionId });
    const same = progress.iteration === last;
    last = progress.iteration;
    if (!same) await new Promise((r) => setTimeout(r, 1000));
    return same;
  });
}

// Mean and spread of the image canvas's luminance (0..255), and its size.
export function imageStats(page) {
  return page.evaluate(() => {
    const c = document.getElementById('image');
    if (!c.width) return { width: 0, mean: 0, spread: 0 };
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sum2 = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      sum += y; sum2 += y * y;
    }
    const mean = sum / n;
    return { width: c.width, mean, spread: Math.sqrt(Math.max(0, sum2 / n - mean * mean)) };
  });
}

// The overlay canvas (three.js) inside [x0, x1) x [y0, y1) of the viewport (fractions), as
// RGBA bytes of a 64 x 64 copy: what the tools draw over the image.
export function overlayPixels(page, [x0, y0, x1, y1] = [0, 0, 1, 1]) {
  return page.evaluate(([x0, y0, x1, y1]) => {
    const source = document.getElementById('overlay');
    const copy = Object.assign(document.createElement('canvas'), { width: 64, height: 64 });
    const c = copy.getContext('2d');
    c.drawImage(source, x0 * source.width, y0 * source.height, (x1 - x0) * source.width,
                (y1 - y0) * source.height, 0, 0, 64, 64);
    return Array.from(c.getImageData(0, 0, 64, 64).data);
  }, [x0, y0, x1, y1]);
}

// Fraction of pixels drawn (alpha above 8) and the mean absolute difference of two copies.
export const drawnFraction = (rgba) => {
  let drawn = 0;
  for (let i = 3; i < rgba.length; i += 4) drawn += rgba[i] > 8 ? 1 : 0;
  return drawn / (rgba.length / 4);
};
export const meanDifference = (a, b) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;

// A lightscope.v1 service (SessionService, SceneService) over native gRPC: `call(method,
// request)` resolves with the answer, `stream(method, request)` returns the server stream.
export function grpcService(address, service = 'SessionService') {
  const require = createRequire(path.join(root, 'tests', 'server', 'node', 'package.json'));
  const grpc = require('@grpc/grpc-js');
  const loader = require('@grpc/proto-loader');
  const pkg = grpc.loadPackageDefinition(loader.loadSync(
    ['lightscope/v1/sessions.proto', 'lightscope/v1/scenes.proto'], {
      includeDirs: [path.join(root, 'proto')], keepCase: true, longs: Number, enums: String,
      defaults: true, oneofs: true })).lightscope.v1;
  const client = new pkg[service](address, grpc.credentials.createInsecure());
  return {
    call: (method, request) => new Promise((resolve, reject) => {
      client[method](request, { deadline: Date.now() + 30000 }, (e, r) => (e ? reject(e) : resolve(r)));
    }),
    stream: (method, request) => client[method](request),
    close: () => client.close(),
  };
}

// Little-endian binary16 values of a HALF frame or cube map, as numbers.
export function halfValues(bytes) {
  const out = new Float64Array(bytes.length / 2);
  for (let i = 0; i < out.length; ++i) {
    const h = bytes[2 * i] | (bytes[2 * i + 1] << 8);
    const e = (h >> 10) & 0x1f, m = h & 0x3ff, sign = h & 0x8000 ? -1 : 1;
    out[i] = sign * (e === 0 ? m * 2 ** -24 : e === 31 ? (m ? NaN : Infinity) : (1 + m / 1024) * 2 ** (e - 15));
  }
  return out;
}
