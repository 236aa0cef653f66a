/**
 * The READMEs' TypeScript examples are real: each `ts` block of clients/typescript/README.md
 * and of the repository's README.md is type-checked in strict mode and run against a live
 * server (its "http://127.0.0.1:8000" replaced by the server's URL), importing the package
 * by its name ("versor-client": dist/, built first).
 */

import assert from "node:assert/strict";
import { execFile } from "node:child_process";
import { mkdir, readFile, rm, writeFile } from "node:fs/promises";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { promisify } from "node:util";
import { before, describe, test } from "node:test";

import { startService, type Service } from "./support.js";

const run = promisify(execFile);
const PACKAGE = fileURLToPath(new URL("../../", import.meta.url));
const READMES = [join(PACKAGE, "README.md"), join(PACKAGE, "..", "..", "README.md")];
const BLOCK = /```ts\n(.*?)```/gs;
const WORK = join(PACKAGE, "build", "readme");

let service: Service;
const blocks: { name: string; code: string }[] = [];

before(async () => {
  service = await startService();
  await rm(WORK, { recursive: true, force: true });
  await mkdir(WORK, { recursive: true });
  for (const readme of READMES) {
    const text = await readFile(readme, "utf8");
    const prefix = readme === READMES[0] ? "client" : "repository";
    for (const match of text.matchAll(BLOCK)) blocks.push({ name: `${prefix}-${blocks.length}`, code: match[1]! });
  }
  for (const { name, code } of blocks) {
    await writeFile(join(WORK, `${name}.ts`), code.replaceAll("http://127.0.0.1:8000", service.url));
  }
});

describe("the READMEs' TypeScript examples", () => {
  test("there is one in each README, and the client's README has its three.js example", () => {
    assert.ok(blocks.some((b) => b.name.startsWith("client")));
    assert.ok(blocks.some((b) => b.name.startsWith("repository")));
    assert.ok(blocks.some((b) => b.code.includes('from "three"')));
  });

  test("each type-checks in strict mode and runs against the server", async () => {
    const tsc = join(PACKAGE, "node_modules", "typescript", "bin", "tsc");
    const files = blocks.map((b) => join(WORK, `${b.name}.ts`));
    const options = ["--strict", "--noUncheckedIndexedAccess", "--target", "ES2022", "--module", "NodeNext", "--rootDir", WORK];
    const compiled = await run(process.execPath, [tsc, ...options, "--types", "node", "--outDir", WORK, ...files], {
      cwd: PACKAGE,
    }).catch((error: { stdout: string }) => error);
    assert.ok(!("code" in compiled), `tsc: ${"stdout" in compiled ? compiled.stdout : ""}`);
    for (const { name, code } of blocks) {
      const { stdout } = await run(process.execPath, [join(WORK, `${name}.js`)], { cwd: PACKAGE, timeout: 120_000 });
      if (code.includes("console.log")) assert.notEqual(stdout.trim(), "", name);
    }
  });
});
