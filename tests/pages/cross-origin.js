// A page on another origin than versor's calls it through versor's TypeScript client (the
// same ES modules the playground loads, served here by this page's own origin): the browser's
// CORS rules decide what the page may read. versor's base URL is the page's ?versor=
// parameter. When every call has settled, window.versorCalls holds their outcomes, by name,
// and the body's data-done attribute is set (tests/web/test_browser_pages.py reads both).
import { ConnectionFailed, VersorClient, VersorError } from "./client/index.js";

const VERSOR = new URLSearchParams(location.search).get("versor");
const QUARTER_TURN = [0.7071067811865476, 0, 0, 0.7071067811865476]; // about z
const POINT = [1, 0, 0]; // one item: no GET /health for the limits, only the calls themselves

// What the page could read of each answer: its status, content type and X-Request-ID.
const seen = [];
function recordingFetch(input, init) {
  return fetch(input, init).then((response) => {
    seen.push({
      status: response.status,
      contentType: response.headers.get("Content-Type"),
      requestId: response.headers.get("X-Request-ID"),
    });
    return response;
  });
}

// No retries: to the page a refused call looks like a failed connection, which the client
// would otherwise try again.
const client = (wire) => new VersorClient({ baseUrl: VERSOR, wire, retries: 0, fetch: recordingFetch });

const CALLS = {
  json: () => client("json").rotate(QUARTER_TURN, POINT),
  npy: () => client("npy").rotate(QUARTER_TURN, POINT),
  problem: () => client("json").rotate([2, 0, 0, 0], POINT),
};

async function outcome(call) {
  const before = seen.length;
  try {
    const body = await call();
    return { ...seen[before], body };
  } catch (error) {
    if (error instanceof VersorError) {
      return {
        ...seen[before],
        error: error.name,
        problem: { status: error.status, type: error.type, errors: error.errors, requestId: error.requestId },
      };
    }
    const cause = error instanceof ConnectionFailed && error.cause instanceof Error
      ? `${error.cause.name}: ${error.cause.message}` : "";
    return { error: error.name, cause };
  }
}

function show(name, result) {
  const row = document.createElement("tr");
  const refused = result.status === undefined;
  const cells = [
    name,
    refused ? `refused: ${result.error} (${result.cause})` : `${result.status} ${result.contentType}`,
    refused ? "(the browser gives the page nothing)" : JSON.stringify(result.body ?? result.problem),
  ];
  for (const text of cells) {
    const cell = document.createElement("td");
    cell.textContent = text;
    row.append(cell);
  }
  row.children[1].className = refused ? "refused" : result.status < 400 ? "ok" : "problem";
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
