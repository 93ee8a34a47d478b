// Owns the gRPC-Web bridge conformance test: a browser-style client (@connectrpc/connect-web's
// gRPC-Web transport, over fetch, with code generated from proto/ by protoc-gen-es at test time)
// and raw HTTP requests against a real lightscope-server's HTTP port: unary calls and a Watch
// stream, errors in a trailers frame and trailers-only, grpc-timeout, cancellation, tokens,
// the message size limit, grpc-web-text and CORS.
//
//   scripts/npm-install.sh    # once: npm ci in tests/server/node
//   LIGHTSCOPE_SERVER=build/server/lightscope-server node --test tests/server/node/test_grpc_web_bridge.mjs
//
// Needs Debian's protoc (protobuf-compiler) for the code generation.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { requiredEnv, startServer, stopServer } from './server_process.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const protoDir = path.resolve(here, '..', '..', '..', 'proto');
const SERVER = requiredEnv('LIGHTSCOPE_SERVER');
const TOKEN = 'bridge-test-token-0123456789';
const ORIGIN = 'http://review.example:5173';

let connect, connectWeb, protobuf;
try {
  connect = await import('@connectrpc/connect');
  connectWeb = await import('@connectrpc/connect-web');
  protobuf = await import('@bufbuild/protobuf');
} catch (e) {
  throw new Error(`@connectrpc/connect-web missing in ${here}/node_modules: ` +
                  `run scripts/npm-install.sh (npm ci) first (${e.message})`);
}
const { Code, ConnectError, createClient } = connect;

// Generates the lightscope.v1 code with protoc-gen-es into a folder under this one (so that its
// imports of @bufbuild/protobuf resolve to node_modules here) and imports it.
function generateApi(out) {
  const protos = readdirSync(path.join(protoDir, 'lightscope', 'v1'))
    .filter((f) => f.endsWith('.proto')).map((f) => path.join(protoDir, 'lightscope', 'v1', f));
  execFileSync('protoc', [
    `--plugin=protoc-gen-es=${path.join(here, 'node_modules', '.bin', 'protoc-gen-es')}`,
    `--es_out=${out}`, '--es_opt=target=js,import_extension=js', `-I${protoDir}`, ...protos,
  ], { stdio: ['ignore', 'pipe', 'pipe'] });
  const load = (name) => import(pathToFileURL(path.join(out, 'lightscope', 'v1', name)).href);
  return Promise.all([load('sessions_pb.js'), load('scenes_pb.js'), load('events_pb.js')]);
}

let tmp, gen, server, base, sessionsApi, scenesApi, eventsApi, demoSession;

function clients(headers = { authorization: `Bearer ${TOKEN}` }) {
  const transport = connectWeb.createGrpcWebTransport({
    baseUrl: base, useBinaryFormat: true,
    interceptors: [(next) => (req) => {
      for (const [k, v] of Object.entries(headers)) req.header.set(k, v);
      return next(req);
    }],
  });
  return { sessions: createClient(sessionsApi.SessionService, transport),
           scenes: createClient(scenesApi.SceneService, transport) };
}

async function metric(name) {
  const text = await (await fetch(`${base}/metrics`)).text();
  const line = text.split('\n').find((l) => l.startsWith(`${name} `));
  assert.ok(line, `${name} in /metrics`);
  return Number(line.split(' ')[1]);
}

async function rejectsWith(promise, code, pattern) {
  await assert.rejects(promise, (e) => {
    assert.ok(e instanceof ConnectError, `a ConnectError, got ${e}`);
    assert.equal(Code[e.code], Code[code], `code of "${e.rawMessage}"`);
    if (pattern) assert.match(e.rawMessage, pattern);
    return true;
  });
}

// A raw gRPC-Web request: one frame holding `message` (bytes), the given content type.
function grpcWebBody(message) {
  const frame = Buffer.alloc(5 + message.length);
  frame.writeUInt32BE(message.length, 1);
  Buffer.from(message).copy(frame, 5);
  return frame;
}

// The frames of a gRPC-Web response body: [{flag, payload}].
function frames(body) {
  const out = [];
  for (let at = 0; at < body.length;) {
    const length = body.readUInt32BE(at + 1);
    out.push({ flag: body[at], payload: body.subarray(at + 5, at + 5 + length) });
    at += 5 + length;
  }
  return out;
}

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'lightscope-bridgetest-'));
  gen = mkdtempSync(path.join(here, '.gen-'));
  [sessionsApi, scenesApi, eventsApi] = await generateApi(gen);
  const tokens = path.join(tmp, 'tokens.txt');
  writeFileSync(tokens, `# test token\n${TOKEN}\n`);
  server = await startServer(SERVER, path.join(tmp, 'data'), {
    http: true, args: ['--demo', '--token-file', tokens, '--cors-origin', ORIGIN],
  });
  base = `http://127.0.0.1:${server.httpPort}`;
  demoSession = /session (\S+) rendering/.exec(server.log())[1];
});

after(async () => {
  const code = server ? await stopServer(server) : 0;
  if (gen) rmSync(gen, { recursive: true, force: true });
  if (tmp) rmSync(tmp, { recursive: true, force: true });
  assert.equal(code, 0, 'lightscope-server exit code after SIGTERM');
});

test('unary calls through the bridge answer as over native gRPC', async () => {
  const { sessions, scenes } = clients();
  const list = await sessions.listSessions({});
  assert.deepEqual(list.sessions.map((s) => s.sessionId), [demoSession]);
  const info = await sessions.getSession({ sessionId: demoSession });
  assert.equal(info.sessionId, demoSession);
  assert.equal(info.settings.width, 512);
  const stored = await scenes.listScenes({});
  assert.equal(stored.scenes.length, 1);
  assert.equal(stored.scenes[0].sceneId, info.sceneId);
  assert.ok(stored.scenes[0].triangles > 0);
});

test('ValidateSelection answers as the tools would, with the position of a mistake', async () => {
  const { sessions } = clients();
  const good = await sessions.validateSelection({ sessionId: demoSession,
                                                  selection: { expression: 'L<area_light> S+ D' } });
  assert.deepEqual([good.valid, good.eventAtoms], [true, 3]);
  const bad = await sessions.validateSelection({ sessionId: demoSession,
                                                 selection: { expression: 'L (S D' } });
  assert.equal(bad.valid, false);
  assert.equal(bad.position, 2);
  assert.match(bad.message, /unclosed '\(' at position 2/);
  const unknown = await sessions.validateSelection({ sessionId: demoSession,
                                                     selection: { expression: 'L<sun> D' } });
  assert.match(unknown.message, /no light named 'sun'/);
});

test('a Watch stream through the bridge delivers progress and frames as the session refines',
     async () => {
  const { sessions } = clients();
  const abort = new AbortController();
  const iterations = [];
  let frame;
  for await (const event of sessions.watch(
      { sessionId: demoSession, progress: true,
        frames: { kind: eventsApi.FrameKind.BEAUTY, encoding: eventsApi.FrameEncoding.PNG,
                  maxWidth: 64, maxHeight: 64 } },
      { signal: abort.signal })) {
    if (event.event.case === 'progress') iterations.push(Number(event.event.value.iteration));
    if (event.event.case === 'frame') frame = event.event.value;
    if (iterations.length >= 3 && frame) break;
  }
  abort.abort(); // as a closing page does (leaving the loop alone may keep the socket open)
  for (let i = 1; i < iterations.length; ++i) assert.ok(iterations[i] >= iterations[i - 1]);
  assert.ok(iterations.at(-1) > iterations[0], `iterations advance: ${iterations}`);
  assert.equal(frame.width, 64);
  assert.equal(frame.encoding, eventsApi.FrameEncoding.PNG); // enums arrive typed
  assert.deepEqual([...frame.data.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]); // PNG signature
});

test('errors come trailers-only before any message, in a trailers frame after messages',
     async () => {
  const { sessions } = clients();
  await rejectsWith(sessions.getSession({ sessionId: 'no-such-session' }), Code.NotFound);
  await rejectsWith(sessions.watch({ sessionId: 'no-such-session', progress: true })
    [Symbol.asyncIterator]().next(), Code.NotFound);

  // Raw: a trailers-only answer has grpc-status in the HTTP headers and an empty body.
  const ref = protobuf.toBinary(sessionsApi.SessionRefSchema,
                                protobuf.create(sessionsApi.SessionRefSchema,
                                                { sessionId: 'no-such-session' }));
  const raw = await fetch(`${base}/lightscope.v1.SessionService/GetSession`, {
    method: 'POST', body: grpcWebBody(ref),
    headers: { 'content-type': 'application/grpc-web+proto', authorization: `Bearer ${TOKEN}` },
  });
  assert.equal(raw.status, 200);
  assert.equal(raw.headers.get('grpc-status'), '5');
  assert.match(decodeURIComponent(raw.headers.get('grpc-message')), /no-such-session/);
  assert.equal((await raw.arrayBuffer()).byteLength, 0);

  // A deadline that expires mid-stream: messages first, then DEADLINE_EXCEEDED in the trailers.
  let received = 0;
  const started = Date.now();
  await rejectsWith((async () => {
    for await (const event of sessions.watch({ sessionId: demoSession, progress: true },
                                             { timeoutMs: 3000 })) {
      if (event.event.case === 'progress') ++received;
    }
  })(), Code.DeadlineExceeded);
  const took = Date.now() - started;
  assert.ok(received > 0, 'progress events before the deadline');
  assert.ok(took >= 2900 && took < 15000, `the stream ended ${took} ms after it began`);
});

test('a browser that goes away cancels its stream within 1 s', async () => {
  const { sessions } = clients();
  // Streams of the earlier tests may still be closing: start from none.
  for (const start = Date.now(); await metric('lightscope_stream_clients') > 0;) {
    assert.ok(Date.now() - start < 10000, 'earlier streams closed');
    await new Promise((r) => setTimeout(r, 50));
  }
  const before = 0;
  const abort = new AbortController();
  const stream = sessions.watch({ sessionId: demoSession, progress: true },
                                { signal: abort.signal })[Symbol.asyncIterator]();
  await stream.next();
  assert.equal(await metric('lightscope_stream_clients'), before + 1);
  abort.abort();
  const gone = Date.now();
  while (await metric('lightscope_stream_clients') > before) {
    assert.ok(Date.now() - gone < 1000, 'the stream count dropped within 1 s');
    await new Promise((r) => setTimeout(r, 20));
  }
});

test('the bearer token is checked for bridged calls as for native ones', async () => {
  await rejectsWith(clients({}).sessions.listSessions({}), Code.Unauthenticated);
  await rejectsWith(clients({ authorization: 'Bearer wrong' }).sessions.listSessions({}),
                    Code.Unauthenticated);
  await rejectsWith(clients({}).sessions.watch({ sessionId: demoSession, progress: true })
    [Symbol.asyncIterator]().next(), Code.Unauthenticated);
  const ok = await clients({ authorization: `Bearer ${TOKEN}` }).sessions.listSessions({});
  assert.equal(ok.sessions.length, 1);
});

test('a message over the size limit gets RESOURCE_EXHAUSTED; the server lives on', async () => {
  const { scenes, sessions } = clients();
  const begun = await scenes.beginUpload({ files: [{ path: 'big.glb', size: 8n << 20n,
                                                    sha256: '0'.repeat(64) }] });
  const limit = Number(begun.maxPartBytes);
  await scenes.uploadPart({ uploadId: begun.uploadId, fileIndex: 0, offset: 0n,
                            data: new Uint8Array(limit) }); // at the part limit: accepted
  for (const size of [limit + (256 << 10), 4 * limit]) { // over gRPC's message limit
    await rejectsWith(scenes.uploadPart({ uploadId: begun.uploadId, fileIndex: 0, offset: 0n,
                                          data: new Uint8Array(size) }),
                      Code.ResourceExhausted);
  }
  assert.equal((await sessions.listSessions({})).sessions.length, 1);
});

test('grpc-web-text: base64 request and response bodies', async () => {
  const request = protobuf.toBinary(sessionsApi.SessionRefSchema,
                                    protobuf.create(sessionsApi.SessionRefSchema,
                                                    { sessionId: demoSession }));
  const res = await fetch(`${base}/lightscope.v1.SessionService/GetSession`, {
    method: 'POST', body: grpcWebBody(request).toString('base64'),
    headers: { 'content-type': 'application/grpc-web-text', authorization: `Bearer ${TOKEN}` },
  });
  assert.equal(res.status, 200);
  assert.match(res.headers.get('content-type'), /^application\/grpc-web-text/);
  const text = await res.text();
  // Each frame is its own padded base64 piece.
  const pieces = text.match(/[A-Za-z0-9+/]+=*/g);
  const body = Buffer.concat(pieces.map((p) => Buffer.from(p, 'base64')));
  const [data, trailers] = frames(body);
  assert.equal(data.flag, 0);
  const info = protobuf.fromBinary(sessionsApi.SessionInfoSchema, data.payload);
  assert.equal(info.sessionId, demoSession);
  assert.equal(trailers.flag, 0x80);
  assert.match(trailers.payload.toString(), /^grpc-status:0\r\n/);
});

test('CORS: the allowed origin gets its preflight answered, others do not', async () => {
  const preflight = (origin) => fetch(`${base}/lightscope.v1.SessionService/ListSessions`, {
    method: 'OPTIONS',
    headers: { origin, 'access-control-request-method': 'POST',
               'access-control-request-headers': 'content-type,x-grpc-web,authorization' },
  });
  const allowed = await preflight(ORIGIN);
  assert.equal(allowed.status, 204);
  assert.equal(allowed.headers.get('access-control-allow-origin'), ORIGIN);
  assert.match(allowed.headers.get('access-control-allow-headers'), /authorization/);
  assert.match(allowed.headers.get('access-control-allow-methods'), /POST/);
  const other = await preflight('http://elsewhere.example');
  assert.equal(other.status, 403);
  assert.equal(other.headers.get('access-control-allow-origin'), null);

  const { sessions } = clients({ authorization: `Bearer ${TOKEN}`, origin: ORIGIN });
  assert.equal((await sessions.listSessions({})).sessions.length, 1);
});
