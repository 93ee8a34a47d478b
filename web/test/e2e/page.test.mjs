// Owns the browser end-to-end test of the page: Debian's Chromium (headless, via playwright-core)
// against a real lightscope-server (--demo, free loopback ports, --web-root web/dist, a scratch
// data folder). It checks that the page opens the demo session and the image is not black and
// refines, the iteration counter rises, a bad light-path expression shows the server's message
// at its position, a placed probe lists light paths with shares in (0, 100] % and shows a lit
// cube map, the URL carries the state and a reload restores it, and a second page on the
// session sees the probe; a page opened on the session id alone draws the probe and volume box
// another page added, where that page drew them (the overlays' data-drawn-*), and follows the
// tools another client (gRPC) removes, adds and moves later.
//
//   npm --prefix web run build
//   LIGHTSCOPE_SERVER=build-test/server/lightscope-server node --test web/test/e2e/page.test.mjs
//
// CHROMIUM overrides /usr/bin/chromium; screenshots go to web/test-results/. The tools the
// page added later (volumes, emitters, the token login) are in tools.test.mjs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import {
  drawnFraction, grpcService, imageStats, launchBrowser, openPage as open, overlayPixels, shots,
  startPageServer, stopPageServer, waitFor,
} from './harness.mjs';

let pageServer, browser, base;

before(async () => {
  pageServer = await startPageServer();
  base = pageServer.base;
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopPageServer(pageServer);
});

const openPage = (url) => open(browser, url);

const iterations = async (page) =>
  Number((await page.getByTestId('iterations').textContent()).match(/\d+/)?.[0] ?? -1);

let sessionUrl;

test('the page opens the demo session; the image is not black and refines', async () => {
  const page = await openPage(`${base}/`);
  await page.getByTestId('connection').filter({ hasText: 'live' }).waitFor({ timeout: 20000 });
  const first = await iterations(page).then(async () => waitFor('a first iteration', async () => {
    const n = await iterations(page);
    return n >= 1 ? n : 0;
  }));
  // The first frames of a pass may still be dark; wait for a lit one.
  const stats1 = await waitFor('a lit frame', async () => {
    const s = await imageStats(page);
    return s.width > 0 && s.mean > 8 ? s : null;
  });
  assert.ok(stats1.mean > 8, `the image is not black (mean ${stats1.mean.toFixed(1)})`);
  assert.ok(stats1.spread > 8, `the image has structure (spread ${stats1.spread.toFixed(1)})`);
  const later = await waitFor('more iterations', async () => {
    const n = await iterations(page);
    return n > first + 1 ? n : 0;
  });
  assert.ok(later > first, `iterations rise: ${first} -> ${later}`);
  const stats2 = await imageStats(page);
  // SPPM noise falls as it refines: the pixel spread does not grow much, the image stays lit.
  assert.ok(stats2.mean > 8 && Math.abs(stats2.mean - stats1.mean) < 40,
            `the refined image stays lit (${stats1.mean.toFixed(1)} -> ${stats2.mean.toFixed(1)})`);
  assert.match(await page.getByTestId('photon-rate').textContent(), /photons\/s$/);
  sessionUrl = page.url();
  assert.match(sessionUrl, /session=/, 'the URL names the session');
  await page.screenshot({ path: path.join(shots, 'page.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a bad light-path expression shows the server message at its position', async () => {
  const page = await openPage(sessionUrl);
  const field = page.getByTestId('image-selection-lpe');
  await field.fill('L (S D');
  const message = page.getByTestId('image-selection').getByTestId('lpe-message');
  await message.filter({ hasText: 'unclosed' }).waitFor({ timeout: 10000 });
  assert.match(await message.textContent(), /unclosed '\('.*position 2/s);
  assert.equal(await message.getAttribute('data-position'), '2');
  assert.match(await field.getAttribute('class'), /invalid/);
  await field.fill('L .* S D');
  await message.filter({ hasText: '✓' }).waitFor({ timeout: 10000 });
  assert.match(await message.textContent(), /Enter applies it/);
  await field.fill(''); // typed, never applied: the session's image keeps all light
  await page.waitForFunction(() => !document.querySelector(
    '[data-testid="image-selection"] [data-testid="lpe-message"]').textContent.includes('✓'),
  null, { timeout: 10000 });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a probe placed on the floor lists light paths; the URL restores it; a second page sees it',
     async () => {
  const page = await openPage(sessionUrl);
  await page.locator('#viewport[data-scene="loaded"]').waitFor({ timeout: 30000 });
  await page.getByTestId('place-sphere').click();
  const box = await page.locator('#viewport').boundingBox();
  // The demo's floor, in front of the glass sphere's caustic.
  await page.mouse.click(box.x + box.width * 0.42, box.y + box.height * 0.88);
  const entry = page.getByTestId('light-paths').locator('li').first();
  await entry.waitFor({ timeout: 45000 });
  const shares = await page.getByTestId('light-paths').locator('li')
    .evaluateAll((items) => items.map((li) => Number(li.dataset.share)));
  assert.ok(shares.length >= 1);
  for (const s of shares) assert.ok(s > 0 && s <= 1, `share ${s} in (0, 1]`);
  const texts = await page.getByTestId('light-paths').locator('.share').allTextContents();
  for (const t of texts) {
    const percent = Number(t.replace(/\s*%$/, ''));
    assert.ok(/%$/.test(t) && percent > 0 && percent <= 100, `"${t}" is a percentage in (0, 100]`);
  }
  assert.match(await entry.textContent(), /→ probe$/);
  // Its cube map (a 4 x 3 cross of faces of at least 8 texels): the light it gathers shows.
  const cube = await page.getByTestId('probe-cube').evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 4) lit += d[i + 3] && d[i] + d[i + 1] + d[i + 2] > 30 ? 1 : 0;
    return { width: c.width, height: c.height, lit };
  });
  assert.ok(cube.width >= 32 && cube.height * 4 === cube.width * 3 && cube.lit > 0,
            `the cube map cross shows light (${JSON.stringify(cube)})`);
  await page.getByTestId('light-paths').locator('li').first().hover();
  await page.screenshot({ path: path.join(shots, 'probe.png') });

  // The URL carries the selected probe and its definition; a reload restores both.
  const url = new URL(page.url());
  const tool = url.searchParams.get('tool');
  assert.ok(tool, `the URL names the selected tool: ${url}`);
  assert.ok(url.searchParams.get(`t${tool}`), 'the URL carries the probe definition');
  await page.reload();
  await page.locator(`[data-testid="probe-list"] li.selected[data-tool="${tool}"]`).waitFor({ timeout: 20000 });
  await page.getByTestId('light-paths').locator('li').first().waitFor({ timeout: 30000 });
  assert.match(await page.locator(`[data-tool="${tool}"]`).textContent(), /sphere/);

  // A second page on the same session, without the first one's state, sees the probe.
  const second = await openPage(`${base}/?session=${url.searchParams.get('session')}`);
  await second.locator(`[data-testid="probe-list"] li[data-tool="${tool}"]`).waitFor({ timeout: 20000 });
  assert.deepEqual(page.errors, []);
  assert.deepEqual(second.errors, []);
  await second.close();
  await page.close();
});

// Where a page's overlays draw its tools: {probes, volumes} by id, each {centre, scale}.
const drawn = (page) => page.evaluate(() => {
  const d = document.getElementById('viewport').dataset;
  return { probes: JSON.parse(d.drawnProbes ?? '{}'), volumes: JSON.parse(d.drawnVolumes ?? '{}') };
});
// The same place and size within float32 rounding (the server keeps definitions as float32).
const near = (a, b) => a && b && [...a.centre, ...a.scale]
  .every((v, i) => Math.abs(v - [...b.centre, ...b.scale][i]) < 1e-5);

test('a page opened on the session id alone draws the tools of others where they are, and follows them',
     async () => {
  const sessionId = new URL(sessionUrl).searchParams.get('session');
  const a = await openPage(`${base}/?session=${sessionId}`);
  await a.locator('#viewport[data-scene="loaded"]').waitFor({ timeout: 30000 });
  // Page A places a sphere probe on the floor and adds a volume box (each is selected once added).
  await a.getByTestId('place-sphere').click();
  const box = await a.locator('#viewport').boundingBox();
  await a.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.85);
  const selected = async () => Number(new URL(a.url()).searchParams.get('tool'));
  const probeId = await waitFor('the placed probe selected', async () => {
    const id = await selected();
    return id && (await drawn(a)).probes[id] ? id : 0;
  });
  await a.getByTestId('add-volume').click();
  const volumeId = await waitFor('the volume selected', async () => {
    const id = await selected();
    return id !== probeId && (await drawn(a)).volumes[id] ? id : 0;
  });
  const seen = await drawn(a);
  assert.deepEqual(a.errors, []);
  await a.close();  // two pages of software WebGL (one ray-marching a box) are slow on a loaded machine

  // Page B: the session id alone, no tool state in its URL.
  const b = await openPage(`${base}/?session=${sessionId}`);
  await waitFor('page B drawing A\'s probe and box where A drew them', async () => {
    const d = await drawn(b);
    return near(d.probes[probeId], seen.probes[probeId]) && near(d.volumes[volumeId], seen.volumes[volumeId]);
  }, 60000);
  await b.locator(`[data-testid="volume-list"] li[data-tool="${volumeId}"]`).filter({ hasText: '64³' })
    .waitFor({ timeout: 60000 });
  await b.locator(`[data-testid="probe-list"] li[data-tool="${probeId}"]`).filter({ hasText: 'sphere' })
    .waitFor({ timeout: 60000 });
  const inside = [0.35, 0.35, 0.65, 0.65];  // the box is the scene's bounds: it covers the middle
  await waitFor('page B drawing the box\'s grid',
                async () => drawnFraction(await overlayPixels(b, inside)) > 0.5, 60000);
  await b.screenshot({ path: path.join(shots, 'shared-tools.png') });

  // Another client removes the box, adds a disc probe and moves A's sphere: B follows.
  const sessions = grpcService(pageServer.server.address);
  try {
    await sessions.call('RemoveTool', { session_id: sessionId, tool_id: volumeId });
    const [x, y, z] = seen.probes[probeId].centre;
    const radius = seen.probes[probeId].scale[0];
    const disc = await sessions.call('AddProbe', { session_id: sessionId, probe: { disc: {
      centre: { x: x + 0.2, y, z }, normal: { x: 0, y: 1, z: 0 }, radius } } });
    const moved = { x, y: y + 0.1, z };
    await sessions.call('UpdateProbe', { session_id: sessionId, tool_id: probeId,
                                         probe: { sphere: { centre: moved, radius } } });
    const scale = [radius, radius, radius];
    await waitFor('page B drawing the added disc and the moved sphere, and no box', async () => {
      const d = await drawn(b);
      return near(d.probes[disc.tool_id], { centre: [x + 0.2, y, z], scale }) &&
             near(d.probes[probeId], { centre: [moved.x, moved.y, moved.z], scale }) && !d.volumes[volumeId];
    }, 60000);
    await sessions.call('RemoveTool', { session_id: sessionId, tool_id: disc.tool_id });
  } finally {
    sessions.close();
  }
  assert.deepEqual(b.errors, []);
  await b.close();
});
