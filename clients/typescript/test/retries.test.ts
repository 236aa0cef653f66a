/**
 * Retries: a 503 with Retry-After and a failed connection are sent again, a bounded number of
 * times within a bounded total wait; nothing else is. A stand-in server answers 503 (or
 * breaks the connection) a given number of times, then as the service would.
 */

import assert from "node:assert/strict";
import { describe, test } from "node:test";

import { ConnectionFailed, Unavailable, VersorClient, retryAfterSeconds } from "../src/index.js";
import { freePort, json, problem, standIn } from "./support.js";

const S = Math.SQRT1_2;
const Z90 = [S, 0, 0, S];

/** A stand-in answering `failures` requests with `fail`, then rotate's answer. */
async function flaky(failures: number, fail: "503" | "503-no-retry-after" | "reset" | "503-long") {
  return standIn((_request, _body, response, index) => {
    if (index >= failures) return json(response, 200, { points: [0, 1, 0] });
    if (fail === "reset") return response.socket?.destroy();
    const headers: Record<string, string> =
      fail === "503" ? { "retry-after": "0" } : fail === "503-long" ? { "retry-after": "3600" } : {};
    problem(response, 503, { detail: "over the concurrency limit" }, headers);
  });
}

describe("retries", () => {
  test("a 503 with Retry-After is retried until it passes", async () => {
    const server = await flaky(3, "503");
    const client = new VersorClient({ baseUrl: server.url, retries: 3 });
    assert.deepEqual(await client.rotate(Z90, [1, 0, 0]), [0, 1, 0]);
    assert.equal(server.requests.length, 4);
    // every attempt the same request
    assert.equal(new Set(server.requests.map((r) => r.body.toString())).size, 1);
  });

  test("past the retries, the 503 is thrown as Unavailable", async () => {
    const server = await flaky(10, "503");
    const client = new VersorClient({ baseUrl: server.url, retries: 2 });
    const error = await client.rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof Unavailable);
    assert.equal(error.detail, "over the concurrency limit");
    assert.equal(server.requests.length, 3);
  });

  test("a 503 without Retry-After is not retried", async () => {
    const server = await flaky(1, "503-no-retry-after");
    const error = await new VersorClient({ baseUrl: server.url }).rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof Unavailable);
    assert.equal(server.requests.length, 1);
  });

  test("a Retry-After beyond the total wait is not waited for", async () => {
    const server = await flaky(1, "503-long");
    const client = new VersorClient({ baseUrl: server.url, retryTime: 30 });
    const error = await client.rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof Unavailable);
    assert.equal(server.requests.length, 1);
  });

  test("a broken connection is retried", async () => {
    const server = await flaky(2, "reset");
    const client = new VersorClient({ baseUrl: server.url, retries: 3 });
    assert.deepEqual(await client.rotate(Z90, [1, 0, 0]), [0, 1, 0]);
    assert.equal(server.requests.length, 3);
  });

  test("a server that is not there: ConnectionFailed after the retries, naming the URL", async () => {
    const port = await freePort();
    const attempts: string[] = [];
    const client = new VersorClient({
      baseUrl: `http://127.0.0.1:${port}`,
      retries: 2,
      fetch: (input, init) => {
        attempts.push(String(input));
        return fetch(input, init);
      },
    });
    const error = await client.rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof ConnectionFailed, String(error));
    assert.equal(error.attempts, 3);
    assert.equal(attempts.length, 3);
    assert.match(error.message, new RegExp(`^POST http://127.0.0.1:${port}/v1/rotations/rotate: .*\\(3 attempts in`));
    assert.ok(error.cause instanceof TypeError);
  });

  test("a client with no retries sends once", async () => {
    const server = await flaky(1, "503");
    const error = await new VersorClient({ baseUrl: server.url, retries: 0 }).rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof Unavailable);
    assert.equal(server.requests.length, 1);
  });

  test("the waits: Retry-After in seconds or as a date; doubling after a failed connection; bounded", () => {
    const client = new VersorClient({ retries: 3, retryTime: 1 });
    assert.equal(retryAfterSeconds("2"), 2);
    assert.equal(retryAfterSeconds(new Date(0).toUTCString()), 0);
    const ahead = retryAfterSeconds(new Date(Date.now() + 3_600_000).toUTCString())!;
    assert.ok(ahead > 3000 && ahead <= 3600, String(ahead));
    assert.equal(retryAfterSeconds("soon"), undefined);
    assert.deepEqual([1, 2, 3].map((n) => client.retryDelay(n, 0, undefined)), [0.1, 0.2, 0.4]);
    assert.equal(client.retryDelay(4, 0, undefined), undefined); // past the count
    assert.equal(client.retryDelay(1, 0.5, "1"), undefined); // past the total wait
    assert.equal(client.retryDelay(1, 0, "1"), 1);
    assert.equal(client.retryDelay(1, 0, "soon"), undefined);
  });
});
