// Owns the benchmark of what the page receives: a real lightscope-server (--demo, one thread,
// see test/e2e/harness.mjs) with a sphere probe, a 64³ volume and an emitter of 1,000 particles,
// and one Watch subscribed as the page subscribes (PNG frames at the render size, probes with
// plot and cube map at 4 Hz, light paths at 2 Hz, volumes at 2 Hz, particles at 10 Hz,
// progress). Counts the bytes of each event kind from when 1,000 particles are alive, for
// SECONDS (default 60), and prints JSON: bytes per second, per event and events, by kind.
//
//   scripts/npm-install.sh && LIGHTSCOPE_SERVER=build-test/server/lightscope-server \
//     node web/bench/stream-bytes.mjs [SECONDS]
//
// Rates follow the photon passes (one per event at most for volumes and particles), so the
// bytes per event are the figures that carry over between machines.
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { grpcService, startPageServer, stopPageServer } from '../test/e2e/harness.mjs';
import { addReviewTools } from './review-tools.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const require = createRequire(path.join(root, 'tests', 'server', 'node', 'package.json'));
const grpc = require('@grpc/grpc-js');
const loader = require('@grpc/proto-loader');
const seconds = Number(process.argv[2] ?? 60);

const server = await startPageServer();
const sessions = grpcService(server.server.address);
const id = await addReviewTools(sessions);

// The Watch with a pass-through deserializer, so that each event's wire size is known.
const watch = grpc.loadPackageDefinition(loader.loadSync(['lightscope/v1/sessions.proto'], {
  includeDirs: [path.join(root, 'proto')], keepCase: true, longs: Number, enums: String, defaults: true,
  oneofs: true })).lightscope.v1.SessionService.service.Watch;
const client = new grpc.Client(server.server.address, grpc.credentials.createInsecure());
const request = { session_id: id, progress: true, frames: { max_width: 512, max_height: 512 },
                  probes: { plot: true, cube_map: true, max_rate_hz: 4 }, light_paths: { max_rate_hz: 2 },
                  volumes: { max_rate_hz: 2 }, particles: { max_rate_hz: 10 } };
const bytes = {}, events = {};
let start = 0;
const call = client.makeServerStreamRequest(watch.path, watch.requestSerialize, (b) => b, request);
call.on('data', (wire) => {
  const e = watch.responseDeserialize(wire);
  if (!start && e.event === 'particles' && e.particles.particles.length >= 1000) start = Date.now();
  if (!start) return;
  bytes[e.event] = (bytes[e.event] ?? 0) + wire.length;
  events[e.event] = (events[e.event] ?? 0) + 1;
});
call.on('error', () => {});
const deadline = Date.now() + 600000;
while (!start && Date.now() < deadline) await new Promise((r) => setTimeout(r, 200));
await new Promise((r) => setTimeout(r, seconds * 1000));
const elapsed = (Date.now() - start) / 1000;
call.cancel();
client.close();
sessions.close();
await stopPageServer(server);
const total = Object.values(bytes).reduce((a, b) => a + b, 0);
console.log(JSON.stringify({
  benchmark: 'page_stream_bytes', seconds: Number(elapsed.toFixed(1)), bytes_per_second: Math.round(total / elapsed),
  by_event: Object.fromEntries(Object.keys(bytes).map((k) => [k, {
    bytes_per_second: Math.round(bytes[k] / elapsed), bytes_per_event: Math.round(bytes[k] / events[k]), events: events[k] }])),
}, null, 1));
