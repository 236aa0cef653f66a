/**
 * A live `python -m service` on a free loopback port, in its own process group, stopped
 * whole (SIGTERM, then SIGKILL after 10 s) and never outliving the process that started it.
 * The tests start theirs through support.ts; the benchmark uses it directly.
 */

import { spawn, type ChildProcess } from "node:child_process";
import { once } from "node:events";
import { createServer } from "node:http";
import type { AddressInfo } from "node:net";
import { fileURLToPath } from "node:url";

export const HOST = "127.0.0.1";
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
// Whatever happens to this process, no server it started outlives it.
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
 * until `GET /ready` answers 200 (a deadline of 60 s).
 */
export async function launch(settings: Record<string, string> = {}): Promise<Service> {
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

