/// <reference types="vitest/config" />
// Owns the build: a static page in dist/ that the render server serves with --web-root
// (hashed files under /assets/, which the server caches as immutable). `npm run dev` proxies the
// gRPC-Web calls to a server on LIGHTSCOPE_HTTP (default 127.0.0.1:8080).
import { defineConfig } from 'vite';

const server = `http://${process.env.LIGHTSCOPE_HTTP ?? '127.0.0.1:8080'}`;

export default defineConfig({
  base: '/',
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 1500 },
  server: { proxy: { '/lightscope.v1.': server } },
  test: { include: ['test/unit/**/*.test.ts'] },
});
