// Owns starting and stopping a real lightscope-server process for the Node tests: loopback
// ports the server picks itself, a scratch data folder, readiness on its "ready" line, SIGTERM
// at the end (SIGKILL if this process ends first), its log.
import { spawn } from 'node:child_process';
import path from 'node:path';

export function requiredEnv(name) {
  const v = process.env[name];
  if (!v) throw new Error(`set ${name} (see the comment at the top of the test file)`);
  return path.resolve(v);
}

// Ctrl-C and SIGTERM end the process through process.exit, so that 'exit' stops the servers.
for (const signal of ['SIGINT', 'SIGTERM']) {
  process.once(signal, () => process.exit(128 + (signal === 'SIGINT' ? 2 : 15)));
}

// The port the server printed after `prefix` (it prints the ports it bound).
function printedPort(log, prefix) {
  const at = log.indexOf(prefix);
  if (at < 0) throw new Error(`the server did not print "${prefix}":\n${log}`);
  return Number.parseInt(log.slice(at + prefix.length), 10);
}

// Starts `binary` with --data-dir, --listen and (when `http` is true) --http on port 0, plus
// `args`, and reads back the ports it bound: a port found free here could be taken by another
// test before the server binds it. Resolves when it prints that it is ready (rejects after 20 s
// or if it exits).
export async function startServer(binary, dataDir, { http = false, args = [] } = {}) {
  const proc = spawn(binary, ['--data-dir', dataDir, '--listen', '127.0.0.1:0',
                              '--http', http ? '127.0.0.1:0' : '', ...args],
                     { stdio: ['ignore', 'pipe', 'pipe'] });
  // A test or benchmark that ends early (an uncaught error, process.exit, Ctrl-C, a timeout's
  // SIGTERM) must not leave its server rendering on.
  const orphaned = () => proc.kill('SIGKILL');
  process.once('exit', orphaned);
  proc.once('exit', () => process.removeListener('exit', orphaned));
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
  const text = log;
  return { proc, address: `127.0.0.1:${printedPort(text, 'gRPC on 127.0.0.1:')}`,
           httpPort: http ? printedPort(text, 'metrics on ' + (text.includes('metrics on https://')
                                                                ? 'https' : 'http') + '://127.0.0.1:')
                          : 0,
           log: () => log };
}

// SIGTERM; resolves with the exit code.
export function stopServer(server) {
  return new Promise((resolve) => {
    if (server.proc.exitCode !== null) return resolve(server.proc.exitCode);
    server.proc.once('exit', (code) => resolve(code));
    server.proc.kill('SIGTERM');
  });
}
