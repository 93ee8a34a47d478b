// Owns the generated API code: runs Debian's protoc with protoc-gen-es over proto/lightscope/v1
// into src/gen (gitignored), only when a .proto file is newer than the generated code.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, rmSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const protoRoot = path.resolve(web, '..', 'proto');
const protoDir = path.join(protoRoot, 'lightscope', 'v1');
const out = path.join(web, 'src', 'gen');
const stamp = path.join(out, 'lightscope', 'v1', 'sessions_pb.ts');

const protos = readdirSync(protoDir).filter((f) => f.endsWith('.proto'))
  .map((f) => path.join(protoDir, f));
const newest = Math.max(...protos.map((p) => statSync(p).mtimeMs),
                        statSync(fileURLToPath(import.meta.url)).mtimeMs);
if (existsSync(stamp) && statSync(stamp).mtimeMs >= newest) process.exit(0);

rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
try {
  execFileSync('protoc', [
    `--plugin=protoc-gen-es=${path.join(web, 'node_modules', '.bin', 'protoc-gen-es')}`,
    `--es_out=${out}`, '--es_opt=target=ts,import_extension=none', `-I${protoRoot}`, ...protos,
  ], { stdio: ['ignore', 'inherit', 'inherit'] });
} catch (e) {
  console.error(`generate: protoc failed (${e.message}); install protobuf-compiler ` +
                '(scripts/setup-debian.sh) and run npm ci in web/');
  process.exit(1);
}
console.log(`generate: ${protos.length} protos -> src/gen`);
