// Owns the browser end-to-end test of the page's volume, particle, hover and token features,
// in Debian's Chromium against a real lightscope-server (see harness.mjs), each checked against
// the server through an independent gRPC client:
// - "+ volume box" draws the streamed grid inside the box, with its legend in W/(m² sr m); with
//   the session paused, the page's total (from the LOG8 stream) is ExportVolume's (float32)
//   within 2 %, and a page opened from the link lists and draws the same box; seen from behind
//   the back wall, the wall hides it;
// - hovering a luminance false-colour image shows the value of the HALF frame (the same
//   session, paused) at that pixel, within 1 % (3 digits shown);
// - an emitter's particles move: each step by at most the emitter's speed, and the overlay
//   changes between states;
// - a scene file given to the page's upload field is uploaded and opens in a new session;
// - on a server with --token-file, no token and a wrong token each show the login with a clear
//   reason, the right one connects, and a ?token= link keeps it out of the address.
//
//   npm --prefix web run build && scripts/npm-install.sh
//   LIGHTSCOPE_SERVER=build-test/server/lightscope-server node --test web/test/e2e/tools.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import {
  dataOf, drawnFraction, grpcService, halfValues, launchBrowser, meanDifference, openPage,
  overlayPixels, pauseSettled, shots, startPageServer, stopPageServer, waitFor,
} from './harness.mjs';

let pageServer, browser, sessions, page, sessionId;

before(async () => {
  pageServer = await startPageServer();
  browser = await launchBrowser();
  sessions = grpcService(pageServer.server.address);
});

after(async () => {
  sessions?.close();
  await browser?.close();
  await stopPageServer(pageServer);
});

const luminance = (r, g, b) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

async function openLoaded(url) {
  const p = await openPage(browser, url);
  await p.locator('#viewport[data-scene="loaded"]').waitFor({ timeout: 30000 });
  await p.getByTestId('connection').filter({ hasText: 'live' }).waitFor({ timeout: 30000 });
  return p;
}

test('a volume box draws its grid in the box; its total is ExportVolume\'s', async () => {
  page = await openLoaded(`${pageServer.base}/`);
  sessionId = new URL(page.url()).searchParams.get('session');
  const inside = [0.35, 0.35, 0.65, 0.65];  // the box is the scene's bounds: it covers the middle
  const empty = await overlayPixels(page, inside);
  await page.getByTestId('add-volume').click();
  const totals = () => dataOf(page, 'volume-totals');
  await waitFor('a streamed grid', async () => (await totals())?.scattered, 60000);
  const drawn = await waitFor('the grid drawn in the box', async () => {
    const now = await overlayPixels(page, inside);
    return drawnFraction(now) > 0.5 ? now : null;
  });
  assert.ok(drawnFraction(empty) < 0.05, `nothing was drawn there before (${drawnFraction(empty)})`);
  assert.ok(meanDifference(empty, drawn) > 10, 'the overlay changed inside the box');
  assert.match(await page.getByTestId('volume-legend-unit').textContent(), /W\/\(m² sr m\)/);
  await page.screenshot({ path: path.join(shots, 'volume.png') });

  // Paused, the page and ExportVolume hold the same pass: LOG8 codes are 1/16 stop apart
  // (±2.2 % per voxel at worst), so the sums agree far better than 2 %.
  const toolId = Number(await page.getByTestId('volume-list').locator('li[data-tool]').first().getAttribute('data-tool'));
  await pauseSettled(sessions, sessionId);
  const exported = await sessions.call('ExportVolume', { session_id: sessionId, tool_id: toolId });
  await waitFor('the page showing the paused pass',
                async () => Number((await totals()).iteration) === exported.iteration, 30000);
  const n = exported.resolution, h = exported.half_extent;
  const radiance = new Float32Array(exported.radiance.buffer.slice(
    exported.radiance.byteOffset, exported.radiance.byteOffset + exported.radiance.length));
  assert.equal(radiance.length, 3 * n ** 3);
  let sum = 0;
  for (let i = 0; i < radiance.length; i += 3) sum += luminance(radiance[i], radiance[i + 1], radiance[i + 2]);
  const expected = sum * 4 * Math.PI * (8 * h.x * h.y * h.z) / n ** 3;
  const shown = Number((await totals()).scattered);
  assert.ok(expected > 0, 'the volume gathered light');
  assert.ok(Math.abs(shown - expected) <= 0.02 * expected,
            `page total ${shown} W vs ExportVolume ${expected} W (iteration ${exported.iteration})`);

  // The link carries the box: a page opened from it (in place of this one: two pages of
  // software WebGL are slow on a loaded machine) lists it with its resolution and draws it.
  const link = page.url();
  assert.deepEqual(page.errors, []);
  await page.close();
  page = await openLoaded(link);
  await page.locator(`[data-testid="volume-list"] li[data-tool="${toolId}"]`)
    .filter({ hasText: '64³' }).waitFor({ timeout: 30000 });
  await waitFor('the linked page drawing the box', async () => drawnFraction(await overlayPixels(page, inside)) > 0.5);
  await sessions.call('ResumeSession', { session_id: sessionId });

  // Fewer voxels change the volume in place (UpdateVolume): the same id, on the page and the
  // server, and the grids that follow are of the new resolution.
  await page.getByTestId('volume-resolution').selectOption('32');
  await page.locator(`[data-testid="volume-list"] li[data-tool="${toolId}"]`)
    .filter({ hasText: '32³' }).waitFor({ timeout: 30000 });
  const { tools } = await sessions.call('GetSession', { session_id: sessionId });
  const volumes = tools.filter((t) => t.kind === 'TOOL_KIND_VOLUME');
  assert.deepEqual(volumes.map((t) => [t.tool_id, t.volume.resolution]), [[toolId, 32]]);
  await waitFor('a 32³ grid streamed', async () => (await totals())?.resolution === '32', 60000);
});

test('the scene\'s surfaces hide the part of a volume behind them', async () => {
  // The same view mirrored through the room's centre: from behind the back wall, looking in.
  // The box is the scene's bounds, so the wall hides all of it, though the box's outline and
  // its grid lie inside the view.
  const { camera } = await sessions.call('GetSession', { session_id: sessionId });
  const scenes = grpcService(pageServer.server.address, 'SceneService');
  const { sessions: [info] } = await sessions.call('ListSessions', {});
  const { bounds_min: lo, bounds_max: hi } = await scenes.call('GetScene', { scene_id: info.scene_id });
  scenes.close();
  const centre = { x: (lo.x + hi.x) / 2, y: (lo.y + hi.y) / 2, z: (lo.z + hi.z) / 2 };
  const mirrored = Object.fromEntries(['x', 'y', 'z'].map((k) => [k, 2 * centre[k] - camera.position[k]]));
  const forward = Object.fromEntries(['x', 'y', 'z'].map((k) => [k, -camera.forward[k]]));
  const aside = [0.6, 0.6, 0.85, 0.85];  // inside the box, clear of the gizmo at its centre
  await sessions.call('SetCamera', { session_id: sessionId, camera: { ...camera, position: mirrored, forward } });
  let drawn = 1;
  await waitFor('the wall hiding the volume', async () => {
    drawn = drawnFraction(await overlayPixels(page, aside));
    return drawn < 0.05;
  }).catch((e) => { throw new Error(`${e.message}: ${drawn} of the region drawn`); })
    .finally(() => page.screenshot({ path: path.join(shots, 'volume-behind-wall.png') }));
  await sessions.call('SetCamera', { session_id: sessionId, camera });
  await waitFor('the volume drawn again from the front', async () =>
    drawnFraction(await overlayPixels(page, aside)) > 0.5);
});

test('hovering a luminance image shows the HALF frame\'s value at that pixel', async () => {
  await pauseSettled(sessions, sessionId);  // the page's frames and the test's: the same pass
  await page.getByTestId('false-colour').check();
  await page.getByTestId('quantity').selectOption('luminance');
  await page.getByTestId('legend').waitFor({ state: 'visible', timeout: 30000 });
  await page.getByTestId('legend-unit').filter({ hasText: 'cd/m²' }).waitFor({ timeout: 30000 });
  const box = await page.locator('#viewport').boundingBox();
  const u = 0.42, v = 0.88;  // the lit floor
  const hover = page.locator('#hover');
  const text = await waitFor('a value from the float image', async () => {
    await page.mouse.move(box.x + box.width * u + 1, box.y + box.height * v);
    await page.mouse.move(box.x + box.width * u, box.y + box.height * v);
    return (await hover.getAttribute('data-source')) === 'float' ? hover.textContent() : null;
  });
  const shown = Number(text.match(/([\d.e+-]+) cd\/m²/)?.[1]);
  const side = await page.evaluate(() => Math.max(document.getElementById('image').width,
                                                  document.getElementById('image').height));
  const frame = await new Promise((resolve, reject) => {
    const call = sessions.stream('Watch', { session_id: sessionId, frames: {
      kind: 'FRAME_KIND_BEAUTY', encoding: 'FRAME_ENCODING_HALF', max_width: side, max_height: side } });
    call.on('data', (e) => { if (e.frame) { resolve(e.frame); call.cancel(); } });
    call.on('error', (e) => { if (e.code !== 1) reject(e); });
  });
  const rgb = halfValues(frame.data);
  const px = Math.floor(u * frame.width), py = Math.floor(v * frame.height);
  const around = [];
  for (let y = py - 1; y <= py + 1; ++y) for (let x = px - 1; x <= px + 1; ++x) {
    const i = 3 * (y * frame.width + x);
    around.push(683 * luminance(rgb[i], rgb[i + 1], rgb[i + 2]));
  }
  assert.ok(shown >= Math.min(...around) * 0.99 && shown <= Math.max(...around) * 1.01,
            `hover ${shown} cd/m² within the frame's ${Math.min(...around)}..${Math.max(...around)} around (${px}, ${py})`);
  await page.getByTestId('false-colour').uncheck();
  await sessions.call('ResumeSession', { session_id: sessionId });
});

test('an emitter\'s particles move, each step at most the emitter\'s speed', async () => {
  await sessions.call('ResumeSession', { session_id: sessionId });  // (also after a failure above)
  await page.getByTestId('volume-list').locator('li[data-tool] button').first().click();  // remove the box
  await page.getByTestId('place-emitter').click();
  const box = await page.locator('#viewport').boundingBox();
  await page.mouse.click(box.x + box.width * 0.42, box.y + box.height * 0.88);
  const readings = () => dataOf(page, 'emitter-readings');
  const distance = Number(await waitFor('particles seen in two states',
                                        async () => (await readings())?.stepDistance, 60000));
  const speed = Number(await page.getByTestId('emitter-speed').inputValue());
  assert.ok(distance > 0 && distance <= speed * 1.01,
            `mean step ${distance} m in (0, ${speed}] m (the emitter's speed)`);
  const { spawned, iteration } = await readings();
  const first = await overlayPixels(page);
  await waitFor('a later state', async () => Number((await readings()).iteration) > Number(iteration), 30000);
  await page.waitForTimeout(300);
  const later = await overlayPixels(page);
  assert.ok(meanDifference(first, later) > 0, 'the particles moved on screen');
  assert.ok(Number((await readings()).spawned) > Number(spawned), 'the emitter keeps spawning');
  await page.screenshot({ path: path.join(shots, 'particles.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a scene uploaded from the page opens in a new session', async () => {
  // The demo scene's file, as the server stores it (DownloadScene), uploaded again by the page.
  const scenes = grpcService(pageServer.server.address, 'SceneService');
  const { scene_id: sceneId } = await sessions.call('GetSession', { session_id: sessionId });
  const chunks = [];
  await new Promise((resolve, reject) => {
    const call = scenes.stream('DownloadScene', { scene_id: sceneId });
    call.on('data', (c) => chunks.push(c));
    call.on('end', resolve);
    call.on('error', reject);
  });
  scenes.close();
  const file = path.join(pageServer.tmp, chunks[0].path);
  writeFileSync(file, Buffer.concat(chunks.map((c) => c.data)));
  const p = await openLoaded(`${pageServer.base}/?session=${sessionId}`);
  await p.getByTestId('upload-input').setInputFiles(file);
  await p.waitForURL((url) => url.searchParams.get('session') !== sessionId, { timeout: 60000 });
  await p.getByTestId('connection').filter({ hasText: 'live' }).waitFor({ timeout: 60000 });
  const opened = new URL(p.url()).searchParams.get('session');
  const info = await sessions.call('GetSession', { session_id: opened });
  assert.equal(info.scene_id, sceneId, 'the same content is the same stored scene');
  assert.deepEqual(p.errors, []);
  await p.close();
  await sessions.call('CloseSession', { session_id: opened });
});

test('a server with --token-file: the login says why, a wrong token is refused, the right one works', async () => {
  const file = path.join(pageServer.tmp, 'tokens.txt');
  const token = 'page-test-token-7f3a';
  writeFileSync(file, `# the page test\n${token}\n`);
  const guarded = await startPageServer(['--token-file', file]);
  try {
    const p = await openPage(browser, `${guarded.base}/`);
    const reason = p.getByTestId('token-reason');
    await reason.filter({ hasText: 'needs an access token' }).waitFor({ timeout: 20000 });
    assert.match(await reason.textContent(), /unauthenticated/);
    await p.getByTestId('token-input').fill('not-the-token');
    await p.getByTestId('token-use').click();
    await reason.filter({ hasText: 'refused' }).waitFor({ timeout: 20000 });
    await p.getByTestId('token-input').fill(` Bearer ${token} `);
    await p.getByTestId('token-use').click();
    await p.getByTestId('connection').filter({ hasText: 'live' }).waitFor({ timeout: 20000 });
    assert.equal(await p.evaluate(() => sessionStorage.getItem('lightscope-token')), token);
    await p.screenshot({ path: path.join(shots, 'token.png') });
    await p.close();

    const linked = await openPage(browser, `${guarded.base}/?token=${token}`);
    await linked.getByTestId('connection').filter({ hasText: 'live' }).waitFor({ timeout: 20000 });
    assert.doesNotMatch(linked.url(), /token=/, 'the token left the address');
    assert.deepEqual(linked.errors, []);
    await linked.close();
  } finally {
    await stopPageServer(guarded);
  }
});
