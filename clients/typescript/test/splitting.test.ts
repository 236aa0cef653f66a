/**
 * Batches over the server's limits: split into requests that fit (VERSOR_MAX_ITEMS,
 * VERSOR_MAX_BODY_BYTES as /health reports them), their results joined in order (or reduced
 * again, for compose), the same numbers as one request to a server without those limits;
 * an error's pointers renumbered to name items of the whole batch; a whole-set call over the
 * limits refused by the server.
 */

import assert from "node:assert/strict";
import { before, describe, test } from "node:test";

import { InvalidInput, PayloadTooLarge, VersorClient, type Wire } from "../src/index.js";
import { flat, startService, unitQuaternions, vectors, type Service } from "./support.js";

const MAX_ITEMS = 40;
const MAX_BODY = 2500;

let open: Service; // the default limits
let items: Service; // VERSOR_MAX_ITEMS
let bytes: Service; // VERSOR_MAX_BODY_BYTES

before(async () => {
  [open, items, bytes] = await Promise.all([
    startService(),
    startService({ VERSOR_MAX_ITEMS: String(MAX_ITEMS) }),
    startService({ VERSOR_MAX_BODY_BYTES: String(MAX_BODY) }),
  ]);
});

interface Sent {
  type: string;
  length: number;
}

function client(service: Service, wire: Wire): { client: VersorClient; sent: Sent[] } {
  const sent: Sent[] = [];
  const client = new VersorClient({
    baseUrl: service.url,
    wire,
    fetch: (input, init) => {
      if (init?.method === "POST") {
        const body = init.body as string | Uint8Array;
        const length = typeof body === "string" ? new TextEncoder().encode(body).length : body.length;
        sent.push({ type: new Headers(init.headers).get("content-type") ?? "", length });
      }
      return fetch(input, init);
    },
  });
  return { client, sent };
}

const quaternions = unitQuaternions(1000, 11);
const points = vectors(1000, 12, 10);

describe("split and joined", () => {
  for (const wire of ["json", "npy"] as const) {
    test(`over the item limit, ${wire}: ${Math.ceil(1000 / MAX_ITEMS)} requests, one answer`, async () => {
      const whole = await client(open, wire).client.rotate(quaternions, points);
      const { client: split, sent } = client(items, wire);
      const parts = await split.rotate(quaternions, points);
      assert.equal(sent.length, Math.ceil(1000 / MAX_ITEMS));
      assert.ok(sent.every((s) => s.type === (wire === "npy" ? "application/x-npy" : "application/json")));
      assert.deepEqual(parts, whole);
      assert.equal(parts.length, 1000);
      // typed rows split the same way
      const typed = await split.rotate(quaternions[0]!, flat(points));
      assert.deepEqual(typed, flat(await client(open, wire).client.rotate(quaternions[0]!, points)));
    });

    test(`over the body limit, ${wire}: every request within it, one answer`, async () => {
      const whole = await client(open, wire).client.toEuler(quaternions, "ZYX");
      const { client: split, sent } = client(bytes, wire);
      const parts = await split.toEuler(quaternions, "ZYX");
      assert.ok(sent.length > 1, String(sent.length));
      for (const s of sent) assert.ok(s.length <= MAX_BODY, `${s.length} bytes`);
      assert.deepEqual(parts, whole);
    });
  }

  test("the limits are read once, from /health", async () => {
    const { client: c } = client(items, "auto");
    assert.deepEqual(await c.limits(), { maxItems: MAX_ITEMS, maxBodyBytes: 64 * 1024 * 1024 });
  });

  test("compose over the item limit: the parts composed, then their products", async () => {
    const whole = await client(open, "json").client.compose(quaternions);
    const { client: split, sent } = client(items, "json");
    const reduced = await split.compose(quaternions);
    // 25 parts, then one request composing their 25 products
    assert.equal(sent.length, Math.ceil(1000 / MAX_ITEMS) + 1);
    const sign = Math.sign(reduced[0]!) === Math.sign(whole[0]!) ? 1 : -1;
    reduced.forEach((x, i) => assert.ok(Math.abs(sign * x - whole[i]!) < 1e-12, `${reduced} vs ${whole}`));
  });
});

describe("errors of a split batch", () => {
  const bad = quaternions.map((q, i) => (i === 777 ? q.map((c) => 2 * c) : q));

  test("JSON: the pointer names the item of the whole batch", async () => {
    const error = await client(items, "json").client.rotate(bad, points).catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput);
    assert.deepEqual(error.errors.map((e) => e.pointer), ["/quaternion/777"]);
    assert.match(error.message, /\/quaternion\/777: /);
  });

  test(".npy: the pointer names the row of the whole batch", async () => {
    const error = await client(items, "npy").client.rotate(bad, points).catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput);
    const pointers = error.errors.map((e) => e.pointer ?? "");
    assert.ok(pointers.length > 0 && pointers.every((p) => p === "/777" || p.startsWith("/777/")), String(pointers));
  });

  test("a single item broadcast to every part keeps its pointer", async () => {
    const error = await client(items, "json").client.rotate([2, 0, 0, 0], points).catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput);
    assert.deepEqual(error.errors.map((e) => e.pointer), ["/quaternion"]);
  });
});

describe("whole sets are not split", () => {
  test("a mean over the item limit: PayloadTooLarge", async () => {
    const { client: c, sent } = client(items, "json");
    const error = await c.mean(quaternions).catch((e: unknown) => e);
    assert.ok(error instanceof PayloadTooLarge, String(error));
    assert.equal(sent.length, 1);
  });

  test("random over the item limit: InvalidInput", async () => {
    const error = await client(items, "json").client.random(MAX_ITEMS + 1).catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput, String(error));
  });
});
