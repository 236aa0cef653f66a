/**
 * three.js: versor's `order: "xyzw"` is three.js's Quaternion order, and a client takes and
 * gives three.js's buffers (checked against three.js's own math on a live server).
 */

import assert from "node:assert/strict";
import { before, describe, test } from "node:test";

import { BoxGeometry, Euler, Matrix4, Quaternion, Vector3 } from "three";

import { VersorClient } from "../src/index.js";
import { fromEuler, rotateGeometry } from "../examples/three.js";
import { startService, unitQuaternions, type Service } from "./support.js";

let service: Service;
before(async () => {
  service = await startService();
});

const versor = (): VersorClient => new VersorClient({ baseUrl: service.url, order: "xyzw" });

describe("three.js", () => {
  test("a three.js Quaternion's toArray() is a quaternion in order xyzw", async () => {
    const client = versor();
    for (const [x, y, z, w] of unitQuaternions(20, 5)) {
      const q = new Quaternion(x, y, z, w);
      const p = new Vector3(1, -2, 0.5);
      const ours = await client.rotate(q.toArray(), p.toArray());
      const theirs = p.clone().applyQuaternion(q).toArray();
      ours.forEach((c, i) => assert.ok(Math.abs(c - theirs[i]!) < 1e-12, `${ours} vs ${theirs}`));
      // the matrix: three.js stores it by columns, versor gives rows
      const m = await client.toMatrix(q.toArray());
      const e = new Matrix4().makeRotationFromQuaternion(q).elements;
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) assert.ok(Math.abs(m[r]![c]! - e[4 * c + r]!) < 1e-12);
    }
  });

  test("Euler angles: three.js's Euler(x, y, z, order) is versor's intrinsic sequence order", async () => {
    const client = versor();
    const euler = { X: 0.4, Y: -0.9, Z: 2.1 };
    for (const order of ["XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"] as const) {
      // three.js takes the angles by axis, x then y then z; versor in the sequence's order
      const angles = [...order].map((axis) => euler[axis as "X" | "Y" | "Z"]);
      const q = await fromEuler(client, order, angles);
      const three = new Quaternion().setFromEuler(new Euler(euler.X, euler.Y, euler.Z, order));
      assert.ok(q.angleTo(three) < 1e-7, `${order}: ${q.angleTo(three)}`);
      // and back: to-euler's angles in the sequence's order
      const { angles: back } = await client.toEuler(three.toArray(), order);
      const fromThree = new Euler().setFromQuaternion(three, order);
      const byAxis = { X: fromThree.x, Y: fromThree.y, Z: fromThree.z };
      back.forEach((a, i) => assert.ok(Math.abs(a - byAxis[order[i] as "X" | "Y" | "Z"]) < 1e-6, `${order}: ${back}`));
    }
  });

  test("a geometry's position buffer (Float32Array) rotated as three.js rotates it", async () => {
    const box = new BoxGeometry(1, 2, 3, 10, 10, 10);
    const turn = new Quaternion().setFromEuler(new Euler(0.3, -1.2, 2.0, "XYZ"));
    const moved = await rotateGeometry(versor(), box, turn);
    const ours = moved.getAttribute("position").array;
    const theirs = box.clone().applyQuaternion(turn).getAttribute("position").array;
    assert.equal(ours.length, theirs.length);
    assert.ok(ours.length / 3 >= 64); // enough vertices for a .npy request
    for (let i = 0; i < ours.length; i++) assert.ok(Math.abs(ours[i]! - theirs[i]!) < 1e-6, `${i}`);
  });
});
