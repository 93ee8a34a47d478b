// Owns the benchmark of the page as a reviewer meets it, in Debian's Chromium (headless, software
// WebGL) against a real lightscope-server (--demo, one render thread; see test/e2e/harness.mjs):
//   - open to first frame: navigation start to the first image drawn (data-first-frame-ms),
//     for OPENS fresh pages (default 5);
//   - camera drag to frame: from the last pointer move of a drag to the first image of that view
//     drawn (data-shown-version reaching the version the last SetCamera answered; the page
//     throttles SetCamera to 15 per second and sends the last at the drag's end), DRAGS drags
//     (default 20), as first measured: from the benchmark's mark once the move is through;
//     also from the move's own timestamp, which counts the wait for the page to take the move
//     in; and each step's median over the drags (the steps' medians need not add up to the
//     total's; see camera-drags.mjs);
//   - bytes per second the page receives (Chromium's network events, all responses) with a
//     sphere probe, a 64³ volume and an emitter of 1,000 particles on, for SECONDS (default 20);
//   - the server's photons/s (lightscope_photons_total from /metrics) with 10 pages watching
//     the image, against none before and after, SECONDS each, and where the server's CPU went
//     meanwhile: cores used by each of its threads, by name (ls-scheduler renders; see README),
//     and by the kernel's memory threads, which may run on the server's core.
//     The pages watch for SECONDS before their window: in the first seconds after opening, the
//     browser still builds ten pages (scripts, WebGL, the scene's mesh) on the other core, and
//     the memory traffic of that slows the render; that window is reported too
//     (watched_while_pages_settle). Then the same with as many gRPC clients in this script
//     (direct_watchers: the pages' still-frame subscription, PNG frames of 640 px tapered, and
//     progress), for the server's own cost without ten browser pages busy on the other core.
// Prints JSON with medians. On a machine of two cores or more the server runs on CPU 0 and
// Chromium (with this script) on the others, so that the photon rates compare the server's
// own cost of watchers, not the browsers' rendering, which runs elsewhere in a deployment.
// SwiftShader (Chromium's software WebGL) pins one rendering thread to each core of the machine,
// whatever the affinity it inherits, so every Chromium thread is pinned again once the pages are
// open.
//
//   npm --prefix web run build && scripts/npm-install.sh
//   LIGHTSCOPE_SERVER=build-test/server/lightscope-server node web/bench/page-speed.mjs \
//     [--seconds S] [--drags N] [--opens N] [--watchers N]
import { execFileSync, spawnSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { parseArgs } from 'node:util';
import {
  grpcService, launchBrowser, openPage, startPageServer, stopPageServer, waitFor,
} from '../test/e2e/harness.mjs';
import { measureDrags } from './camera-drags.mjs';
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

// Every thread of Chromium's processes (this process's descendants but the server) off CPU 0.
function pinBrowserOffServer() {
  if (!pinned) return;
  const descendants = (pid) => {
    const children = spawnSync('pgrep', ['-P', String(pid)], { encoding: 'utf8' }).stdout
      .split('\n').filter(Boolean).map(Number).filter((c) => c !== server.server.proc.pid);
    return children.flatMap((c) => [c, ...descendants(c)]);
  };
  for (const pid of descendants(process.pid)) {
    spawnSync('taskset', ['-a', '-p', '-c', `1-${cpus - 1}`, String(pid)], { stdio: 'ignore' });
  }
}
const sessions = grpcService(server.server.address);

async function photonsTotal() {
  const text = await (await fetch(`${server.base}/metrics`)).text();
  return Number(/^lightscope_photons_total (\S+)$/m.exec(text)[1]);
}
// Adds the CPU seconds (user + system) of the thread whose /proc stat file is `path` to
// out[its name]; false when the thread is gone.
function addThreadSeconds(out, path, only = null) {
  let stat;
  try { stat = readFileSync(path, 'utf8'); } catch { return false; }
  const name = stat.slice(stat.indexOf('(') + 1, stat.lastIndexOf(')'));
  if (only && !only.test(name)) return true;
  const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  out[name] = (out[name] ?? 0) + (Number(fields[11]) + Number(fields[12])) / 100; // USER_HZ
  return true;
}
// CPU seconds of the server's threads, summed by thread name.
function threadSeconds() {
  const pid = server.server.proc.pid, out = {};
  for (const task of readdirSync(`/proc/${pid}/task`)) addThreadSeconds(out, `/proc/${pid}/task/${task}/stat`);
  return out;
}
// CPU seconds of the kernel's memory threads (DAMON's kdamond, kswapd, kcompactd): they run on
// any core, the server's too, and the pages' memory traffic keeps them busy (kdamond.0 took 3-4 %
// of the server's core with ten pages here, by perf record -C 0).
const kernelMemoryThread = /^(kdamond|kswapd|kcompactd)/;
function kernelMemorySeconds() {
  const out = {};
  for (const pid of readdirSync('/proc')) {
    if (/^\d+$/.test(pid)) addThreadSeconds(out, `/proc/${pid}/stat`, kernelMemoryThread);
  }
  return out;
}
const coresUsed = (before, after, dt) => Object.fromEntries(Object.entries(after)
  .map(([k, v]) => [k, round((v - (before[k] ?? 0)) / dt, 3)]).filter(([, v]) => v > 0.002));
// Photons per second over SECONDS, and the cores each server thread and each kernel memory
// thread used meanwhile (over 0.002).
async function photonRate() {
  const [n0, cpu0, kernel0, t0] = [await photonsTotal(), threadSeconds(), kernelMemorySeconds(), performance.now()];
  await sleep(seconds * 1000);
  const [n1, cpu1, kernel1] = [await photonsTotal(), threadSeconds(), kernelMemorySeconds()];
  const dt = (performance.now() - t0) / 1000;
  return { rate: (n1 - n0) / dt, cores: coresUsed(cpu0, cpu1, dt), kernel: coresUsed(kernel0, kernel1, dt) };
}
const imageData = (page) => page.evaluate(() => ({ ...document.getElementById('image').dataset }));
const firstFrame = (page) => waitFor('the first frame', async () => (await imageData(page)).firstFrameMs, 120000);

async function openLive(viewport) {
  const page = await openPage(browser, server.base + '/', viewport);
  await firstFrame(page);
  pinBrowserOffServer();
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

// Camera drags on one page.
const page = await openLive();
const drag = await measureDrags(page, drags);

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
pinBrowserOffServer();
const idleBefore = await photonRate();
const pages = [];
// Small pages (frames of 640 px), so that Chromium on its core keeps up with ten of them.
for (let i = 0; i < watchers; ++i) pages.push(await openLive({ width: 900, height: 500 }));
const settling = await photonRate();
const watched = await photonRate();
for (const p of pages) await p.context().close();
await sleep(5000); // the browser closes the pages
const idleAfter = await photonRate();
const idle = (idleBefore.rate + idleAfter.rate) / 2;
const streams = [];
for (let i = 0; i < watchers; ++i) {
  const stream = sessions.stream('Watch', { session_id: id, progress: true, frames: {
    kind: 'FRAME_KIND_BEAUTY', encoding: 'FRAME_ENCODING_PNG', max_width: 640, max_height: 640,
    taper_rate: true } });
  stream.on('data', () => {});
  stream.on('error', () => {}); // cancelled below
  streams.push(stream);
}
await sleep(3000);
const direct = await photonRate();
for (const stream of streams) stream.cancel();

sessions.close();
await browser.close();
await stopPageServer(server);
console.log(JSON.stringify({
  benchmark: 'page_speed', cpus, server_on_own_cpu: pinned,
  open_to_first_frame_ms: { median: round(median(openMs)), samples: openMs.map((x) => round(x)) },
  camera_drag_to_frame_ms: { median: round(median(drag.totals.from_moved)),
                             max: round(Math.max(...drag.totals.from_moved)), drags, goal: 100 },
  camera_drag_from_input_ms: { median: round(median(drag.totals.from_input)),
                               max: round(Math.max(...drag.totals.from_input)) },
  camera_drag_steps_median_ms: Object.fromEntries(Object.entries(drag.steps).map(([k, v]) => [k, round(median(v))])),
  page_bytes_per_second_probe_volume_particles: Math.round(bytesPerSecond),
  photons_per_second: { idle: Math.round(idle), idle_before: Math.round(idleBefore.rate),
                        idle_after: Math.round(idleAfter.rate), watched: Math.round(watched.rate), watchers,
                        ratio: round(watched.rate / idle, 3), goal_ratio: 0.95,
                        watched_while_pages_settle: Math.round(settling.rate),
                        ratio_while_pages_settle: round(settling.rate / idle, 3),
                        direct_watchers: Math.round(direct.rate), ratio_direct: round(direct.rate / idle, 3) },
  server_cores_by_thread: { idle_before: idleBefore.cores, watched_while_pages_settle: settling.cores,
                            watched: watched.cores, direct_watchers: direct.cores },
  kernel_memory_threads_cores: { idle_before: idleBefore.kernel, watched_while_pages_settle: settling.kernel,
                                 watched: watched.kernel, direct_watchers: direct.kernel },
}, null, 1));
