// Owns starting and stopping a real lightscope-server process for the Node tests: free loopback
// ports, a scratch data folder, readiness on its "ready" line, SIGTERM at the end, its log.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import path from 'node:path';

export function requiredEnv(name) {
  const v = process.env[name];
  if (!v) throw new Error(`set ${name} (see the comment at the top of the test file)`);
  return path.resolve(v);
}

export function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
  });
}

// Starts `binary` with --data-dir, --listen and (when `http` is true) --http on free ports, plus
// `args`. Resolves when it prints that it is ready (rejects after 20 s or if it exits).
export async function startServer(binary, dataDir, { http = false, args = [] } = {}) {
  const port = await freePort();
  const httpPort = http ? await freePort() : 0;
  const proc = spawn(binary, ['--data-dir', dataDir, '--listen', `127.0.0.1:${port}`,
                              '--http', http ? `127.0.0.1:${httpPort}` : '', ...args],
                     { stdio: ['ignore', 'pipe', 'pipe'] });
  let log = '';
  proc.stdout.on('data', (d) => { log += d; });
  proc.stderr.on('data', (d) => { log += d; });
  await new Promise((resolve, reject) => {
    const fail = (message) => { clearTimeout(timer); reject(new Error(message)); };
    const timer = setTimeout(() => fail(`server not ready after 20 s:\n${log}`), 20000);
    proc.stdout.on('data', () => {
      if (log.includes('lightscope-server: ready')) { clearTimeout(timer); resolve(); }
    });
    proc.once('exit', (code) => fail(`server exited ${code}:\n${log}`));
    proc.once('error', (e) => fail(`cannot start ${binary}: ${e.message}`));
  });
  return { proc, address: `127.0.0.1:${port}`, httpPort, log: () => log };
}

// SIGTERM; resolves with the exit code.
export function stopServer(server) {
  return new Promise((resolve) => {
    if (server.proc.exitCode !== null) return resolve(server.proc.exitCode);
    server.proc.once('exit', (code) => resolve(code));
    server.proc.kill('SIGTERM');
  });
}
