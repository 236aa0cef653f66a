/**
 * What the tests share: a live `python -m service` on a free loopback port (settings such as
 * VERSOR_MAX_ITEMS given per server), stopped by process group at the end even on failure;
 * and a stand-in HTTP server answering as a test tells it (503s, broken connections, wrong
 * answers), for what a healthy server never does.
 */

import { spawn, type ChildProcess } from "node:child_process";
import { once } from "node:events";
import { createServer, type IncomingMessage, type Server, type ServerResponse } from "node:http";
import type { AddressInfo } from "node:net";
import { fileURLToPath } from "node:url";
import { after } from "node:test";

const HOST = "127.0.0.1";
/** The repository's root: the service is started from there. */
export const ROOT = fileURLToPath(new URL("../../../../", import.meta.url));
/** The Python with the service installed: VERSOR_PYTHON, else the repository's .venv. */
export const PYTHON = process.env["VERSOR_PYTHON"] ?? `${ROOT}.venv/bin/python`;

/** A port free on the loopback interface right now. */
export async function freePort(): Promise<number> {
  const server = createServer();
  server.listen(0, HOST);
  await once(server, "listening");
  const { port } = server.address() as AddressInfo;
  server.close();
  await once(server, "close");
  return port;
}

async function sleep(ms: number): Promise<void> {
  await new Promise((resolve) => setTimeout(resolve, ms));
}

/** A running `python -m service`. */
export interface Service {
  readonly url: string;
  readonly process: ChildProcess;
  output(): string;
  stop(): Promise<void>;
}

const running = new Set<ChildProcess>();
const stops = new Set<() => Promise<void>>();

// Every server a test file started is stopped when the file's tests end, failed or not.
after(async () => {
  await Promise.all([...stops].map((stop) => stop()));
});

// Whatever happens to the test process, no server outlives it.
process.on("exit", () => {
  for (const child of running) {
    try {
      process.kill(-child.pid!, "SIGKILL");
    } catch {
      // already gone
    }
  }
});

/**
 * Start `python -m service` with these VERSOR_* settings in its own process group, wait
 * until `GET /ready` answers 200 (a deadline of 60 s); it is stopped when the test file ends.
 */
export async function startService(settings: Record<string, string> = {}): Promise<Service> {
  const port = await freePort();
  const env: Record<string, string> = {};
  for (const [name, value] of Object.entries(process.env)) {
    if (value !== undefined && !name.startsWith("VERSOR_")) env[name] = value;
  }
  Object.assign(env, { VERSOR_HOST: HOST, VERSOR_PORT: String(port), VERSOR_LOG_LEVEL: "warning" }, settings);
  const child = spawn(PYTHON, ["-m", "service"], {
    cwd: ROOT,
    env,
    detached: true, // its own process group, stopped whole
    stdio: ["ignore", "pipe", "pipe"],
  });
  running.add(child);
  let output = "";
  child.stdout!.on("data", (chunk: Buffer) => (output += chunk.toString()));
  child.stderr!.on("data", (chunk: Buffer) => (output += chunk.toString()));
  const exited = once(child, "exit");
  const url = `http://${HOST}:${port}`;
  const stop = async (): Promise<void> => {
    if (!running.has(child)) return;
    running.delete(child);
    if (child.exitCode === null && child.signalCode === null) {
      try {
        process.kill(-child.pid!, "SIGTERM");
      } catch {
        // already gone
      }
      const killed = setTimeout(() => {
        try {
          process.kill(-child.pid!, "SIGKILL");
        } catch {
          // already gone
        }
      }, 10_000);
      await exited;
      clearTimeout(killed);
    }
  };
  stops.add(stop);
  const deadline = Date.now() + 60_000;
  for (;;) {
    if (child.exitCode !== null) {
      throw new Error(`python -m service exited with ${child.exitCode}:\n${output}`);
    }
    try {
      const response = await fetch(`${url}/ready`);
      await response.arrayBuffer();
      if (response.status === 200) break;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) {
      await stop();
      throw new Error(`python -m service did not become ready within 60 s:\n${output}`);
    }
    await sleep(50);
  }
  return { url, process: child, output: () => output, stop };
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
