/**
 * Errors: each status its VersorError class carrying the problem's type, title, detail and
 * item errors with their pointers (from a live server where a request can provoke it, from a
 * stand-in server for the statuses a healthy server does not give the client's requests);
 * numbers that are not finite refused before anything is sent; success answers that do not
 * hold what was asked for refused as MalformedAnswer.
 */

import assert from "node:assert/strict";
import type { ServerResponse } from "node:http";
import { before, describe, test } from "node:test";

import {
  BadRequest,
  ClientError,
  InvalidInput,
  MalformedAnswer,
  MethodNotAllowed,
  NotAcceptable,
  NotFound,
  PayloadTooLarge,
  RequestTimeout,
  ServerError,
  Unavailable,
  UnsupportedMediaType,
  VersorClient,
  VersorError,
  errorClass,
  npyBytes,
} from "../src/index.js";
import { json, problem, standIn, startService, type Service } from "./support.js";

const S = Math.SQRT1_2;
const Z90 = [S, 0, 0, S];

let service: Service;
before(async () => {
  service = await startService();
});

function counting(base: string): { client: VersorClient; sent: string[] } {
  const sent: string[] = [];
  const client = new VersorClient({
    baseUrl: base,
    fetch: (input, init) => {
      sent.push(`${init?.method ?? "GET"} ${String(input)}`);
      return fetch(input, init);
    },
  });
  return { client, sent };
}

describe("error answers of a live server", () => {
  test("a quaternion not of unit norm: InvalidInput, the problem's fields, the item's pointer", async () => {
    const client = new VersorClient({ baseUrl: service.url, wire: "json" });
    const error = await client.rotate([Z90, [2, 0, 0, 0], Z90], [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput);
    assert.ok(error instanceof ClientError && error instanceof VersorError && error instanceof Error);
    assert.equal(error.status, 422);
    assert.equal(error.type, "urn:versor:problem:invalid");
    assert.equal(error.title, "Request does not satisfy the contract");
    assert.match(error.detail, /unit quaternions/);
    assert.equal(error.errors.length, 1);
    assert.equal(error.errors[0]!.pointer, "/quaternion/1");
    assert.match(error.errors[0]!.message, /norm 2/);
    assert.equal(error.errorCount, 1);
    assert.equal(typeof error.requestId, "string");
    assert.match(error.message, /^422 Request does not satisfy the contract: .*\n {2}\/quaternion\/1: /);
  });

  test("with a .npy body the pointer names the row", async () => {
    const client = new VersorClient({ baseUrl: service.url, wire: "npy" });
    const quaternions = Array.from({ length: 80 }, (_, i) => (i === 65 ? [0, 0, 0, 3] : Z90));
    const error = await client.toMatrix(quaternions).catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput);
    assert.ok(error.errors.some((item) => item.pointer?.startsWith("/65")), JSON.stringify(error.errors));
  });

  test("a query parameter the service refuses is named as a parameter", async () => {
    const client = new VersorClient({ baseUrl: service.url, wire: "npy" });
    const error = await client.toEuler(Array.from({ length: 70 }, () => Z90), "xyzz").catch((e: unknown) => e);
    assert.ok(error instanceof InvalidInput);
    assert.ok(error.errors.some((item) => item.parameter === "sequence"), JSON.stringify(error.errors));
    assert.match(error.message, /\?sequence: /);
  });

  test("a path the server does not have: NotFound", async () => {
    const client = new VersorClient({ baseUrl: `${service.url}/nowhere` });
    const error = await client.canonical(Z90).catch((e: unknown) => e);
    assert.ok(error instanceof NotFound);
    assert.equal(error.status, 404);
  });

  test("NaN and infinities are refused before anything is sent, each by its pointer", async () => {
    const { client, sent } = counting(service.url);
    const nested = await client.rotate(Z90, [[1, 2, 3], [4, NaN, 6]]).catch((e: unknown) => e);
    assert.ok(nested instanceof InvalidInput);
    assert.deepEqual(nested.errors.map((e) => e.pointer), ["/points/1/1"]);
    const typed = Float64Array.from({ length: 300 }, (_, i) => (i === 7 || i === 299 ? Infinity : 1));
    const rows = await client.rotate(Z90, typed).catch((e: unknown) => e);
    assert.ok(rows instanceof InvalidInput);
    assert.deepEqual(rows.errors.map((e) => e.pointer), ["/points/2/1", "/points/99/2"]);
    assert.equal(rows.errorCount, 2);
    const one = await client.slerp(Z90, Z90, -Infinity).catch((e: unknown) => e);
    assert.ok(one instanceof InvalidInput);
    assert.deepEqual(one.errors.map((e) => e.pointer), ["/t"]);
    // past 50, the first 50 are listed and the count says how many in all
    const many = await client.rotate(Z90, new Float64Array(300).fill(NaN)).catch((e: unknown) => e);
    assert.ok(many instanceof InvalidInput);
    assert.equal(many.errors.length, 50);
    assert.equal(many.errorCount, 300);
    assert.match(many.message, /\.\.\. and 295 more \(300 errors in all\)/);
    assert.deepEqual(sent, []);
  });

  test("arguments of the wrong shape are refused before anything is sent", async () => {
    const { client, sent } = counting(service.url);
    await assert.rejects(client.rotate([1, 0, 0], [1, 0, 0]), TypeError);
    await assert.rejects(client.rotate(Z90, [[1, 0, 0], [1, 0]]), TypeError);
    await assert.rejects(client.rotate(Z90, new Float64Array(4)), RangeError);
    await assert.rejects(client.toMatrix("wxyz" as never), TypeError);
    await assert.rejects(client.norm([[1, 0, 0, "0"]] as never), TypeError);
    await assert.rejects(client.fromEuler("xyz", [1, 2]), TypeError);
    await assert.rejects(client.fromEuler([1, 2, 3] as never, "xyz" as never), TypeError);
    assert.deepEqual(sent, []);
  });
});

const STATUSES: [number, typeof VersorError][] = [
  [400, BadRequest],
  [404, NotFound],
  [405, MethodNotAllowed],
  [406, NotAcceptable],
  [408, RequestTimeout],
  [413, PayloadTooLarge],
  [415, UnsupportedMediaType],
  [418, ClientError],
  [422, InvalidInput],
  [500, ServerError],
  [502, ServerError],
  [503, Unavailable],
];

describe("every status its class", () => {
  for (const [status, Class] of STATUSES) {
    test(`${status}: ${Class.name}`, async () => {
      const items = Array.from({ length: 7 }, (_, i) => ({ pointer: `/points/${i}`, message: `bad ${i}` }));
      const server = await standIn((_request, _body, response) =>
        problem(response, status, { errors: items, error_count: 9 }, { "x-request-id": "r-1" }),
      );
      const client = new VersorClient({ baseUrl: server.url, retries: 0 });
      const error = await client.rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
      assert.ok(error instanceof Class, String(error));
      assert.equal(Object.getPrototypeOf(error), Class.prototype); // the most specific class
      assert.equal(errorClass(status), Class);
      assert.equal(error.name, Class.name);
      assert.equal(error.status, status);
      assert.equal(error.type, "urn:test");
      assert.equal(error.title, `status ${status}`);
      assert.equal(error.detail, `a ${status}`);
      assert.equal(error.errors.length, 7);
      assert.deepEqual(error.errors[6], { pointer: "/points/6", message: "bad 6" });
      assert.equal(error.errorCount, 9);
      assert.equal(error.requestId, "r-1");
      assert.match(error.message, /\.\.\. and 4 more \(9 errors in all\)$/);
      assert.equal(server.requests.length, 1);
    });
  }

  test("an error page that is not a problem document: the status's class, the page's start", async () => {
    const server = await standIn((_request, _body, response) => {
      response.writeHead(502, { "content-type": "text/html" });
      response.end("<html>upstream gone</html>");
    });
    const error = await new VersorClient({ baseUrl: server.url }).rotate(Z90, [1, 0, 0]).catch((e: unknown) => e);
    assert.ok(error instanceof ServerError);
    assert.equal(error.type, "about:blank");
    assert.equal(error.title, "Bad Gateway");
    assert.equal(error.detail, "<html>upstream gone</html>");
    assert.deepEqual(error.errors, []);
  });
});

/** A stand-in that answers every POST with `answer`, and /health with no limits. */
async function answering(answer: (response: ServerResponse) => void): Promise<VersorClient> {
  const server = await standIn((request, _body, response) => {
    if (request.url === "/health") json(response, 200, { status: "ok", version: "0", limits: {} });
    else answer(response);
  });
  return new VersorClient({ baseUrl: server.url });
}

function npyAnswer(response: ServerResponse, values: number[], shape: number[]): void {
  const body = npyBytes(Float64Array.from(values), shape);
  response.writeHead(200, { "content-type": "application/x-npy", "content-length": body.length });
  response.end(body);
}

describe("success answers that are not what was asked for: MalformedAnswer", () => {
  const points = [[1, 0, 0], [0, 1, 0]];
  const cases: [string, (response: ServerResponse) => void, (client: VersorClient) => Promise<unknown>, RegExp][] = [
    ["fewer items than sent", (r) => json(r, 200, { points: [[0, 1, 0]] }), (c) => c.rotate(Z90, points), /1 items, not the 2/],
    ["an item of another shape", (r) => json(r, 200, { points: [[0, 1], [1, 0]] }), (c) => c.rotate(Z90, points), /has a list of 2/],
    ["a list for one item", (r) => json(r, 200, { points: [[0, 1, 0]] }), (c) => c.rotate(Z90, [1, 0, 0]), /a list of 1 at \//],
    ["a result field missing", (r) => json(r, 200, { rotated: [0, 1, 0] }), (c) => c.rotate(Z90, [1, 0, 0]), /has no points/],
    ["null among the numbers", (r) => json(r, 200, { points: [0, null, 0] }), (c) => c.rotate(Z90, [1, 0, 0]), /holds null where numbers/],
    ["a string for a flag", (r) => json(r, 200, { angles: [0, 0, 0], gimbal_lock: "no" }), (c) => c.toEuler(Z90, "xyz"), /where true or false/],
    ["not JSON", (r) => { r.writeHead(200, { "content-type": "application/json" }); r.end("{points"); }, (c) => c.rotate(Z90, [1, 0, 0]), /not JSON/],
    ["a JSON list", (r) => json(r, 200, [[0, 1, 0]]), (c) => c.rotate(Z90, [1, 0, 0]), /not a JSON object/],
    ["HTML", (r) => { r.writeHead(200, { "content-type": "text/html" }); r.end("<p>hi</p>"); }, (c) => c.rotate(Z90, [1, 0, 0]), /text\/html, not JSON or \.npy/],
    ["a .npy answer of the wrong shape", (r) => npyAnswer(r, new Array(69 * 3).fill(0), [69, 3]), (c) => c.rotate(Z90, new Float64Array(70 * 3)), /shape \(69, 3\)/],
    ["a .npy answer with NaN", (r) => npyAnswer(r, [NaN, ...new Array(209).fill(0)], [70, 3]), (c) => c.rotate(Z90, new Float64Array(70 * 3)), /not finite/],
    ["a .npy flag not 0 or 1", (r) => npyAnswer(r, new Array(280).fill(0.5), [70, 4]), (c) => c.toEuler(new Float64Array(280).fill(0.5), "xyz"), /not 0 or 1/],
    ["not a .npy file", (r) => { r.writeHead(200, { "content-type": "application/x-npy" }); r.end("NUMPY"); }, (c) => c.rotate(Z90, new Float64Array(70 * 3)), /not a \.npy file/],
    [
      "rates asked for and not given",
      (r) => json(r, 200, { quaternion: [1, 0, 0, 0], angular_velocity: null }),
      (c) => c.interpolate([0, 1], [[1, 0, 0, 0], [1, 0, 0, 0]], 0.5, { method: "slerp", derivatives: 1 }),
      /has no angular_velocity/,
    ],
    ["a list of another count", (r) => json(r, 200, { quaternion: [[1, 0, 0, 0]] }), (c) => c.random(2), /1 items, not the 2/],
  ];
  for (const [name, answer, call, message] of cases) {
    test(name, async () => {
      const error = await call(await answering(answer)).catch((e: unknown) => e);
      assert.ok(error instanceof MalformedAnswer, String(error));
      assert.equal(error.status, 200);
      assert.match(error.detail, message);
    });
  }
});
