// Owns the Node end-to-end test of the lightscope.v1 API: an independent client on
// @grpc/grpc-js and @grpc/proto-loader (the .proto files loaded at run time, no generated code)
// against the real lightscope-server, checking the streamed half-float frame against the engine
// run by the CLI.
//
//   scripts/npm-install.sh    # once: npm ci in tests/server/node
//   LIGHTSCOPE_SERVER=build-rel/server/lightscope-server \
//   LIGHTSCOPE_CLI=build-rel/clients/cli/lightscope \
//     node --test tests/server/node/test_node_client.mjs
//
// Needs oiiotool (openimageio-tools) to read the CLI's EXR.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { requiredEnv, startServer, stopServer } from './server_process.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const protoDir = path.resolve(here, '..', '..', '..', 'proto');

let grpc, protoLoader;
try {
  grpc = await import('@grpc/grpc-js');
  protoLoader = await import('@grpc/proto-loader');
} catch (e) {
  throw new Error(`@grpc/grpc-js or @grpc/proto-loader missing in ${here}/node_modules: ` +
                  `run scripts/npm-install.sh (npm ci) first (${e.message})`);
}

const SERVER = requiredEnv('LIGHTSCOPE_SERVER');
const CLI = requiredEnv('LIGHTSCOPE_CLI');

// The same small run as the Python test.
const WIDTH = 64, HEIGHT = 64, ITERATIONS = 4, PHOTONS = 20000, SEED = 7;
const PROBE = { centre: { x: 0, y: 1, z: 0 }, radius: 0.1, resolution: 8 };
const DEADLINE_S = 30;

// binary16 -> number, by hand: sign, 5 exponent bits, 10 mantissa bits (little-endian).
function decodeHalf(buf) {
  assert.equal(buf.length % 2, 0, 'half data of odd length');
  const out = new Float64Array(buf.length / 2);
  for (let i = 0; i < out.length; ++i) {
    const h = buf.readUInt16LE(2 * i);
    const sign = h & 0x8000 ? -1 : 1, exp = (h >> 10) & 0x1f, man = h & 0x3ff;
    out[i] = exp === 0 ? sign * man * 2 ** -24                       // zero and subnormals
           : exp === 31 ? (man ? NaN : sign * Infinity)
           : sign * (1 + man / 1024) * 2 ** (exp - 15);
  }
  return out;
}

function run(cmd, args) {
  return execFileSync(cmd, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

// Every channel value of an EXR, row 0 first, as OpenImageIO rounds it to half: converting to a
// half EXR first makes --dumpdata's 9 decimals name each half exactly.
function exrHalfValues(exr, scratch) {
  const half = path.join(scratch, 'reference.half.exr');
  run('oiiotool', [exr, '-d', 'half', '-o', half]);
  const values = [];
  for (const line of run('oiiotool', ['--dumpdata', half]).split('\n')) {
    if (line.trimStart().startsWith('Pixel (')) {
      values.push(...line.split(':')[1].trim().split(/\s+/).map(Number));
    }
  }
  return values;
}

// Promise wrapper of a unary call, with a deadline.
function unary(client, method, request) {
  return new Promise((resolve, reject) => {
    client[method](request, { deadline: Date.now() + 20000 },
                   (err, res) => (err ? reject(err) : resolve(res)));
  });
}

const pkg = grpc.loadPackageDefinition(protoLoader.loadSync(
  ['lightscope/v1/scenes.proto', 'lightscope/v1/sessions.proto'],
  { includeDirs: [protoDir], keepCase: true, longs: Number, enums: String, defaults: true,
    oneofs: true },
)).lightscope.v1;

let tmp, server, scenes, sessions;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'lightscope-nodetest-'));
  server = await startServer(SERVER, path.join(tmp, 'data'));
  const creds = grpc.credentials.createInsecure();
  scenes = new pkg.SceneService(server.address, creds);
  sessions = new pkg.SessionService(server.address, creds);
});

after(async () => {
  scenes?.close();
  sessions?.close();
  const code = server ? await stopServer(server) : 0;
  if (tmp) rmSync(tmp, { recursive: true, force: true });
  assert.equal(code, 0, 'lightscope-server exit code after SIGTERM');
});

async function uploadFile(file) {
  const bytes = readFileSync(file);
  const sha256 = createHash('sha256').update(bytes).digest('hex');
  const name = path.basename(file);
  const begun = await unary(scenes, 'BeginUpload',
                            { files: [{ path: name, size: bytes.length, sha256 }] });
  assert.ok(begun.max_part_bytes > 0);
  // Parts smaller than the server allows, so that the demo scene takes several.
  const step = Math.min(begun.max_part_bytes, 128 * 1024);
  let received = 0;
  for (let offset = 0; offset < bytes.length; offset += step) {
    const part = bytes.subarray(offset, Math.min(offset + step, bytes.length));
    const r = await unary(scenes, 'UploadPart',
                          { upload_id: begun.upload_id, file_index: 0, offset, data: part });
    received = r.received_bytes;
  }
  assert.equal(received, bytes.length);
  const status = await unary(scenes, 'GetUpload', { upload_id: begun.upload_id });
  assert.deepEqual(status.files[0].received_ranges, [0, bytes.length]);
  return { info: await unary(scenes, 'CommitUpload', { upload_id: begun.upload_id }), sha256 };
}

test('Watch frames and probe updates from a session match the engine run directly', async () => {
  const scenePath = path.join(tmp, 'cornell.glb');
  run(CLI, ['demo-scene', '-o', scenePath]);
  const exr = path.join(tmp, 'render.exr');
  run(CLI, ['render', scenePath, '-W', `${WIDTH}`, '-H', `${HEIGHT}`, '-n', `${ITERATIONS}`,
            '-p', `${PHOTONS}`, '-s', `${SEED}`, '-o', exr]);

  const { info: scene, sha256 } = await uploadFile(scenePath);
  assert.equal(scene.name, 'cornell.glb');
  assert.equal(scene.files[0].sha256, sha256);
  assert.match(scene.scene_id, /^[0-9a-f]{64}$/);
  assert.deepEqual(scene.lights.map((l) => l.type), ['LIGHT_TYPE_EMISSIVE']);

  const session = await unary(sessions, 'CreateSession', {
    scene_id: scene.scene_id, start_paused: true,
    settings: { width: WIDTH, height: HEIGHT, photons_per_iteration: PHOTONS, seed: SEED,
                max_iterations: ITERATIONS },
  });
  assert.equal(session.state, 'SESSION_STATE_PAUSED');
  const sid = session.session_id;
  const tool = await unary(sessions, 'AddProbe', {
    session_id: sid,
    probe: { sphere: { centre: PROBE.centre, radius: PROBE.radius }, resolution: PROBE.resolution },
  });
  assert.equal(tool.kind, 'TOOL_KIND_PROBE');
  await unary(sessions, 'ResumeSession', { session_id: sid });

  // Read the stream until both the frame and the probe of the last iteration have come.
  const frames = [], probes = [];
  let lastFrame, lastProbe;
  await new Promise((resolve, reject) => {
    const beautyHalf = { kind: 'FRAME_KIND_BEAUTY', encoding: 'FRAME_ENCODING_HALF' };
    const call = sessions.Watch({ session_id: sid, frames: beautyHalf, probes: { cube_map: true } },
                                { deadline: Date.now() + DEADLINE_S * 1000 });
    let done = false;
    call.on('data', (event) => {
      if (event.event === 'frame') {
        frames.push(event.frame.iteration);
        lastFrame = event.frame;
      } else if (event.event === 'probe') {
        probes.push(event.probe);
        lastProbe = event.probe;
      }
      if (lastFrame?.iteration === ITERATIONS && lastProbe?.iteration === ITERATIONS && !done) {
        done = true;
        call.cancel();
        resolve();
      }
    });
    call.on('error', (e) => { if (!done) reject(e); });
    call.on('end', () => {
      if (!done) reject(new Error('Watch ended before the last iteration'));
    });
  });

  assert.deepEqual(frames, [...frames].sort((a, b) => a - b), 'frame iterations in order');
  for (const p of probes) {
    assert.equal(p.tool_id, tool.tool_id);
    assert.equal(p.photons_emitted, p.iteration * PHOTONS, 'photons counted by the probe');
  }
  const info = await unary(sessions, 'GetSession', { session_id: sid });
  assert.equal(info.state, 'SESSION_STATE_FINISHED');
  assert.equal(info.progress.iteration, ITERATIONS);

  // The frame: bit-identical to the CLI's render rounded to half. dumpdata prints 9 decimals,
  // so a tolerance of 1e-9 (far below the 2^-24 spacing of halves) means the same half.
  assert.equal(lastFrame.width, WIDTH);
  assert.equal(lastFrame.height, HEIGHT);
  assert.equal(lastFrame.kind, 'FRAME_KIND_BEAUTY');
  assert.equal(lastFrame.encoding, 'FRAME_ENCODING_HALF');
  const got = decodeHalf(lastFrame.data);
  const want = exrHalfValues(exr, tmp);
  assert.equal(got.length, WIDTH * HEIGHT * 3);
  assert.equal(want.length, got.length);
  assert.ok(Math.max(...want) > 0, 'the reference render is not black');
  const bad = [];
  want.forEach((w, i) => { if (!(Math.abs(got[i] - w) <= 1e-9)) bad.push([i, got[i], w]); });
  assert.equal(bad.length, 0, `${bad.length} of ${want.length} channels differ, first ` +
                              `[index, server, cli]: ${JSON.stringify(bad.slice(0, 5))}`);

  // The probe: the streamed half cube map is the exported float32 one to half precision
  // (|half - float| <= half an ulp: 2^-11 relative, 2^-25 absolute for subnormals).
  const exported = await unary(sessions, 'ExportProbe', { session_id: sid, tool_id: tool.tool_id });
  assert.equal(exported.iteration, ITERATIONS);
  assert.equal(exported.radiance_encoding, 'RADIANCE_ENCODING_FLOAT32');
  assert.equal(lastProbe.radiance_encoding, 'RADIANCE_ENCODING_HALF');
  const texels = 6 * PROBE.resolution ** 2 * 3;
  const streamed = decodeHalf(lastProbe.radiance);
  assert.equal(streamed.length, texels);
  assert.equal(exported.radiance.length, texels * 4);
  for (let i = 0; i < texels; ++i) {
    const f = exported.radiance.readFloatLE(4 * i);
    assert.ok(Math.abs(streamed[i] - f) <= Math.max(Math.abs(f) * 2 ** -11, 2 ** -25),
              `texel value ${i}: half ${streamed[i]} vs float ${f}`);
  }
  assert.ok(exported.total_flux.r > 0 && exported.irradiance.g > 0);
  await unary(sessions, 'CloseSession', { session_id: sid });
});

test('an enum number the API does not define is INVALID_ARGUMENT naming the field', async () => {
  const scenePath = path.join(tmp, 'enums.glb');
  run(CLI, ['demo-scene', '-o', scenePath]);
  const { info: scene } = await uploadFile(scenePath);
  const { session_id } = await unary(sessions, 'CreateSession', {
    scene_id: scene.scene_id, start_paused: true, settings: { width: 16, height: 16 },
  });
  const error = await new Promise((resolve) => {
    const call = sessions.Watch({ session_id, frames: { encoding: 17 } },
                                { deadline: Date.now() + DEADLINE_S * 1000 });
    call.on('data', () => resolve(new Error('a stream with an unknown encoding sent an event')));
    call.on('error', resolve);
  });
  assert.equal(error.code, grpc.status.INVALID_ARGUMENT, error.message);
  assert.match(error.details, /frames\.encoding: unknown value 17/);
  await unary(sessions, 'CloseSession', { session_id });
});

test('unknown sessions are NOT_FOUND and the server goes on', async () => {
  await assert.rejects(unary(sessions, 'GetSession', { session_id: 'no-such-session' }),
                       (e) => e.code === grpc.status.NOT_FOUND);
  const listed = await unary(scenes, 'ListScenes', {});
  assert.ok(Array.isArray(listed.scenes));
  assert.equal(server.proc.exitCode, null, server.log());
});
