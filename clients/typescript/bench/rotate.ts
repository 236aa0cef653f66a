/**
 * The client's time against a raw fetch of the same request: 1e5 points rotated by one
 * quaternion, in JSON and in .npy, each way repeated and interleaved in one run, every other
 * round in the reverse order (the machine may be shared: the spread is printed with the median).
 *
 *   npm run bench                 # starts python -m service on a free port
 *   npm run bench -- --url URL    # against a running server
 *   npm run bench -- --points 100000 --repeats 9
 *
 * "client": `VersorClient.rotate` with nested arrays (JSON) or a Float64Array (.npy) in, the
 * same out, answers checked. "fetch": the request built by hand (JSON.stringify of nested
 * arrays, or a .npy header and the Float64Array's bytes), `fetch`, and the answer parsed
 * (`response.json()`, or a Float64Array over the .npy body), nothing checked.
 */

import { VersorClient, npyBytes, readNpy } from "../src/index.js";
import { launch, type Service } from "../test/service.js";

function option(name: string, fallback: string): string {
  const at = process.argv.indexOf(`--${name}`);
  return at === -1 ? fallback : process.argv[at + 1]!;
}

const POINTS = Number(option("points", "100000"));
const REPEATS = Number(option("repeats", "9"));
const S = Math.SQRT1_2;
const Q = [S, 0, 0, S];

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)]!;
}

async function main(): Promise<void> {
  let service: Service | undefined;
  let url = option("url", "");
  if (url === "") {
    service = await launch();
    url = service.url;
  }
  try {
    const nested: number[][] = [];
    const typed = new Float64Array(POINTS * 3);
    for (let i = 0; i < POINTS; i++) {
      const p = [Math.sin(i), Math.cos(3 * i), i / POINTS];
      nested.push(p);
      typed.set(p, 3 * i);
    }
    const json = new VersorClient({ baseUrl: url, wire: "json" });
    const npy = new VersorClient({ baseUrl: url, wire: "npy" });
    await json.limits(); // read once per client, outside the timings
    await npy.limits();
    const runs: Record<string, () => Promise<unknown>> = {
      "JSON client": () => json.rotate(Q, nested),
      "JSON fetch": async () => {
        const response = await fetch(`${url}/v1/rotations/rotate`, {
          method: "POST",
          headers: { "content-type": "application/json", accept: "application/json" },
          body: JSON.stringify({ quaternion: Q, points: nested }),
        });
        return ((await response.json()) as { points: number[][] }).points;
      },
      ".npy client": () => npy.rotate(Q, typed),
      ".npy fetch": async () => {
        const response = await fetch(`${url}/v1/rotations/rotate?quaternion=${Q.join(",")}`, {
          method: "POST",
          headers: { "content-type": "application/x-npy", accept: "application/x-npy" },
          body: npyBytes(typed, [POINTS, 3]),
        });
        return readNpy(new Uint8Array(await response.arrayBuffer())).values;
      },
    };
    const times: Record<string, number[]> = Object.fromEntries(Object.keys(runs).map((k) => [k, []]));
    for (const run of Object.values(runs)) await run(); // warm up
    for (let r = 0; r < REPEATS; r++) {
      // Every other round in the reverse order: no way goes always right after another.
      const round = Object.entries(runs);
      if (r % 2 === 1) round.reverse();
      for (const [name, run] of round) {
        const t0 = performance.now();
        await run();
        times[name]!.push(performance.now() - t0);
      }
    }
    console.log(`rotate: ${POINTS} points by one quaternion, ${REPEATS} runs each, interleaved (ms)`);
    console.log(`${"".padEnd(12)} ${"median".padStart(8)} ${"min".padStart(8)} ${"max".padStart(8)}`);
    for (const [name, list] of Object.entries(times)) {
      const row = [median(list), Math.min(...list), Math.max(...list)].map((t) => t.toFixed(1).padStart(8));
      console.log(`${name.padEnd(12)} ${row.join(" ")}`);
    }
    for (const wire of ["JSON", ".npy"]) {
      const ratio = median(times[`${wire} client`]!) / median(times[`${wire} fetch`]!);
      console.log(`${wire}: client / fetch = ${ratio.toFixed(2)} (medians)`);
    }
  } finally {
    await service?.stop();
  }
}

await main();
