// Owns the connection to the render server: one binary gRPC-Web transport on the page's own
// origin (the server's HTTP port serves both), the typed clients, and one readable line for
// any failed call (the server's gRPC message and code).
import { Code, ConnectError, createClient, type Client } from '@connectrpc/connect';
import { createGrpcWebTransport } from '@connectrpc/connect-web';
import { SessionService } from '../gen/lightscope/v1/sessions_pb';
import { SceneService } from '../gen/lightscope/v1/scenes_pb';

export interface Api {
  sessions: Client<typeof SessionService>;
  scenes: Client<typeof SceneService>;
}

// `token` (api/token.ts) is sent as a bearer token, for a server started with --token-file.
export function connectApi(baseUrl: string, token: string | null): Api {
  const transport = createGrpcWebTransport({
    baseUrl, useBinaryFormat: true,
    interceptors: token ? [(next) => (req) => {
      req.header.set('authorization', `Bearer ${token}`);
      return next(req);
    }] : [],
  });
  return { sessions: createClient(SessionService, transport),
           scenes: createClient(SceneService, transport) };
}

export function isCancel(e: unknown): boolean {
  return e instanceof ConnectError ? e.code === Code.Canceled
                                   : e instanceof DOMException && e.name === 'AbortError';
}

// "SetCamera: camera.forward: must be a unit vector (invalid_argument)".
export function errorText(what: string, e: unknown): string {
  if (e instanceof ConnectError) {
    const code = Code[e.code].replace(/([a-z])([A-Z])/g, '$1_$2').toLowerCase();
    return `${what}: ${e.rawMessage || 'no message'} (${code})`;
  }
  return `${what}: ${e instanceof Error ? e.message : String(e)}`;
}

// Whether retrying the same call can help (the server went away) or not (it refused it).
export function isPermanent(e: unknown): boolean {
  return e instanceof ConnectError &&
    [Code.NotFound, Code.InvalidArgument, Code.PermissionDenied, Code.Unauthenticated,
     Code.FailedPrecondition, Code.Unimplemented].includes(e.code);
}

export function isUnauthenticated(e: unknown): boolean {
  return e instanceof ConnectError && e.code === Code.Unauthenticated;
}
