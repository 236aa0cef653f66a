/**
 * The one request function behind every method: `exchange` turns a call (an operation of the
 * generated table, its arrays and options) into the HTTP requests it takes, and their answers
 * into results. It
 *
 * 1. reads each array argument, one item or a batch of nested arrays or a typed array of rows
 *    (else a TypeError or RangeError, before anything is sent), and refuses a number that is
 *    not finite (InvalidInput, whatever the wire format, before anything is sent);
 * 2. asks `GET /health` for the server's limits, once per client, before the first call that
 *    sends more than one item;
 * 3. picks the wire format: a `.npy` body in one of the operation's forms where the batch holds
 *    at least `NPY_MIN_ITEMS` items (below that JSON is as fast);
 * 4. splits a batch over the server's item or body limit into consecutive requests and joins
 *    their results in order (or reduces them again, for a composition);
 * 5. throws the VersorError of an error answer, its pointers naming items of the whole batch;
 * 6. checks each success answer against its request (every result field there, as many items
 *    as were sent, each of the item's shape, finite numbers) and throws MalformedAnswer for
 *    one that is not.
 *
 * It uses nothing but the platform (fetch, typed arrays, TextEncoder): it runs in browsers
 * and in Node 18+ alike.
 */
import { ENDPOINTS } from "./generated/endpoints.js";
import { INVALID_TITLE, INVALID_TYPE, InvalidInput, errorFromAnswer, malformed, } from "./errors.js";
import { npyBytes, npyHeader, readNpy } from "./npy.js";
export const JSON_TYPE = "application/json";
export const NPY_TYPE = "application/x-npy";
/**
 * From this many items on, a .npy round trip is faster than JSON for every endpoint that takes
 * both; below it they are within noise (the rule of the Python client, measured by the
 * service's benchmark).
 */
export const NPY_MIN_ITEMS = 64;
/** The most item errors an error lists, as the service does (errorCount has the total). */
export const MAX_ERRORS = 50;
// The longest JSON number a float64 prints as ("-2.2250738585072014e-308"): bounds the JSON
// size of a batch.
const MAX_NUMBER_CHARS = 24;
function product(shape) {
    let p = 1;
    for (const d of shape)
        p *= d;
    return p;
}
function shapeText(item, many) {
    const dims = many ? ["N", ...item] : item;
    return dims.length === 1 ? `(${dims[0]},)` : `(${dims.join(", ")})`;
}
function isFlat(value) {
    return value instanceof Float64Array || value instanceof Float32Array;
}
/**
 * Copy the numbers of `value`, nested arrays of `item`'s shape, into `out` from `at`; record
 * where a number is not finite. Throws a TypeError for anything not of that shape.
 */
function flatten(value, item, depth, out, at, where, bad, name) {
    if (depth === item.length) {
        if (typeof value !== "number") {
            throw new TypeError(`${name}: expected numbers, got ${describe(value)} at ${pointer(where)}`);
        }
        if (!Number.isFinite(value))
            bad.push([...where]);
        out[at] = value;
        return at + 1;
    }
    const length = item[depth];
    if (!Array.isArray(value) || value.length !== length) {
        throw new TypeError(`${name}: expected ${length} numbers${depth < item.length - 1 ? " lists" : ""} at ` +
            `${pointer(where)}, got ${describe(value)}`);
    }
    for (let i = 0; i < length; i++) {
        where.push(i);
        at = flatten(value[i], item, depth + 1, out, at, where, bad, name);
        where.pop();
    }
    return at;
}
function describe(value) {
    if (Array.isArray(value))
        return `a list of ${value.length}`;
    if (value === null)
        return "null";
    return typeof value === "string" ? `the string ${JSON.stringify(value)}` : `a ${typeof value}`;
}
function pointer(parts) {
    return "/" + parts.join("/");
}
// Whether `value` is one item of `item`'s shape (as far as its nesting tells).
function isOneItem(value, item) {
    let at = value;
    for (let depth = 0; depth < item.length; depth++) {
        if (!Array.isArray(at))
            return false;
        if (at.length === 0)
            return item[depth] === 0;
        at = at[0];
    }
    return typeof at === "number" || !Array.isArray(at);
}
/** An argument as `count` items of numbers, checked as a request's array fields are. */
function readField(spec, value, item, set, bad, badCount) {
    const name = spec.name;
    const size = product(item);
    const manyOnly = spec.count === "many" || set;
    const want = `${shapeText(item, true)}${manyOnly ? "" : ` or ${shapeText(item, false)} for one item`}`;
    const positions = [];
    let field;
    if (isFlat(value)) {
        if (size === 0 || value.length % size !== 0) {
            throw new RangeError(`${name}: a typed array of ${value.length} numbers is not rows of ${size} (${want})`);
        }
        const values = value instanceof Float64Array ? value : Float64Array.from(value);
        const count = values.length / size;
        if (!allFinite(values)) {
            for (let i = 0; i < values.length; i++) {
                if (!Number.isFinite(values[i])) {
                    const row = Math.floor(i / size);
                    positions.push([row, ...unravel(i - row * size, item)]);
                }
            }
        }
        field = { name, spec, item, size, values, count, single: false, flat: true, set };
    }
    else if (!manyOnly && isOneItem(value, item)) {
        const values = new Float64Array(size);
        flatten(value, item, 0, values, 0, [], positions, name);
        field = { name, spec, item, size, values, count: 1, single: true, flat: false, set, given: value };
    }
    else if (Array.isArray(value)) {
        const count = value.length;
        const values = new Float64Array(count * size);
        let at = 0;
        const where = [0];
        const width = item.length === 1 ? item[0] : -1;
        for (let i = 0; i < count; i++) {
            where[0] = i;
            const entry = value[i];
            // The common case first: a vector or quaternion of numbers, read without recursion.
            if (width >= 0 && Array.isArray(entry) && entry.length === width) {
                let j = 0;
                for (; j < width; j++) {
                    const x = entry[j];
                    if (typeof x !== "number")
                        break;
                    if (x - x !== 0)
                        positions.push([i, j]); // NaN or infinite
                    values[at++] = x;
                }
                if (j === width)
                    continue;
                at -= j; // not all numbers: the general path says what is wrong
            }
            if (item.length === 0 && typeof entry === "number") {
                if (!Number.isFinite(entry))
                    positions.push([i]);
                values[at++] = entry;
            }
            else {
                try {
                    at = flatten(entry, item, 0, values, at, where, positions, name);
                }
                catch (error) {
                    if (error instanceof TypeError) {
                        throw new TypeError(`${error.message} (${name} takes ${want})`);
                    }
                    throw error;
                }
            }
        }
        field = { name, spec, item, size, values, count, single: false, flat: false, set, given: value };
    }
    else {
        throw new TypeError(`${name}: expected ${want}, got ${describe(value)}`);
    }
    badCount.n += positions.length;
    for (const where of positions) {
        if (bad.length >= MAX_ERRORS)
            break;
        const number = valueAt(field, where);
        bad.push({ message: `${String(number)} is not a finite number`, pointer: pointer([name, ...where]) });
    }
    return field;
}
function unravel(index, item) {
    const parts = [];
    for (let axis = item.length - 1; axis >= 0; axis--) {
        const d = item[axis];
        parts.unshift(index % d);
        index = Math.floor(index / d);
    }
    return parts;
}
function valueAt(field, where) {
    const parts = where.map(Number);
    const row = field.single ? 0 : parts.shift();
    let offset = 0;
    for (let axis = 0; axis < field.item.length; axis++)
        offset = offset * field.item[axis] + parts[axis];
    return field.values[row * field.size + offset];
}
/**
 * Whether every number is finite. Cheap for the common case: a sum is finite only if every
 * number is; a sum that is not is looked at number by number.
 */
function allFinite(values) {
    let total = 0;
    for (let i = 0; i < values.length; i++)
        total += values[i];
    if (Number.isFinite(total))
        return true;
    for (let i = 0; i < values.length; i++)
        if (!Number.isFinite(values[i]))
            return false;
    return true;
}
function optionNumbers(where, value, out) {
    if (typeof value === "number")
        out.push([where, value]);
    else if (Array.isArray(value))
        value.forEach((v, i) => optionNumbers(`${where}/${i}`, v, out));
}
/** The length of a batch of fields of these lengths: that of those not of length 1 (the
 * longest, where they do not pair), else 1. */
function broadcast(lengths) {
    const longer = lengths.filter((length) => length !== 1);
    return longer.length === 0 ? 1 : Math.max(...longer);
}
/** The results of `call`: the requests it takes sent with `session`, their answers read. */
export async function exchange(call, session) {
    const endpoint = ENDPOINTS[call.path];
    const unknown = Object.keys(call.options).filter((name) => !endpoint.options.includes(name));
    if (unknown.length > 0)
        throw new Error(`${call.path} takes no option ${unknown.join(", ")}`);
    const options = {};
    for (const [name, value] of Object.entries(call.options)) {
        if (value !== undefined)
            options[name] = value;
    }
    // The order of quaternions is the client's unless the call names one.
    if (endpoint.options.includes("order") && options["order"] === undefined) {
        options["order"] = session.order;
    }
    const bad = [];
    const badCount = { n: 0 };
    const sets = new Set(call.sets ?? []);
    const fields = [];
    const lists = new Map(); // a list of elements and how many it holds
    for (const spec of endpoint.arrays) {
        const value = call.arrays[spec.name];
        if (value === undefined || value === null)
            continue;
        if (spec.count === "elements") {
            // A list of objects whose fields are array fields: each field of each element is a
            // field of its own, named by its pointer (transforms/0/rotation), paired with the rest.
            if (!Array.isArray(value))
                throw new TypeError(`${spec.name}: expected a list, got ${describe(value)}`);
            lists.set(spec.name, value.length);
            value.forEach((element, i) => {
                if (typeof element !== "object" || element === null || Array.isArray(element)) {
                    throw new TypeError(`${spec.name}/${i}: expected an object, got ${describe(element)}`);
                }
                for (const inner of spec.elements ?? []) {
                    const part = element[inner.name];
                    if (part === undefined || part === null)
                        continue; // the server names what is missing
                    const named = { ...inner, name: `${spec.name}/${i}/${inner.name}` };
                    fields.push(readField(named, part, inner.item.map((d) => d ?? 0), false, bad, badCount));
                }
            });
            continue;
        }
        const item = call.items?.[spec.name] ?? spec.item.map((d) => d ?? 0);
        fields.push(readField(spec, value, item, sets.has(spec.name), bad, badCount));
    }
    const numbers = [];
    for (const [name, value] of Object.entries(options))
        optionNumbers(`/${name}`, value, numbers);
    for (const [where, number] of numbers) {
        if (Number.isFinite(number))
            continue;
        badCount.n += 1;
        if (bad.length < MAX_ERRORS)
            bad.push({ message: `${number} is not a finite number`, pointer: where });
    }
    if (badCount.n > 0) {
        throw new InvalidInput({
            status: 422,
            type: INVALID_TYPE,
            title: INVALID_TITLE,
            detail: "The request holds numbers that are not finite (NaN or infinity): the service takes " +
                "finite float64 numbers only.",
            errors: bad,
            errorCount: badCount.n,
        });
    }
    const perItem = fields.filter((f) => !f.set && f.spec.count !== "many");
    const form = fields.some((f) => f.flat)
        ? "flat"
        : perItem.every((f) => f.single)
            ? "one"
            : "many";
    const asked = new Set([
        ...endpoint.results.filter((r) => !r.optional).map((r) => r.name),
        ...(call.asks ?? []),
    ]);
    const columns = await results(call, endpoint, fields, options, lists, session, asked);
    const out = {};
    for (const spec of endpoint.results) {
        const column = columns.get(spec.name);
        if (column === undefined)
            continue;
        // A result of the whole set is one item; a list stays a list, typed where arguments were.
        const given = spec.count === "either" ? form : spec.count === "one" ? "one" : form === "flat" ? "flat" : "many";
        out[spec.name] = shaped(column, spec, given);
    }
    return out;
}
async function readLimits(session) {
    if (session.limits === undefined) {
        const answer = await session.send({
            method: "GET",
            path: "/health",
            headers: { accept: JSON_TYPE },
        });
        let reported = {};
        if (answer.status >= 200 && answer.status < 300) {
            try {
                const document = JSON.parse(new TextDecoder().decode(answer.body));
                const limits = document.limits;
                if (typeof limits === "object" && limits !== null)
                    reported = limits;
            }
            catch {
                reported = {};
            }
        }
        const positive = (v) => typeof v === "number" && Number.isInteger(v) && v > 0 ? v : undefined;
        session.limits = {
            maxItems: positive(reported["max_items"]),
            maxBodyBytes: positive(reported["max_body_bytes"]),
        };
    }
    return session.limits;
}
/** The server's limits, asked once per client (`GET /health`), then remembered. */
export { readLimits };
const JSON_LAYOUT = { npy: false, rows: [], query: [] };
function chooseLayout(endpoint, fields, n, paired, wire) {
    const npy = endpoint.npy;
    if (npy === null || !paired || wire === "json" || (wire === "auto" && n < NPY_MIN_ITEMS)) {
        return JSON_LAYOUT;
    }
    const given = new Map(fields.map((f) => [f.name, f]));
    let best;
    for (const form of npy.forms) {
        const names = [...form.rows, ...form.query];
        if (names.length !== given.size || !names.every((name) => given.has(name)))
            continue;
        if (form.rows.length === 0)
            continue;
        // A field travels in the query as one item for every row.
        if (!form.query.every((name) => given.get(name).count === 1))
            continue;
        if (best === undefined || form.query.length > best.query.length)
            best = form;
    }
    if (best === undefined)
        return JSON_LAYOUT; // a field the .npy forms have no place for
    return { npy: true, rows: best.rows, query: best.query };
}
function jsonItemBytes(item) {
    let lists = 0;
    for (let depth = 0; depth < item.length; depth++)
        lists += product(item.slice(0, depth));
    return product(item) * (MAX_NUMBER_CHARS + 1) + 3 * lists + 1;
}
function chunkSize(layout, fields, options, lists, n, limits) {
    const size = limits.maxItems === undefined ? n : Math.min(n, limits.maxItems);
    if (limits.maxBodyBytes === undefined || n <= 1)
        return Math.max(size, 1);
    const split = fields.filter((f) => f.count === n);
    let row;
    let fixed;
    if (layout.npy) {
        const byName = new Map(fields.map((f) => [f.name, f]));
        const width = layout.rows.reduce((sum, name) => sum + byName.get(name).size, 0);
        row = 8 * width;
        fixed = npyHeader([n, width]).length;
    }
    else {
        row = split.reduce((sum, f) => sum + jsonItemBytes(f.item), 0);
        const empty = jsonDocument(fields, options, lists, (f) => split.includes(f) ? [] : nested(f, 0, f.count, !f.single));
        fixed = new TextEncoder().encode(JSON.stringify(empty)).length;
    }
    return Math.max(1, Math.min(size, Math.floor((limits.maxBodyBytes - fixed) / Math.max(row, 1))));
}
/** Items start..stop of a field as nested arrays (one item where `many` is false). */
function nested(f, start, stop, many) {
    const item = (row) => nestItem(f.values, row * f.size, f.item, 0);
    if (!many)
        return item(start);
    const out = new Array(stop - start);
    for (let i = start; i < stop; i++)
        out[i - start] = item(i);
    return out;
}
function nestItem(values, at, item, depth) {
    if (depth === item.length)
        return values[at];
    const length = item[depth];
    const inner = product(item.slice(depth + 1));
    const out = new Array(length);
    for (let i = 0; i < length; i++)
        out[i] = nestItem(values, at + i * inner, item, depth + 1);
    return out;
}
function queryValue(value) {
    if (typeof value === "boolean")
        return value ? "true" : "false";
    if (Array.isArray(value))
        return value.map(queryValue).join(",");
    return String(value);
}
/**
 * A JSON request: each field's value where its name points (`points`, or
 * `transforms/0/rotation` in the elements of a list), then the options.
 */
function jsonDocument(fields, options, lists, valueOf) {
    const document = {};
    for (const [name, count] of lists)
        document[name] = Array.from({ length: count }, () => ({}));
    for (const f of fields) {
        const parts = f.name.split("/");
        let at = document;
        for (const part of parts.slice(0, -1))
            at = at[part];
        at[parts[parts.length - 1]] = valueOf(f);
    }
    Object.assign(document, options);
    return document;
}
function buildRequest(endpoint, path, layout, fields, options, lists, start, stop, n) {
    const split = (f) => f.count === n && n !== 1;
    if (!layout.npy) {
        // Nested arrays as they were given (checked already); typed rows made nested.
        const document = jsonDocument(fields, options, lists, (f) => {
            const given = f.given;
            if (f.single)
                return given ?? nested(f, 0, 1, false);
            if (split(f))
                return given?.slice(start, stop) ?? nested(f, start, stop, true);
            return given ?? nested(f, 0, f.count, true);
        });
        return {
            method: "POST",
            path,
            headers: { "content-type": JSON_TYPE, accept: JSON_TYPE },
            body: JSON.stringify(document),
        };
    }
    const byName = new Map(fields.map((f) => [f.name, f]));
    const query = {};
    for (const name of layout.query)
        query[name] = queryValue(Array.from(byName.get(name).values));
    for (const [name, value] of Object.entries(options))
        query[name] = queryValue(value);
    const rows = stop - start;
    const columns = layout.rows.map((name) => byName.get(name));
    let values;
    let width;
    if (columns.length === 1) {
        const only = columns[0];
        width = only.size;
        values =
            only.count === rows ? only.values : only.values.subarray(start * only.size, stop * only.size);
        const shape = only.item.length === 0 ? [rows] : [rows, ...only.item];
        return npyRequest(endpoint, path, values, shape, query);
    }
    width = columns.reduce((sum, f) => sum + f.size, 0);
    values = new Float64Array(rows * width);
    let offset = 0;
    for (const f of columns) {
        const broadcasted = f.count !== n || n === 1; // one item for every row
        for (let r = 0; r < rows; r++) {
            const from = (broadcasted ? 0 : start + r) * f.size;
            values.set(f.values.subarray(from, from + f.size), r * width + offset);
        }
        offset += f.size;
    }
    return npyRequest(endpoint, path, values, [rows, width], query);
}
function npyRequest(endpoint, path, values, shape, query) {
    const accept = endpoint.npy?.answers === false ? JSON_TYPE : NPY_TYPE;
    return {
        method: "POST",
        path,
        headers: { "content-type": NPY_TYPE, accept },
        body: npyBytes(values, shape),
        query,
    };
}
async function results(call, endpoint, fields, options, lists, session, asked) {
    const lengths = fields.map((f) => f.count);
    const n = broadcast(lengths);
    const paired = lengths.every((l) => l === 1 || l === n); // else the server says what is wrong
    if (n > 1 && call.split !== "none")
        await readLimits(session);
    const limits = session.limits ?? { maxItems: undefined, maxBodyBytes: undefined };
    const layout = chooseLayout(endpoint, fields, n, paired, session.wire);
    let size = paired ? chunkSize(layout, fields, options, lists, n, limits) : n;
    if (call.split === "none")
        size = n;
    const perItem = fields.filter((f) => !f.set && f.spec.count !== "many");
    const single = perItem.every((f) => f.single) && !layout.npy;
    const chunks = [];
    for (let start = 0; start < Math.max(n, 1); start += Math.max(size, 1)) {
        const stop = Math.min(start + size, n);
        const request = buildRequest(endpoint, call.path, layout, fields, options, lists, start, stop, n);
        const answer = await session.send(request);
        if (answer.status < 200 || answer.status >= 300) {
            throw renumbered(errorFromAnswer(answer.status, answer.headers, answer.body), layout, fields, start, n);
        }
        let count = broadcast(perItem.map((f) => f.count));
        if (call.split !== "none" && count === n)
            count = stop - start;
        const expected = {
            path: call.path,
            count: perItem.length === 0 ? 1 : count,
            single,
            listCount: call.count,
            asked,
        };
        chunks.push(decode(endpoint, answer, expected));
    }
    if (chunks.length === 1)
        return chunks[0];
    if (call.split === "reduce") {
        // Each chunk gave one partial result: reduce those again.
        const [result] = endpoint.results;
        const [spec] = endpoint.arrays;
        const partials = chunks.map((chunk) => chunk.get(result.name));
        const values = concat(partials.map((p) => valuesOf(p, result)));
        const again = fields.map((f) => {
            if (f.spec !== spec)
                return f;
            const { given: _, ...rest } = f;
            return { ...rest, values, count: partials.length, single: false };
        });
        return results(call, endpoint, again, options, lists, session, asked);
    }
    const joined = new Map();
    for (const spec of endpoint.results) {
        if (!chunks[0].has(spec.name))
            continue;
        const parts = chunks.map((chunk) => chunk.get(spec.name));
        const count = parts.reduce((sum, p) => sum + p.count, 0);
        if (parts.every((p) => p.items !== undefined)) {
            const items = [];
            for (const p of parts)
                for (const item of p.items)
                    items.push(item);
            joined.set(spec.name, { items, count });
        }
        else {
            const values = parts.map((p) => valuesOf(p, spec));
            joined.set(spec.name, {
                values: spec.flag ? concatFlags(values) : concat(values),
                count,
            });
        }
    }
    return joined;
}
function concat(parts) {
    const out = new Float64Array(parts.reduce((sum, p) => sum + p.length, 0));
    let at = 0;
    for (const p of parts) {
        out.set(p, at);
        at += p.length;
    }
    return out;
}
function concatFlags(parts) {
    const out = new Uint8Array(parts.reduce((sum, p) => sum + p.length, 0));
    let at = 0;
    for (const p of parts) {
        out.set(p, at);
        at += p.length;
    }
    return out;
}
/**
 * `error` with its pointers' item index moved by `start`: /points/3 of the chunk starting at
 * item 1000 is /points/1003 of the batch (/3 is /1003, with .npy).
 */
function renumbered(error, layout, fields, start, n) {
    if (start === 0)
        return error;
    const split = fields.filter((f) => f.count === n).map((f) => `/${f.name}/`);
    return error.withErrors(error.errors.map((item) => {
        if (item.pointer === undefined)
            return item;
        // The item's index follows the field's name (/points/3, /transforms/1/rotation/3), or
        // leads the pointer for a row of a .npy body (/3).
        const prefix = layout.npy ? "/" : split.find((name) => item.pointer.startsWith(name));
        if (prefix === undefined)
            return item;
        const rest = item.pointer.slice(prefix.length);
        const index = /^[0-9]+/.exec(rest)?.[0];
        if (index === undefined)
            return item;
        return { ...item, pointer: `${prefix}${Number(index) + start}${rest.slice(index.length)}` };
    }));
}
function fail(answer, expected, what) {
    return malformed(answer.status, answer.headers, `${expected.path}: ${what}`);
}
/** The items a result field must have in the answer; undefined for a list of any length. */
function itemsOf(spec, expected, json) {
    if (spec.count === "many")
        return expected.listCount;
    if (spec.count === "one" || (json && expected.single))
        return "one";
    return expected.count;
}
function decode(endpoint, answer, expected) {
    const type = answer.headers.get("content-type") ?? "";
    if (type.startsWith(NPY_TYPE))
        return decodeNpy(endpoint, answer, expected);
    if (!type.startsWith(JSON_TYPE)) {
        throw fail(answer, expected, `the answer is ${type || "untyped"}, not JSON or .npy`);
    }
    let document;
    try {
        document = JSON.parse(new TextDecoder().decode(answer.body));
    }
    catch (error) {
        throw fail(answer, expected, `the answer is not JSON: ${error.message}`);
    }
    if (typeof document !== "object" || document === null || Array.isArray(document)) {
        throw fail(answer, expected, `the answer is ${describe(document)}, not a JSON object`);
    }
    const fields = document;
    const columns = new Map();
    for (const spec of endpoint.results) {
        const value = fields[spec.name];
        if (value === undefined || (value === null && spec.optional)) {
            if (expected.asked.has(spec.name))
                throw fail(answer, expected, `the answer has no ${spec.name}`);
            continue;
        }
        columns.set(spec.name, jsonColumn(value, spec, answer, expected));
    }
    return columns;
}
function jsonColumn(value, spec, answer, expected) {
    const item = spec.item.map((d) => d ?? -1);
    const items = itemsOf(spec, expected, true);
    const list = items !== "one";
    if (list && !Array.isArray(value)) {
        throw fail(answer, expected, `the answer's ${spec.name} is ${describe(value)}, not a list`);
    }
    const entries = list ? value : [value];
    if (typeof items === "number" && entries.length !== items) {
        throw fail(answer, expected, `the answer's ${spec.name} has ${entries.length} items, not the ${items} of the request`);
    }
    const leaf = spec.flag ? "true or false" : "numbers";
    const check = (entry, depth, where) => {
        if (depth === item.length) {
            const good = spec.flag ? typeof entry === "boolean" : typeof entry === "number" && Number.isFinite(entry);
            if (!good) {
                throw fail(answer, expected, `the answer's ${spec.name} holds ${describe(entry)} where ${leaf} belong (${where || "/"})`);
            }
            return;
        }
        if (!Array.isArray(entry) || entry.length !== item[depth]) {
            throw fail(answer, expected, `the answer's ${spec.name} has ${describe(entry)} at ${where || "/"}, not ${item[depth]} items of ${shapeText(item.slice(depth), false)}`);
        }
        for (let i = 0; i < entry.length; i++)
            check(entry[i], depth + 1, `${where}/${i}`);
    };
    const width = item.length === 1 && !spec.flag ? item[0] : -1;
    for (let i = 0; i < entries.length; i++) {
        const entry = entries[i];
        // The common case first: a vector or quaternion of finite numbers, checked in a loop.
        if (width >= 0 && Array.isArray(entry) && entry.length === width) {
            let j = 0;
            for (; j < width; j++) {
                const x = entry[j];
                if (typeof x !== "number" || x - x !== 0)
                    break;
            }
            if (j === width)
                continue;
        }
        check(entry, 0, list ? `/${i}` : "");
    }
    return { items: entries, count: entries.length };
}
/** A column's numbers row after row (flags as 1 and 0), made from its JSON items if need be. */
function valuesOf(column, spec) {
    if (column.values !== undefined)
        return column.values;
    const size = product(spec.item.map((d) => d ?? 0));
    const out = spec.flag ? new Uint8Array(column.count * size) : new Float64Array(column.count * size);
    let at = 0;
    const walk = (entry) => {
        if (Array.isArray(entry))
            for (const inner of entry)
                walk(inner);
        else
            out[at++] = entry === true ? 1 : entry === false ? 0 : entry;
    };
    for (const item of column.items)
        walk(item);
    return out;
}
function decodeNpy(endpoint, answer, expected) {
    let array;
    try {
        array = readNpy(answer.body);
    }
    catch (error) {
        throw fail(answer, expected, `the answer is not a .npy file of float64: ${error.message}`);
    }
    if (!allFinite(array.values))
        throw fail(answer, expected, "the answer holds numbers that are not finite");
    const names = endpoint.npy?.answer ?? [];
    const specs = new Map(endpoint.results.map((r) => [r.name, r]));
    const wrongShape = (want) => fail(answer, expected, `the answer has shape (${array.shape.join(", ")}), not ${want}`);
    if (names.length <= 1) {
        const spec = endpoint.results[0];
        const item = spec.item.map((d) => d ?? -1);
        const items = itemsOf(spec, expected, false);
        const shape = items === "one" ? item : [items ?? array.shape[0] ?? -1, ...item];
        if (array.shape.length !== shape.length || array.shape.some((d, i) => d !== shape[i])) {
            throw wrongShape(shapeText(item, items !== "one").replace("N", String(items ?? "N")));
        }
        const count = items === "one" ? 1 : array.shape[0];
        return new Map([[spec.name, { values: array.values, count }]]);
    }
    // Several results side by side in each row, flags as 1.0 or 0.0.
    const widths = names.map((name) => product(specs.get(name).item.map((d) => d ?? 0)));
    const width = widths.reduce((a, b) => a + b, 0);
    const rows = expected.count;
    if (array.shape.length !== 2 || array.shape[0] !== rows || array.shape[1] !== width) {
        throw wrongShape(`(${rows}, ${width})`);
    }
    const columns = new Map();
    let offset = 0;
    names.forEach((name, k) => {
        const spec = specs.get(name);
        const w = widths[k];
        const values = spec.flag ? new Uint8Array(rows * w) : new Float64Array(rows * w);
        for (let r = 0; r < rows; r++) {
            for (let j = 0; j < w; j++) {
                const number = array.values[r * width + offset + j];
                if (spec.flag && number !== 0 && number !== 1) {
                    throw fail(answer, expected, `the answer's ${name} holds numbers not 0 or 1`);
                }
                values[r * w + j] = number;
            }
        }
        offset += w;
        columns.set(name, { values, count: rows });
    });
    return columns;
}
/** A result field in the form asked for: one item, nested arrays, or typed rows. */
function shaped(column, spec, form) {
    if (form === "flat")
        return valuesOf(column, spec);
    if (column.items !== undefined)
        return form === "one" ? column.items[0] : column.items;
    const values = column.values;
    const item = spec.item.map((d) => d ?? values.length / Math.max(column.count, 1));
    const size = product(item);
    const leaf = (at) => {
        const out = nestItem(values, at, item, 0);
        return spec.flag ? flags(out) : out;
    };
    if (form === "one")
        return leaf(0);
    const out = new Array(column.count);
    for (let i = 0; i < column.count; i++)
        out[i] = leaf(i * size);
    return out;
}
function flags(value) {
    if (Array.isArray(value))
        return value.map(flags);
    return value === 1;
}
