// Owns the benchmark of the page as a reviewer meets it, in Debian's Chromium (headless, software
// WebGL) against a real lightscope-server (--demo, one render thread; see test/e2e/harness.mjs):
//   - open to first frame: navigation start to the first image drawn (data-first-frame-ms),
//     for OPENS fresh pages (default 5);
//   - camera drag to frame: from the last pointer move of a drag to the first image of that view
//     drawn (data-shown-version reaching the version the last SetCamera answered; the page
//     throttles SetCamera to 15 per second), DRAGS drags (default 20);
//   - bytes per second the page receives (Chromium's network events, all responses) with a
//     sphere probe, a 64³ volume and an emitter of 1,000 particles on, for SECONDS (default 20);
//   - the server's photons/s (lightscope_photons_total from /metrics) with 10 pages watching
//     the image, against none before and after, SECONDS each.
// Prints JSON with medians. On a machine of two cores or more the server runs on CPU 0 and
// Chromium (with this script) on the others, so that the photon rates compare the server's
// own cost of watchers, not the browsers' rendering, which runs elsewhere in a deployment.
//
//   npm --prefix web run build && scripts/npm-install.sh
//   LIGHTSCOPE_SERVER=build-test/server/lightscope-server node web/bench/page-speed.mjs \
//     [--seconds S] [--drags N] [--opens N] [--watchers N]
import { execFileSync } from 'node:child_process';
import { availableParallelism } from 'node:os';
import { parseArgs } from 'node:util';
import {
  grpcService, launchBrowser, openPage, startPageServer, stopPageServer, waitFor,
} from '../test/e2e/harness.mjs';
import { addReviewTools } from './review-tools.mjs';

const { values: opts } = parseArgs({ options: {
  seconds: { type: 'string', default: '20' }, drags: { type: 'string', default: '20' },
  opens: { type: 'string', default: '5' }, watchers: { type: 'string', default: '10' },
} });
const seconds = Number(opts.seconds), drags = Number(opts.drags);
const opens = Number(opts.opens), watchers = Number(opts.watchers);

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
};
const round = (x, digits = 1) => (x === null ? null : Number(x.toFixed(digits)));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Affinity: this process (and so Chromium) off CPU 0; the server, once started, on CPU 0.
const cpus = availableParallelism();
const pinned = cpus >= 2;
if (pinned) execFileSync('taskset', ['-a', '-p', '-c', `1-${cpus - 1}`, String(process.pid)], { stdio: 'ignore' });

const server = await startPageServer();
if (pinned) execFileSync('taskset', ['-a', '-p', '-c', '0', String(server.server.proc.pid)], { stdio: 'ignore' });
const browser = await launchBrowser();
const sessions = grpcService(server.server.address);

async function photonsTotal() {
  const text = await (await fetch(`${server.base}/metrics`)).text();
  return Number(/^lightscope_photons_total (\S+)$/m.exec(text)[1]);
}
async function photonRate() {
  const [n0, t0] = [await photonsTotal(), performance.now()];
  await sleep(seconds * 1000);
  return ((await photonsTotal()) - n0) / ((performance.now() - t0) / 1000);
}
const imageData = (page) => page.evaluate(() => ({ ...document.getElementById('image').dataset }));
const firstFrame = (page) => waitFor('the first frame', async () => (await imageData(page)).firstFrameMs, 120000);

async function openLive(viewport) {
  const page = await openPage(browser, server.base + '/', viewport);
  await firstFrame(page);
  await page.getByTestId('connection').filter({ hasText: 'live' }).waitFor({ timeout: 60000 });
  return page;
}

// Open to first frame, on fresh pages (each its own context: nothing cached in memory).
const openMs = [];
for (let i = 0; i < opens; ++i) {
  const page = await openPage(browser, server.base + '/');
  openMs.push(Number(await firstFrame(page)));
  await page.context().close();
}

// Camera drags on one page: each a horizontal drag of 5 moves across the viewport's middle. The
// page logs each image drawn (scene version, time) as it happens.
const page = await openLive();
await page.evaluate(() => {
  const image = document.getElementById('image');
  window.benchFrames = [];
  new MutationObserver(() => window.benchFrames.push({
    version: image.dataset.shownVersion, at: performance.now() })).observe(image, { attributes: true,
    attributeFilter: ['data-shown-version', 'data-first-frame-ms'] });
});
const box = await page.locator('#viewport').boundingBox();
const viewport = () => page.evaluate(() => ({ ...document.getElementById('viewport').dataset }));
const dragMs = [];
for (let i = 0; i < drags; ++i) {
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  const step = (i % 2 ? -1 : 1) * box.width * 0.02;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 5; ++k) await page.mouse.move(x + k * step, y);
  const lastMove = await page.evaluate(() => performance.now());
  await page.mouse.up();
  // The last SetCamera (the throttle's trailing call, at most 67 ms after the move) answered:
  // its scene version is the view to wait for.
  await sleep(150);
  const { camerasSent, camerasAnswered } = await waitFor('the camera calls answered', async () => {
    const v = await viewport();
    return v.camerasSent === v.camerasAnswered ? v : null;
  });
  const version = BigInt((await imageData(page)).expectedVersion);
  const drawn = await waitFor(`a frame of scene version ${version} (camera call ${camerasSent}/${camerasAnswered})`,
    () => page.evaluate(([v, after]) => window.benchFrames.find(
      (f) => f.at > after && BigInt(f.version) >= BigInt(v)), [String(version), lastMove]), 30000);
  dragMs.push(drawn.at - lastMove);
  await sleep(800); // past the page's settle time (300 ms), so that each drag starts from rest
}

// Bytes the page receives with a probe, a volume and 1,000 particles.
const id = await addReviewTools(sessions);
const cdp = await page.context().newCDPSession(page);
await cdp.send('Network.enable');
let received = 0;
cdp.on('Network.dataReceived', (e) => { received += e.encodedDataLength || e.dataLength; });
await sleep(5000); // the page's tool panels subscribe to the new tools
received = 0;
const bytesStart = performance.now();
await sleep(seconds * 1000);
const bytesPerSecond = received / ((performance.now() - bytesStart) / 1000);
await cdp.detach();
await page.context().close();

// Photons/s with no page, with `watchers` pages, and with none again, on the image alone (the
// tools off: ten pages decoding volumes and particles would be the browsers' limit on one core,
// not the server's).
for (const tool of (await sessions.call('GetSession', { session_id: id })).tools) {
  await sessions.call('RemoveTool', { session_id: id, tool_id: tool.tool_id });
}
const idleBefore = await photonRate();
const pages = [];
// Small pages (frames of 640 px), so that Chromium on its core keeps up with ten of them.
for (let i = 0; i < watchers; ++i) pages.push(await openLive({ width: 900, height: 500 }));
const watched = await photonRate();
for (const p of pages) await p.context().close();
await sleep(2000);
const idleAfter = await photonRate();
const idle = (idleBefore + idleAfter) / 2;

sessions.close();
await browser.close();
await stopPageServer(server);
console.log(JSON.stringify({
  benchmark: 'page_speed', cpus, server_on_own_cpu: pinned,
  open_to_first_frame_ms: { median: round(median(openMs)), samples: openMs.map((x) => round(x)) },
  camera_drag_to_frame_ms: { median: round(median(dragMs)), max: round(Math.max(...dragMs)), drags, goal: 100 },
  page_bytes_per_second_probe_volume_particles: Math.round(bytesPerSecond),
  photons_per_second: { idle: Math.round(idle), idle_before: Math.round(idleBefore), idle_after: Math.round(idleAfter),
                        watched: Math.round(watched), watchers, ratio: round(watched / idle, 3), goal_ratio: 0.95 },
}, null, 1));
