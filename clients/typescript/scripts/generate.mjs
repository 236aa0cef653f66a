// Generates the client's two files that come from the service's OpenAPI document
// (openapi/openapi.json at the repository's root):
//
//   src/generated/openapi.ts    the request and response types (openapi-typescript)
//   src/generated/endpoints.ts  every POST operation: its array fields (name, item shape, one
//                               or many), its small fields (options), its results, its .npy forms
//
// `node scripts/generate.mjs` writes them; `node scripts/generate.mjs --check` (npm run check)
// writes nothing and fails, naming the file, where a committed file is not what the spec gives:
// a new or changed endpoint fails the check until the files are regenerated, and then the
// type check until the client has a method for it (src/methods.ts).

import { readFile, writeFile } from "node:fs/promises";
import { relative, resolve as resolvePath } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import openapiTS, { astToString } from "openapi-typescript";

// --spec FILE and --out DIR read another spec and write elsewhere (the tests do, to show
// that an operation without a method fails the type check).
function argument(name, fallback) {
  const at = process.argv.indexOf(name);
  return at === -1 ? fallback : pathToFileURL(resolvePath(process.argv[at + 1]));
}

const here = new URL("../", import.meta.url);
const SPEC = argument("--spec", new URL("../../openapi/openapi.json", here));
const OUT = argument("--out", new URL("src/generated", here));
const TYPES = new URL(`${OUT.href.replace(/\/$/, "")}/openapi.ts`);
const TABLE = new URL(`${OUT.href.replace(/\/$/, "")}/endpoints.ts`);

const HEADER = `// Generated from openapi/openapi.json by scripts/generate.mjs: do not edit.
// \`npm run generate\` rewrites it, \`npm run check\` fails where it is out of date.
`;

const spec = JSON.parse(await readFile(SPEC, "utf8"));

function resolve(schema) {
  let at = schema;
  while (at && at.$ref) {
    const name = at.$ref.split("/").pop();
    at = spec.components.schemas[name];
    if (at === undefined) throw new Error(`${schema.$ref}: no such schema`);
  }
  return at;
}

// The alternatives of a schema (oneOf, anyOf), null left out.
function alternatives(schema) {
  const s = resolve(schema);
  const list = s.oneOf ?? s.anyOf;
  if (list === undefined) return [s];
  return list.flatMap(alternatives).filter((alt) => alt.type !== "null");
}

// The shape of one item of numbers (or flags): [] for a number, [3] for a vector, [3, 3] for a
// matrix; null for a length that varies (Euler angles: 1 to 3); undefined for no numbers.
function itemShape(schema) {
  const s = resolve(schema);
  if (s.type === "number" || s.type === "boolean") return { shape: [], leaf: s.type };
  if (s.type !== "array" || s.items === undefined) return undefined;
  if (s.minItems === undefined) return undefined; // a list of any length, not an item
  const inner = itemShape(s.items);
  if (inner === undefined) return undefined;
  const length = s.minItems === s.maxItems ? s.minItems : null;
  return { shape: [length, ...inner.shape], leaf: inner.leaf };
}

// An array field: one item or a list of items ("either"), only a list ("many"), or only one
// item ("one", a result of the whole set such as a mean). Undefined for any other field.
function arrayField(name, schema) {
  const alts = alternatives(schema);
  const items = alts.map(itemShape);
  if (alts.length === 2 && items[0] !== undefined) {
    const list = resolve(alts[1]);
    const inner = list.type === "array" ? itemShape(list.items) : undefined;
    if (inner !== undefined && JSON.stringify(inner.shape) === JSON.stringify(items[0].shape)) {
      return { name, item: items[0].shape, count: "either", flag: items[0].leaf === "boolean" };
    }
  }
  if (alts.length !== 1) return undefined;
  const only = resolve(alts[0]);
  if (items[0] !== undefined) {
    return { name, item: items[0].shape, count: "one", flag: items[0].leaf === "boolean" };
  }
  if (only.type === "array" && only.items !== undefined) {
    const inner = itemShape(only.items);
    if (inner !== undefined) {
      return { name, item: inner.shape, count: "many", flag: inner.leaf === "boolean" };
    }
    // A list of objects whose fields are array fields (the elements of a composition).
    const element = resolve(only.items);
    if (element.type === "object" && element.properties !== undefined) {
      const fields = Object.entries(element.properties).map(([key, value]) => arrayField(key, value));
      if (fields.every((f) => f !== undefined && f.count === "either")) {
        return { name, item: [], count: "elements", flag: false, elements: fields };
      }
    }
  }
  return undefined;
}

function jsonSchema(content) {
  const body = content?.["application/json"]?.schema;
  if (body === undefined) throw new Error("an operation without a JSON schema");
  return resolve(body);
}

const table = {};
for (const [path, item] of Object.entries(spec.paths).sort(([a], [b]) => (a < b ? -1 : 1))) {
  const operation = item.post;
  if (operation === undefined) continue;
  const request = jsonSchema(operation.requestBody?.content);
  const response = jsonSchema(operation.responses?.["200"]?.content);
  const arrays = [];
  const options = [];
  // The request's fields in the order the service declares them (its `required` list first).
  const names = [...(request.required ?? [])];
  for (const name of Object.keys(request.properties)) if (!names.includes(name)) names.push(name);
  for (const name of names) {
    const field = arrayField(name, request.properties[name]);
    if (field === undefined || field.flag) options.push(name);
    else arrays.push(field);
  }
  const results = [];
  const required = response.required ?? [];
  const resultNames = [...required];
  for (const name of Object.keys(response.properties)) {
    if (!resultNames.includes(name)) resultNames.push(name);
  }
  for (const name of resultNames) {
    const field = arrayField(name, response.properties[name]);
    if (field === undefined) throw new Error(`${path}: result ${name} is not an array field`);
    results.push({ ...field, optional: !required.includes(name) });
  }
  const layout = operation["x-versor-npy"];
  const npy =
    layout === undefined || layout.forms.length === 0
      ? null
      : {
          forms: layout.forms.map((form) => ({ rows: form.rows, query: form.query })),
          answers: layout.answers,
          // Several results side by side in each row of a .npy answer, in the order the
          // service declares them (to-euler's (N, 4): the angles, then the flag as 1 or 0).
          answer: results.filter((r) => !r.optional).map((r) => r.name),
        };
  table[path] = {
    operationId: operation.operationId,
    arrays,
    options,
    required: request.required ?? [],
    results,
    npy,
  };
}

function literal(value, indent = "") {
  if (Array.isArray(value)) {
    const flat = value.every((v) => v === null || typeof v !== "object");
    if (flat) return `[${value.map((v) => JSON.stringify(v)).join(", ")}]`;
    const inner = indent + "  ";
    return `[\n${value.map((v) => inner + literal(v, inner)).join(",\n")},\n${indent}]`;
  }
  if (value !== null && typeof value === "object") {
    const inner = indent + "  ";
    const entries = Object.entries(value).map(
      ([key, v]) => `${/^[a-z_][a-z0-9_]*$/i.test(key) ? key : JSON.stringify(key)}: ${literal(v, inner)}`,
    );
    const oneLine = `{ ${entries.join(", ")} }`;
    if (!oneLine.includes("\n") && indent.length + oneLine.length <= 96) return oneLine;
    return `{\n${entries.map((entry) => inner + entry).join(",\n")},\n${indent}}`;
  }
  return JSON.stringify(value);
}

const tableText = `${HEADER}
import type { EndpointSpec } from "../spec.js";

/** Every POST operation of the service, as its OpenAPI document declares it. */
export const ENDPOINTS = ${literal(table)} as const satisfies Record<string, EndpointSpec>;

/** The path of every POST operation. */
export type OperationPath = keyof typeof ENDPOINTS;
`;

const ast = await openapiTS(SPEC, { arrayLength: true, defaultNonNullable: false });
const typesText = `${HEADER}\n${astToString(ast)}`;

const shown = (url) => relative(process.cwd(), fileURLToPath(url)) || ".";

const outputs = [
  [TYPES, typesText],
  [TABLE, tableText],
];

if (process.argv.includes("--check")) {
  const stale = [];
  for (const [url, text] of outputs) {
    const committed = await readFile(url, "utf8").catch(() => "");
    if (committed !== text) stale.push(shown(url));
  }
  if (stale.length > 0) {
    console.error(
      `out of date with ${shown(SPEC)}: ${stale.join(", ")}\n` +
        "run `npm run generate` (then give every new operation its method in src/methods.ts)",
    );
    process.exit(1);
  }
  console.log(`${shown(OUT)}: up to date with ${shown(SPEC)}`);
} else {
  for (const [url, text] of outputs) await writeFile(url, text);
  console.log(`wrote ${outputs.map(([url]) => shown(url)).join(" and ")}`);
}
