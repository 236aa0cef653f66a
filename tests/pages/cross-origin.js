// A page on another origin than versor's calls it with plain fetch: the browser's CORS rules
// decide what the page may read. versor's base URL is the page's ?versor= parameter. When
// every call has settled, window.versorCalls holds their outcomes, by name, and the body's
// data-done attribute is set (tests/web/test_browser_pages.py reads both).
"use strict";

const VERSOR = new URLSearchParams(location.search).get("versor");
const QUARTER_TURN = [0.7071067811865476, 0, 0, 0.7071067811865476]; // about z
const POINTS = [[1, 0, 0], [0, 2, 0]];

// A (rows, columns) float64 .npy file, little-endian, as numpy.save writes it.
function npyOf(rows) {
  let header = `{'descr': '<f8', 'fortran_order': False, 'shape': (${rows.length}, ${rows[0].length}), }`;
  header += " ".repeat(63 - ((10 + header.length) % 64)) + "\n";
  const values = rows.flat();
  const bytes = new Uint8Array(10 + header.length + 8 * values.length);
  bytes.set([0x93, 0x4e, 0x55, 0x4d, 0x50, 0x59, 1, 0]);
  const view = new DataView(bytes.buffer);
  view.setUint16(8, header.length, true);
  bytes.set(new TextEncoder().encode(header), 10);
  values.forEach((value, i) => view.setFloat64(10 + header.length + 8 * i, value, true));
  return bytes;
}

// The rows of a two-dimensional little-endian float64 .npy file.
function rowsOf(buffer) {
  const view = new DataView(buffer);
  const major = view.getUint8(6);
  const start = major === 1 ? 10 : 12;
  const length = major === 1 ? view.getUint16(8, true) : view.getUint32(8, true);
  const header = new TextDecoder().decode(new Uint8Array(buffer, start, length));
  if (!header.includes("'descr': '<f8'") || !header.includes("'fortran_order': False")) {
    throw new Error(`not a little-endian float64 C-order array: ${header}`);
  }
  const [rows, columns] = header.match(/'shape': \((\d+), (\d+)\)/).slice(1).map(Number);
  const values = new Float64Array(buffer.slice(start + length));
  return Array.from({ length: rows }, (_, i) => Array.from(values.subarray(i * columns, (i + 1) * columns)));
}

const CALLS = {
  json: () => fetch(`${VERSOR}/v1/rotations/rotate`, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ quaternion: QUARTER_TURN, points: POINTS }),
  }),
  npy: () => fetch(`${VERSOR}/v1/rotations/rotate?quaternion=${QUARTER_TURN.join(",")}`, {
    method: "POST",
    headers: { "Content-Type": "application/x-npy", "Accept": "application/x-npy" },
    body: npyOf(POINTS),
  }),
  problem: () => fetch(`${VERSOR}/v1/rotations/rotate`, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ quaternion: [2, 0, 0, 0], points: POINTS }),
  }),
};

async function outcome(call) {
  try {
    const response = await call();
    const type = response.headers.get("Content-Type");
    const body = type === "application/x-npy"
      ? rowsOf(await response.arrayBuffer())
      : await response.json();
    return {
      status: response.status,
      contentType: type,
      requestId: response.headers.get("X-Request-ID"),
      body,
    };
  } catch (error) {
    return { error: `${error.name}: ${error.message}` };
  }
}

function show(name, result) {
  const row = document.createElement("tr");
  const cells = [
    name,
    "error" in result ? `refused: ${result.error}` : `${result.status} ${result.contentType}`,
    "error" in result ? "(the browser gives the page nothing)" : JSON.stringify(result.body),
  ];
  for (const text of cells) {
    const cell = document.createElement("td");
    cell.textContent = text;
    row.append(cell);
  }
  row.children[1].className = "error" in result ? "refused" : result.status < 400 ? "ok" : "problem";
  document.getElementById("calls").append(row);
}

async function main() {
  document.getElementById("page-origin").textContent = location.origin;
  document.getElementById("versor").textContent = VERSOR;
  const results = {};
  for (const [name, call] of Object.entries(CALLS)) {
    results[name] = await outcome(call);
    show(name, results[name]);
  }
  window.versorCalls = results;
  document.body.dataset.done = "1";
}

main();
