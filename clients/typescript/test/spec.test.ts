/**
 * The client is the spec's: the committed generated files are what openapi/openapi.json gives
 * (`npm run check`), every operation has a method entry and every entry an operation, each
 * entry's sets are array fields of its operation, and a spec with one more operation fails
 * the type check, naming it, until the client has a method for it.
 */

import assert from "node:assert/strict";
import { execFile } from "node:child_process";
import { cp, mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { promisify } from "node:util";
import { describe, test } from "node:test";

import { ENDPOINTS, METHODS, VersorClient, everyOperationHasAMethod, type MethodName } from "../src/index.js";

const run = promisify(execFile);
const PACKAGE = fileURLToPath(new URL("../../", import.meta.url));
const SPEC_FILE = join(PACKAGE, "..", "..", "openapi", "openapi.json");

describe("the client and the spec", () => {
  test("the generated files are up to date with the spec", async () => {
    const { stdout } = await run(process.execPath, ["scripts/generate.mjs", "--check"], { cwd: PACKAGE });
    assert.match(stdout, /up to date/);
  });

  test("every operation has a method entry, and every entry an operation", () => {
    assert.equal(everyOperationHasAMethod, true);
    const paths = Object.values(METHODS).map((entry) => entry.path);
    assert.deepEqual([...paths].sort(), Object.keys(ENDPOINTS).sort());
    assert.equal(new Set(paths).size, paths.length);
  });

  test("every method entry is a method of the client", () => {
    for (const name of Object.keys(METHODS) as MethodName[]) {
      assert.equal(typeof VersorClient.prototype[name], "function", name);
    }
  });

  test("each entry's whole sets are array fields of its operation", () => {
    for (const [name, entry] of Object.entries(METHODS)) {
      const arrays = ENDPOINTS[entry.path].arrays.map((field) => field.name);
      for (const set of "sets" in entry ? entry.sets : []) assert.ok(arrays.includes(set), `${name}: ${set}`);
    }
  });

  test("the table reads the spec's fields: item shapes, options, results, .npy forms", () => {
    const rotate = ENDPOINTS["/v1/rotations/rotate"];
    assert.deepEqual(rotate.arrays.map((f) => [f.name, f.item, f.count]), [["quaternion", [4], "either"], ["points", [3], "either"]]);
    assert.deepEqual([...rotate.options].sort(), ["inverse", "normalize", "order"]);
    assert.deepEqual(rotate.npy?.forms, [{ rows: ["points"], query: ["quaternion"] }, { rows: ["quaternion", "points"], query: [] }]);
    const euler = ENDPOINTS["/v1/rotations/to-euler"];
    assert.deepEqual(euler.results.map((f) => [f.name, f.item, f.flag]), [["angles", [3], false], ["gimbal_lock", [], true]]);
    assert.deepEqual(euler.npy?.answer, ["angles", "gimbal_lock"]);
    assert.deepEqual(ENDPOINTS["/v1/rotations/from-euler"].arrays[0]?.item, [null]); // 1 to 3 angles
    assert.equal(ENDPOINTS["/v1/rotations/compose"].arrays[0]?.count, "many");
    assert.equal(ENDPOINTS["/v1/rotations/mean"].results[0]?.count, "one");
    assert.equal(ENDPOINTS["/v1/rotations/align-vectors"].npy?.answers, false);
    assert.equal(ENDPOINTS["/v1/rotations/interpolate"].results.find((f) => f.name === "angular_velocity")?.optional, true);
  });

  test("an operation added to the spec fails the type check until it has a method", async () => {
    const work = await mkdtemp(join(tmpdir(), "versor-client-"));
    try {
      const spec = JSON.parse(await readFile(SPEC_FILE, "utf8")) as {
        paths: Record<string, { post: { operationId: string } }>;
      };
      const twirl = structuredClone(spec.paths["/v1/rotations/canonical"]!);
      twirl.post.operationId = "twirl_v1_rotations_twirl_post";
      spec.paths["/v1/rotations/twirl"] = twirl;
      await writeFile(join(work, "openapi.json"), JSON.stringify(spec));
      await cp(join(PACKAGE, "src"), join(work, "src"), { recursive: true });
      await cp(join(PACKAGE, "tsconfig.json"), join(work, "tsconfig.json"));
      await run(process.execPath, ["scripts/generate.mjs", "--spec", join(work, "openapi.json"), "--out", join(work, "src", "generated")], {
        cwd: PACKAGE,
      });
      const tsc = join(PACKAGE, "node_modules", "typescript", "bin", "tsc");
      const failed = await run(process.execPath, [tsc, "--noEmit", "-p", join(work, "tsconfig.json")], { cwd: work }).then(
        () => undefined,
        (error: { stdout: string }) => error.stdout,
      );
      assert.ok(failed !== undefined, "the type check passed with an operation that has no method");
      assert.match(failed, /src\/methods\.ts.*"\/v1\/rotations\/twirl"/s);
    } finally {
      await rm(work, { recursive: true, force: true });
    }
  });
});
