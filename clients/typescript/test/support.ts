/**
 * What the tests share: a live `python -m service` on a free loopback port (settings such as
 * VERSOR_MAX_ITEMS given per server), stopped by process group at the end even on failure;
 * and a stand-in HTTP server answering as a test tells it (503s, broken connections, wrong
 * answers), for what a healthy server never does.
 */

import { once } from "node:events";
import { createServer, type IncomingMessage, type Server, type ServerResponse } from "node:http";
import type { AddressInfo } from "node:net";
import { after } from "node:test";

import { HOST, launch, type Service } from "./service.js";

export { freePort, type Service } from "./service.js";

const stops = new Set<() => Promise<void>>();

// Every server a test file started is stopped when the file's tests end, failed or not.
after(async () => {
  await Promise.all([...stops].map((stop) => stop()));
});

/**
 * Start `python -m service` with these VERSOR_* settings (service.ts `launch`); it is
 * stopped when the test file ends.
 */
export async function startService(settings: Record<string, string> = {}): Promise<Service> {
  const service = await launch(settings);
  stops.add(service.stop);
  return service;
}

/** What the stand-in server does with one request: it is given the request and its body. */
export type Handler = (
  request: IncomingMessage,
  body: Buffer,
  response: ServerResponse,
  index: number,
) => void;

/** A stand-in HTTP server on loopback; `requests` counts what it was sent. */
export interface StandIn {
  readonly url: string;
  readonly requests: { method: string; url: string; body: Buffer }[];
  close(): Promise<void>;
}

/** Start a stand-in HTTP server answering each request with `handler`; closed at the end. */
export async function standIn(handler: Handler): Promise<StandIn> {
  const requests: { method: string; url: string; body: Buffer }[] = [];
  const server: Server = createServer((request, response) => {
    const chunks: Buffer[] = [];
    request.on("data", (chunk: Buffer) => chunks.push(chunk));
    request.on("end", () => {
      const body = Buffer.concat(chunks);
      const index = requests.length;
      requests.push({ method: request.method ?? "", url: request.url ?? "", body });
      handler(request, body, response, index);
    });
  });
  server.listen(0, HOST);
  await once(server, "listening");
  const { port } = server.address() as AddressInfo;
  const close = async (): Promise<void> => {
    if (!server.listening) return;
    server.closeAllConnections();
    server.close();
    await once(server, "close");
  };
  stops.add(close);
  return { url: `http://${HOST}:${port}`, requests, close };
}

/** Answer a JSON document. */
export function json(response: ServerResponse, status: number, document: unknown, headers: Record<string, string> = {}): void {
  const body = JSON.stringify(document);
  response.writeHead(status, { "content-type": "application/json", "content-length": Buffer.byteLength(body), ...headers });
  response.end(body);
}

/** Answer a problem document. */
export function problem(response: ServerResponse, status: number, fields: Record<string, unknown> = {}, headers: Record<string, string> = {}): void {
  const body = JSON.stringify({ type: "urn:test", title: `status ${status}`, status, detail: `a ${status}`, errors: [], error_count: 0, ...fields });
  response.writeHead(status, { "content-type": "application/problem+json", "content-length": Buffer.byteLength(body), ...headers });
  response.end(body);
}

/** Unit quaternions, reproducible: `n` of them from `seed` (a small LCG; not for statistics). */
export function unitQuaternions(n: number, seed: number): number[][] {
  let state = seed >>> 0 || 1;
  const next = (): number => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32 - 0.5;
  };
  const out: number[][] = [];
  for (let i = 0; i < n; i++) {
    const q = [next(), next(), next(), next()];
    const norm = Math.hypot(...q);
    out.push(q.map((c) => c / norm));
  }
  return out;
}

/** Vectors, reproducible. */
export function vectors(n: number, seed: number, scale = 1): number[][] {
  return unitQuaternions(n, seed).map((q) => q.slice(1).map((c) => c * scale));
}

/** The numbers of nested arrays (or typed ones), row after row; flags as 1 and 0. */
export function flat(value: unknown): Float64Array {
  const out: number[] = [];
  const walk = (v: unknown): void => {
    if (Array.isArray(v)) v.forEach(walk);
    else if (v instanceof Float64Array || v instanceof Float32Array || v instanceof Uint8Array) out.push(...v);
    else if (typeof v === "number") out.push(v);
    else if (typeof v === "boolean") out.push(v ? 1 : 0);
    else throw new TypeError(`not a number: ${String(v)}`);
  };
  walk(value);
  return Float64Array.from(out);
}
