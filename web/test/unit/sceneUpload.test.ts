// Scene uploads: the parts still to send around what arrived, and an interrupted upload that
// resumes with the same files sends only what is missing, under the same upload id.
import { Code, ConnectError } from '@connectrpc/connect';
import { describe, expect, it } from 'vitest';
import type { Api } from '../../src/api/client';
import { missingParts, uploadScene } from '../../src/api/sceneUpload';

describe('missing parts', () => {
  it('covers the gaps between received ranges in parts of at most the limit', () => {
    expect(missingParts(10, [], 4)).toEqual([[0, 4], [4, 8], [8, 10]]);
    expect(missingParts(10, [2, 5, 7, 8], 4)).toEqual([[0, 2], [5, 7], [8, 10]]);
    expect(missingParts(10, [7, 8, 0, 10], 4)).toEqual([]);
    expect(missingParts(10, [0, 3, 2, 6], 10)).toEqual([[6, 10]]);
  });
});

function memory() {
  const m = new Map<string, string>();
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v),
           removeItem: (k: string) => void m.delete(k), size: () => m.size };
}

// A server that takes 4-byte parts and fails the third UploadPart once.
function fakeServer() {
  const got = new Map<number, number>();  // offset -> size of parts received
  let calls = 0, begun = 0;
  const api = { scenes: {
    beginUpload: async () => { ++begun; return { uploadId: 'u1', maxPartBytes: 4 }; },
    getUpload: async ({ uploadId }: { uploadId: string }) => {
      if (uploadId !== 'u1') throw new ConnectError('no such upload', Code.NotFound);
      return { files: [{ receivedRanges: [...got].flatMap(([o, n]) => [BigInt(o), BigInt(o + n)]) }] };
    },
    uploadPart: async ({ offset, data }: { offset: bigint; data: Uint8Array }) => {
      if (++calls === 3) throw new ConnectError('connection lost', Code.Unavailable);
      got.set(Number(offset), data.length);
      return {};
    },
    commitUpload: async () => ({ sceneId: 'scene', name: 'room.glb', warnings: [] }),
  } } as unknown as Api;
  return { api, got, begun: () => begun };
}

describe('scene upload', () => {
  it('resumes an interrupted upload, sending only the missing parts', async () => {
    const server = fakeServer();
    const storage = memory();
    const file = { name: 'room.glb', arrayBuffer: async () => new Uint8Array(10).buffer };
    await expect(uploadScene(server.api, [file], storage, () => {})).rejects.toThrow(/connection lost/);
    expect(storage.size()).toBe(1);  // the upload id, kept for the retry
    expect([...server.got.keys()]).toEqual([0, 4]);
    const progress: number[] = [];
    const scene = await uploadScene(server.api, [file], storage, (sent) => progress.push(sent));
    expect(scene.sceneId).toBe('scene');
    expect(server.begun()).toBe(1);           // the same upload, not a new one
    expect(progress).toEqual([0, 2]);         // only bytes 8..10 were left
    expect([...server.got.keys()]).toEqual([0, 4, 8]);
    expect(storage.size()).toBe(0);  // committed: nothing left to resume
  });
});
