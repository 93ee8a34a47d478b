// Owns the page benchmark's camera drags (see page-speed.mjs): DRAGS horizontal drags of 5 moves
// across the viewport's middle, each timed from its last pointer move to the first image of the
// new view drawn, and where that time goes. Marks, all on the page's clock (performance.now()):
//   input     the last pointermove's own timestamp: when the browser took the move in;
//   handled   when the page's handlers got it (Chromium hands moves over with the next frame);
//   moved     the benchmark's own mark, read once the last move is through (its first figure);
//   sent, answered   the last SetCamera (the viewport's data-camera-sent-ms/-answered-ms);
//   bytes     the last bytes of the Watch stream the browser's network stack had received when
//             the page took the frame in (Chromium's Network.dataReceived);
//   received, decoded, drawn   the frame in the page (the image's data-shown-*-ms, and when
//             data-shown-version changed).
import { waitFor } from '../test/e2e/harness.mjs';

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// The times (page clock, ms) at which the browser received bytes of the page's Watch streams.
async function watchArrivals(page) {
  const cdp = await page.context().newCDPSession(page);
  const timeOrigin = await page.evaluate(() => performance.timeOrigin);
  const watches = new Map();  // request id -> page ms minus network-clock ms
  const arrivals = [];
  cdp.on('Network.requestWillBeSent', (e) => {
    if (e.request.url.endsWith('/Watch')) watches.set(e.requestId, e.wallTime * 1000 - timeOrigin - e.timestamp * 1000);
  });
  cdp.on('Network.dataReceived', (e) => {
    const offset = watches.get(e.requestId);
    if (offset !== undefined) arrivals.push(e.timestamp * 1000 + offset);
  });
  await cdp.send('Network.enable');
  return { arrivals, detach: () => cdp.detach() };
}

export async function measureDrags(page, drags) {
  await page.evaluate(() => {
    const image = document.getElementById('image');
    window.benchFrames = [];
    new MutationObserver(() => window.benchFrames.push({
      version: image.dataset.shownVersion, drawn: performance.now(),
      received: Number(image.dataset.shownReceivedMs), decoded: Number(image.dataset.shownDecodedMs),
    })).observe(image, { attributes: true, attributeFilter: ['data-shown-version', 'data-first-frame-ms'] });
    window.benchMoves = [];
    window.addEventListener('pointermove', (e) => {
      if (e.buttons) window.benchMoves.push({ input: e.timeStamp, handled: performance.now() });
    }, { capture: true });
  });
  const network = await watchArrivals(page);
  const box = await page.locator('#viewport').boundingBox();
  const dataset = (id) => page.evaluate((id) => ({ ...document.getElementById(id).dataset }), id);
  const totals = { from_moved: [], from_input: [] };
  const steps = { input_to_handled: [], handled_to_sent: [], sent_to_answered: [], sent_to_bytes: [],
                  bytes_to_received: [], received_to_decoded: [], decoded_to_drawn: [] };
  for (let i = 0; i < drags; ++i) {
    const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
    const step = (i % 2 ? -1 : 1) * box.width * 0.02;
    await page.mouse.move(x, y);
    await page.evaluate(() => { window.benchMoves = []; });
    await page.mouse.down();
    for (let k = 1; k <= 5; ++k) await page.mouse.move(x + k * step, y);
    const moved = await page.evaluate(() => performance.now());
    await page.mouse.up();
    // Every SetCamera of the drag answered: the last one's scene version is the view to wait for.
    await sleep(150);
    const camera = await waitFor('the camera calls answered', async () => {
      const v = await dataset('viewport');
      return v.camerasSent === v.camerasAnswered ? v : null;
    });
    const version = BigInt((await dataset('image')).expectedVersion);
    const frame = await waitFor(`a frame of scene version ${version} (camera call ${camera.camerasSent})`,
      () => page.evaluate(([v, after]) => window.benchFrames.find(
        (f) => f.drawn > after && BigInt(f.version) >= BigInt(v)), [String(version), moved]), 30000);
    const { input, handled } = await page.evaluate(() => window.benchMoves.at(-1));
    const [sent, answered] = [Number(camera.cameraSentMs), Number(camera.cameraAnsweredMs)];
    const bytes = Math.max(...network.arrivals.filter((t) => t <= frame.received));
    totals.from_moved.push(frame.drawn - moved);
    totals.from_input.push(frame.drawn - input);
    steps.input_to_handled.push(handled - input);
    steps.handled_to_sent.push(sent - handled);
    steps.sent_to_answered.push(answered - sent);
    steps.sent_to_bytes.push(bytes - sent);
    steps.bytes_to_received.push(frame.received - bytes);
    steps.received_to_decoded.push(frame.decoded - frame.received);
    steps.decoded_to_drawn.push(frame.drawn - frame.decoded);
    await sleep(800); // past the page's settle time (300 ms), so that each drag starts from rest
  }
  await network.detach();
  return { totals, steps };
}
