/**
 * Every method against a live `python -m service`: one item and many, as nested arrays and as
 * typed rows, in JSON and in .npy (where the endpoint takes it), the same answers each way;
 * and a known answer for each.
 */

import assert from "node:assert/strict";
import { before, describe, test } from "node:test";

import { ENDPOINTS, METHODS, VersorClient, type MethodName, type Wire } from "../src/index.js";
import { flat, startService, unitQuaternions, type Service } from "./support.js";

const S = Math.SQRT1_2;
const N = 70; // over NPY_MIN_ITEMS: "auto" sends .npy where the endpoint takes it
const Z90 = [S, 0, 0, S];
const X90 = [S, S, 0, 0];

let service: Service;
const types: string[] = []; // the content type of every POST sent

function client(wire: Wire, order: "wxyz" | "xyzw" = "wxyz"): VersorClient {
  return new VersorClient({
    baseUrl: service.url,
    wire,
    order,
    fetch: (input, init) => {
      if (init?.method === "POST") types.push(new Headers(init.headers).get("content-type") ?? "");
      return fetch(input, init);
    },
  });
}

before(async () => {
  service = await startService();
});

type Variant = "one" | "many" | "flat";

/** An item as the variant passes it: itself, N copies nested, or N copies as typed rows. */
function as(variant: Variant, item: number | readonly unknown[]): never {
  if (variant === "one") return item as never;
  const many = Array.from({ length: N }, () => item);
  return (variant === "many" ? many : flat(many)) as never;
}

function close(actual: unknown, expected: unknown, tolerance = 1e-12): void {
  const a = flat(actual);
  const e = flat(expected);
  assert.equal(a.length, e.length, `${JSON.stringify(actual)} vs ${JSON.stringify(expected)}`);
  a.forEach((x, i) => assert.ok(Math.abs(x - e[i]!) <= tolerance, `${x} vs ${e[i]} at ${i}`));
}

/** The one result field of a method, as the list of fields a case compares. */
async function field(result: Promise<unknown>): Promise<unknown[]> {
  return [await result];
}

/**
 * A method with per-item arguments: how to call it with each variant (its result fields in a
 * list), the fields' answers for one item, and whether the call's form takes .npy.
 */
interface Case {
  readonly method: MethodName;
  readonly call: (c: VersorClient, v: Variant) => Promise<unknown[]>;
  readonly expected: readonly unknown[];
  readonly npy: boolean;
}

const cases: Case[] = [
  { method: "multiply", call: (c, v) => field(c.multiply(as(v, Z90), Z90)), expected: [[0, 0, 0, 1]], npy: true },
  { method: "add", call: (c, v) => field(c.add(as(v, [1, 2, 3, 4]), [1, 1, 1, 1])), expected: [[2, 3, 4, 5]], npy: false },
  { method: "conjugate", call: (c, v) => field(c.conjugate(as(v, [1, 2, 3, 4]))), expected: [[1, -2, -3, -4]], npy: false },
  { method: "norm", call: (c, v) => field(c.norm(as(v, [1, 2, 2, 4]))), expected: [5], npy: false },
  { method: "inverse", call: (c, v) => field(c.inverse(as(v, [2, 0, 0, 0]))), expected: [[0.5, 0, 0, 0]], npy: false },
  { method: "normalize", call: (c, v) => field(c.normalize(as(v, [0, 3, 0, 4]))), expected: [[0, 0.6, 0, 0.8]], npy: false },
  { method: "toMatrix", call: (c, v) => field(c.toMatrix(as(v, Z90))), expected: [[[0, -1, 0], [1, 0, 0], [0, 0, 1]]], npy: true },
  { method: "fromMatrix", call: (c, v) => field(c.fromMatrix(as(v, [[0, -1, 0], [1, 0, 0], [0, 0, 1]]))), expected: [Z90], npy: true },
  { method: "rotate", call: (c, v) => field(c.rotate(Z90, as(v, [1, 0, 0]))), expected: [[0, 1, 0]], npy: true },
  { method: "fromAxisAngle", call: (c, v) => field(c.fromAxisAngle(as(v, [0, 0, 2]), Math.PI / 2)), expected: [Z90], npy: false },
  {
    method: "toAxisAngle",
    call: async (c, v) => Object.values(await c.toAxisAngle(as(v, Z90))),
    expected: [[0, 0, 1], Math.PI / 2],
    npy: false,
  },
  { method: "fromEuler", call: (c, v) => field(c.fromEuler("z", as(v, [90]), { degrees: true })), expected: [Z90], npy: true },
  {
    method: "toEuler",
    call: async (c, v) => Object.values(await c.toEuler(as(v, X90), "xyz", { degrees: true })),
    expected: [[90, 0, 0], false],
    npy: true,
  },
  {
    method: "fromRotationVector",
    call: (c, v) => field(c.fromRotationVector(as(v, [0, 0, Math.PI / 2]))),
    expected: [Z90],
    npy: true,
  },
  { method: "toRotationVector", call: (c, v) => field(c.toRotationVector(as(v, Z90))), expected: [[0, 0, Math.PI / 2]], npy: true },
  { method: "fromMrp", call: (c, v) => field(c.fromMrp(as(v, [0, 0, Math.tan(Math.PI / 8)]))), expected: [Z90], npy: false },
  { method: "toMrp", call: (c, v) => field(c.toMrp(as(v, Z90))), expected: [[0, 0, Math.tan(Math.PI / 8)]], npy: false },
  {
    method: "fromDavenport",
    call: (c, v) => field(c.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], "e", as(v, [Math.PI / 2, 0, 0]))),
    expected: [Z90],
    npy: true,
  },
  {
    method: "toDavenport",
    call: async (c, v) => Object.values(await c.toDavenport(as(v, Z90), [[0, 0, 1], [0, 1, 0], [1, 0, 0]], "extrinsic")),
    expected: [[Math.PI / 2, 0, 0], false],
    npy: true,
  },
  { method: "slerp", call: (c, v) => field(c.slerp(as(v, [1, 0, 0, 0]), [0, 0, 0, 1], 0.5)), expected: [Z90], npy: true },
  { method: "power", call: (c, v) => field(c.power(as(v, [0, 0, 0, 1]), 0.5)), expected: [Z90], npy: false },
  { method: "angleBetween", call: (c, v) => field(c.angleBetween(as(v, [1, 0, 0, 0]), Z90)), expected: [Math.PI / 2], npy: true },
  { method: "canonical", call: (c, v) => field(c.canonical(as(v, [-S, 0, 0, -S]))), expected: [Z90], npy: true },
  {
    method: "transformToMatrix",
    call: (c, v) => field(c.transformToMatrix(as(v, Z90), [1, 2, 3])),
    expected: [[[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]],
    npy: true,
  },
  {
    method: "transformFromMatrix",
    call: async (c, v) => Object.values(await c.transformFromMatrix(as(v, [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]))),
    expected: [Z90, [1, 2, 3]],
    npy: true,
  },
  {
    method: "transformFromExpCoords",
    call: async (c, v) => Object.values(await c.transformFromExpCoords(as(v, [0, 0, Math.PI / 2, 1, 0, 0]))),
    expected: [Z90, [2 / Math.PI, 2 / Math.PI, 0]],
    npy: true,
  },
  {
    method: "transformToExpCoords",
    call: (c, v) => field(c.transformToExpCoords(as(v, [0, 0, 0, 1]), [1, 2, 3])),
    expected: [[0, 0, Math.PI, Math.PI, -Math.PI / 2, 3]],
    npy: true,
  },
  {
    method: "transformFromDualQuaternion",
    call: async (c, v) => Object.values(await c.transformFromDualQuaternion(as(v, [0.5, 0.5, 0.5, 0.5, -1.5, 0, 1, 0.5]))),
    expected: [[0.5, 0.5, 0.5, 0.5], [1, 2, 3]],
    npy: true,
  },
  {
    method: "transformToDualQuaternion",
    call: (c, v) => field(c.transformToDualQuaternion(as(v, [0.5, 0.5, 0.5, 0.5]), [1, 2, 3])),
    expected: [[0.5, 0.5, 0.5, 0.5, -1.5, 0, 1, 0.5]],
    npy: true,
  },
  {
    method: "transformInverse",
    call: async (c, v) => Object.values(await c.transformInverse(as(v, Z90), [1, 2, 3])),
    expected: [[S, 0, 0, -S], [-2, 1, -3]],
    npy: true,
  },
  {
    method: "transformApply",
    call: (c, v) => field(c.transformApply(Z90, [1, 2, 3], as(v, [1, 0, 0]))),
    expected: [[1, 3, 3]],
    npy: true,
  },
  {
    method: "transformPower",
    call: async (c, v) => Object.values(await c.transformPower(as(v, [0, 0, 0, 1]), [0, 0, 0], 0.5)),
    expected: [Z90, [0, 0, 0]],
    npy: false,
  },
];

describe("every method with items: one and many, nested and typed, JSON and .npy", () => {
  for (const { method, call, expected, npy } of cases) {
    test(method, async () => {
      const one = await call(client("json"), "one");
      assert.equal(one.length, expected.length);
      expected.forEach((e, k) => {
        close(one[k], e);
        // one item in, one item out: a number, a flag, or an item's nested arrays
        assert.equal(typeof one[k], typeof e);
        if (Array.isArray(e)) assert.equal((one[k] as unknown[]).length, e.length);
      });

      types.length = 0;
      const json = await call(client("json"), "many");
      const npy_ = await call(client("npy"), "many");
      assert.deepEqual(types, ["application/json", npy ? "application/x-npy" : "application/json"]);
      expected.forEach((e, k) => {
        // N items, each the one item's answer; .npy gives the very same numbers as JSON
        const many = json[k] as unknown[];
        assert.ok(Array.isArray(many));
        assert.equal(many.length, N);
        for (const item of many) close(item, e);
        assert.deepEqual(npy_[k], many);
      });

      types.length = 0;
      const typed = await call(client("auto"), "flat");
      assert.deepEqual(types, [npy ? "application/x-npy" : "application/json"]);
      expected.forEach((e, k) => {
        // typed rows in, typed rows out (flags as 1 and 0), the same numbers
        const rows = typed[k];
        assert.ok(rows instanceof (typeof e === "boolean" ? Uint8Array : Float64Array), `${method}: ${String(rows)}`);
        assert.deepEqual(flat(Array.from(rows as Float64Array)), flat(json[k]));
      });
    });
  }

  test("every method entry of an endpoint with items has a case here", () => {
    const itemless = new Set([
      ...["compose", "interpolate", "mean", "alignVectors", "random", "group"],
      ...["transformCompose", "transformMean", "transformInterpolate"],
    ]);
    const covered = new Set(cases.map((c) => c.method));
    for (const name of Object.keys(METHODS) as MethodName[]) {
      assert.ok(covered.has(name) || itemless.has(name), `${name} has no case`);
    }
    // and the .npy flag of each case is the spec's
    for (const c of cases) {
      const endpoint = ENDPOINTS[METHODS[c.method].path];
      if (!c.npy) assert.equal(endpoint.npy, null, c.method);
    }
  });
});

describe("methods of whole sets", () => {
  test("compose: [q1, q2, q3] is q3·q2·q1, nested or typed, and of one", async () => {
    const c = client("auto");
    close(await c.compose([Z90, Z90]), [0, 0, 0, 1]);
    close(await c.compose([Z90]), Z90);
    close(await c.compose(flat([Z90, X90])), await c.multiply(X90, Z90));
    const many = unitQuaternions(200, 3);
    let product = [1, 0, 0, 0];
    for (const q of many) product = await c.multiply(q, product);
    close(await c.compose(many), await c.canonical(product), 1e-12);
  });

  test("mean: weighted, nested or typed, JSON or .npy", async () => {
    const rotations = [[1, 0, 0, 0], Z90];
    const unweighted = await client("json").mean(rotations);
    close(unweighted, [Math.cos(Math.PI / 8), 0, 0, Math.sin(Math.PI / 8)]);
    const many = Array.from({ length: N }, (_, i) => (i % 2 === 0 ? rotations[0]! : Z90));
    types.length = 0;
    close(await client("auto").mean(flat(many)), unweighted);
    assert.deepEqual(types, ["application/x-npy"]);
    const weighted = await client("auto").mean(rotations, { weights: [0, 1] });
    close(weighted, Z90);
    close(await client("auto").mean(rotations, { weights: Float64Array.of(1, 0) }), [1, 0, 0, 0]);
  });

  test("alignVectors: the rotation, rssd, well_defined, and the sensitivity where asked", async () => {
    const a = [[0, 1, 0], [-1, 0, 0], [0, 0, 1]];
    const b = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    const plain = await client("json").alignVectors(a, b);
    close(plain.quaternion, Z90);
    assert.ok(plain.rssd < 1e-12);
    assert.equal(plain.well_defined, true);
    assert.equal(plain.sensitivity, undefined);
    const asked = await client("npy").alignVectors(flat(a), flat(b), { sensitivity: true, weights: [1, 1, 1] });
    close(asked.quaternion, Z90);
    assert.equal(asked.sensitivity?.length, 3);
    const primary = await client("auto").alignVectors([[0, 1, 0]], [[1, 0, 0]], { primary: true });
    close(primary.quaternion, Z90);
    assert.equal(primary.well_defined, false);
  });

  test("interpolate: slerp and cubic, at one time or many, with rates", async () => {
    const c = client("auto");
    const half = await c.interpolate([0, 1], [[1, 0, 0, 0], [0, 0, 0, 1]], 0.5, { method: "slerp" });
    close(half.quaternion, Z90);
    assert.equal(half.angular_velocity, undefined);
    const cubic = await c.interpolate([0, 1, 2], [[1, 0, 0, 0], Z90, [0, 0, 0, 1]], [0, 1, 2], {
      method: "cubic",
      derivatives: 2,
    });
    close(cubic.quaternion, [[1, 0, 0, 0], Z90, [0, 0, 0, 1]]);
    assert.equal(cubic.angular_velocity?.length, 3);
    close(cubic.angular_velocity![1]!, [0, 0, Math.PI / 2]);
    const typed = await c.interpolate(Float64Array.of(0, 1), flat([[1, 0, 0, 0], [0, 0, 0, 1]]), Float64Array.of(0, 0.5, 1), {
      method: "slerp",
      derivatives: 1,
    });
    assert.ok(typed.quaternion instanceof Float64Array);
    close(typed.quaternion, [[1, 0, 0, 0], Z90, [0, 0, 0, 1]]);
    close(typed.angular_velocity!, [0, 0, Math.PI, 0, 0, Math.PI, 0, 0, Math.PI]);
  });

  test("transformCompose: [T1, T2] is T2 ∘ T1, element fields one item or a batch", async () => {
    const c = client("auto");
    const one = await c.transformCompose([
      { rotation: Z90, translation: [1, 0, 0] },
      { rotation: [1, 0, 0, 0], translation: [0, 0, 1] },
    ]);
    close(one.rotation, Z90);
    close(one.translation, [1, 0, 1]);
    const many = await c.transformCompose([
      { rotation: Z90, translation: [1, 0, 0] },
      { rotation: [1, 0, 0, 0], translation: [[0, 0, 1], [0, 0, 2]] },
    ]);
    close(many.rotation, [Z90, Z90]);
    close(many.translation, [[1, 0, 1], [1, 0, 2]]);
  });

  test("transformMean and transformInterpolate: whole sets, one request", async () => {
    const c = client("auto");
    const mean = await c.transformMean([[1, 0, 0, 0], [1, 0, 0, 0]], [[0, 0, 0], [2, 4, 6]], { weights: [1, 1] });
    close(mean.rotation, [1, 0, 0, 0]);
    close(mean.translation, [1, 2, 3]);
    const screw = await c.transformInterpolate([0, 1], [[1, 0, 0, 0], [0, 0, 0, 1]], [[0, 0, 0], [2, 0, 0]], [0, 0.5, 1], {
      method: "screw",
    });
    close(screw.rotation, [[1, 0, 0, 0], Z90, [0, 0, 0, 1]]);
    close(screw.translation, [[0, 0, 0], [1, -1, 0], [2, 0, 0]]);
  });

  test("random: count rotations of unit norm, the same for a seed", async () => {
    const c = client("auto");
    const drawn = await c.random(5, { seed: 7 });
    assert.equal(drawn.length, 5);
    for (const q of drawn) assert.ok(Math.abs(Math.hypot(...q) - 1) < 1e-12);
    assert.deepEqual(await c.random(5, { seed: 7 }), drawn);
    assert.equal((await c.random(0)).length, 0);
  });

  test("group: as many rotations as the group's order, about the axis asked", async () => {
    const c = client("auto");
    for (const [name, order] of [["I", 60], ["O", 24], ["T", 12], ["C4", 4], ["D3", 6]] as const) {
      assert.equal((await c.group(name)).length, order, name);
    }
    const c2x = await c.group("C2", { axis: "x" });
    close(c2x, [[1, 0, 0, 0], [0, 1, 0, 0]]);
  });
});

describe("quaternion order", () => {
  test("a client made with xyzw takes and gives [x, y, z, w] (three.js's order)", async () => {
    const xyzw = client("auto", "xyzw");
    const zq = [0, 0, S, S];
    close(await xyzw.rotate(zq, [1, 0, 0]), [0, 1, 0]);
    close(await xyzw.fromEuler("z", [90], { degrees: true }), zq);
    close(await xyzw.fromEuler("z", flat(Array.from({ length: N }, () => [90])), { degrees: true }), flat(Array.from({ length: N }, () => zq)));
    // a call may name its own order
    close(await xyzw.fromEuler("z", [90], { degrees: true, order: "wxyz" }), Z90);
    close(await client("json").canonical([0, 0, -S, -S], { order: "xyzw" }), zq);
  });

  test("the client refuses an order or a wire it does not know", () => {
    assert.throws(() => new VersorClient({ order: "zyxw" as never }), RangeError);
    assert.throws(() => new VersorClient({ wire: "xml" as never }), RangeError);
  });
});
