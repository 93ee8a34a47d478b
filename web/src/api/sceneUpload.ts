// Owns uploading a scene from the page: the files' SHA-256 (Web Crypto), BeginUpload, the parts
// not yet received (so that an interrupted upload resumes: the upload id is kept in this tab's
// sessionStorage under the files' checksums, and GetUpload says what has arrived), progress as
// bytes sent of bytes to send, then CommitUpload, which validates and stores the scene.
import { Code, ConnectError } from '@connectrpc/connect';
import type { SceneInfo } from '../gen/lightscope/v1/scenes_pb';
import type { Api } from './client';
import type { TokenStore } from './token';

// [start, end) byte ranges of a file of `size` bytes still to send, at most `part` bytes each,
// given the ranges received (flattened start0, end0, start1, ... as GetUpload gives them).
export function missingParts(size: number, received: number[], part: number): Array<[number, number]> {
  const have: Array<[number, number]> = [];
  for (let i = 0; i + 1 < received.length; i += 2) have.push([received[i], received[i + 1]]);
  have.sort((a, b) => a[0] - b[0]);
  const out: Array<[number, number]> = [];
  let at = 0;
  const gap = (from: number, to: number) => {
    for (let s = from; s < to; s += part) out.push([s, Math.min(to, s + part)]);
  };
  for (const [s, e] of have) {
    if (s > at) gap(at, Math.min(s, size));
    at = Math.max(at, e);
  }
  if (at < size) gap(at, size);
  return out;
}

async function sha256(bytes: ArrayBuffer): Promise<string> {
  const digest = new Uint8Array(await crypto.subtle.digest('SHA-256', bytes));
  return Array.from(digest, (b) => b.toString(16).padStart(2, '0')).join('');
}

export interface UploadSource { name: string; arrayBuffer(): Promise<ArrayBuffer> }

// Uploads the files (the first .glb/.gltf is the scene); `progress(sent, total)` in bytes.
export async function uploadScene(api: Api, sources: UploadSource[], storage: TokenStore,
                                  progress: (sent: number, total: number) => void): Promise<SceneInfo> {
  const contents = await Promise.all(sources.map((s) => s.arrayBuffer()));
  const files = await Promise.all(sources.map(async (s, i) => ({
    path: s.name, size: BigInt(contents[i].byteLength), sha256: await sha256(contents[i]) })));
  const key = `lightscope-upload:${files.map((f) => `${f.path}:${f.sha256}`).join(',')}`;
  // Kept as "UPLOAD_ID PART_BYTES": GetUpload does not repeat the part limit.
  let [uploadId, partText] = (storage.getItem(key) ?? '').split(' ');
  let part = Number(partText) || 1 << 20;
  let received: number[][] = files.map(() => []);
  if (uploadId) {
    try {
      const status = await api.scenes.getUpload({ uploadId });
      received = files.map((_, i) => (status.files[i]?.receivedRanges ?? []).map(Number));
    } catch (e) {
      if (!(e instanceof ConnectError && e.code === Code.NotFound)) throw e;
      uploadId = '';  // expired or committed: start again
    }
  }
  if (!uploadId) {
    const begun = await api.scenes.beginUpload({ files });
    uploadId = begun.uploadId;
    part = Math.min(1 << 20, begun.maxPartBytes || 1 << 20);
    storage.setItem(key, `${uploadId} ${part}`);
  }
  const plan = files.map((f, i) => missingParts(Number(f.size), received[i], part));
  const total = plan.flat().reduce((n, [s, e]) => n + e - s, 0);
  let sent = 0;
  progress(sent, total);
  for (const [i, parts] of plan.entries()) {
    for (const [s, e] of parts) {
      await api.scenes.uploadPart({ uploadId, fileIndex: i, offset: BigInt(s),
                                    data: new Uint8Array(contents[i], s, e - s) });
      sent += e - s;
      progress(sent, total);
    }
  }
  const scene = await api.scenes.commitUpload({ uploadId });
  storage.removeItem(key);
  return scene;
}
