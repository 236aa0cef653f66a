// The versor playground: every number it shows is an answer of the versor API, asked for
// through the TypeScript client (clients/typescript), which the service serves beside this
// page (static/client/, the ES modules of its build).
//
// REPRESENTATIONS has one entry per form of a rotation: its inputs, the call that turns the
// form into a quaternion (`to`) and the call that turns a quaternion into the form (`from`).
// Editing a form sends its `to` call, then the `from` call of every other form. The pair of
// rotations (compose, slerp) and the rigid transform (its matrix, dual quaternion and
// exponential coordinates, and a screw motion between two poses) work the same way. A form
// whose paths the server's /openapi.json does not list is shown disabled.
//
// What is typed is sent once the form holds a complete candidate, a short pause after the
// last keystroke: every field a number and, for a quaternion, a unit norm (shown as it is
// typed), for a matrix a rotation. A half-typed number ("-", "0.", "1e") or a quaternion on
// its way to unit norm is not an error and sends nothing; Enter sends the form as it is, and
// the API says what is wrong with it. The numbers the page computes itself (a norm, RᵀR) are
// shown as hints only.
import { ConnectionFailed, VersorClient, VersorError } from "../client/index.js";

// ---- The table ------------------------------------------------------------------------

// The 24 conventions of to-euler: 3 axes, no axis twice in a row (6 Tait-Bryan and 6 proper
// Euler orders), lower-case extrinsic (about the fixed axes) or upper-case intrinsic (about
// the moving body's axes), as the API spells them.
const EULER_ORDERS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
  "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];
const EULER_SEQUENCES = [
  ...EULER_ORDERS.map((s) => [s, `${s} (extrinsic)`, "Extrinsic: about the fixed axes"]),
  ...EULER_ORDERS.map((s) => s.toUpperCase())
    .map((s) => [s, `${s} (intrinsic)`, "Intrinsic: about the body's axes"]),
];
// Yaw, pitch, roll about the aircraft's own axes: what the 3D view's aircraft suggests.
const EULER_INITIAL = "ZYX";
const unit = (v) => (v.degrees ? "°" : "rad");
// The service's default tolerances (VERSOR_UNIT_TOLERANCE, VERSOR_MATRIX_TOLERANCE): what
// the page waits for before it sends a quaternion or a matrix by itself.
const UNIT_TOLERANCE = 1e-6;
const MATRIX_TOLERANCE = 1e-6;
const DEBOUNCE_MS = 250;

const versor = new VersorClient({
  baseUrl: new URL(".", document.baseURI).href,
  wire: "json", // every request is one a curl command can repeat
  fetch: loggingFetch,
});
const o = (extra = {}) => ({ order: state.order, ...extra });

const REPRESENTATIONS = [
  {
    id: "quaternion",
    title: "Unit quaternion",
    numbers: [{ key: "quaternion", labels: () => orderLabels(), check: "unit" }],
    options: [{
      key: "order", kind: "select", label: "order",
      choices: () => [["wxyz", "w, x, y, z (scalar first)"], ["xyzw", "x, y, z, w (scalar last)"]],
    }],
    // The quaternion is its own form: checked by the calls that use it.
  },
  {
    id: "axis-angle",
    title: "Axis and angle",
    numbers: [{ key: "axis", labels: () => ["x", "y", "z"], check: "nonzero" },
      { key: "angle", labels: () => ["angle (rad)"], single: true }],
    to: { paths: ["/v1/rotations/from-axis-angle"], run: (v) => versor.fromAxisAngle(v.axis, v.angle, o()) },
    from: { path: "/v1/rotations/to-axis-angle", run: (q) => versor.toAxisAngle(q, o()),
      read: (a) => ({ axis: a.axis, angle: a.angle }) },
  },
  {
    id: "matrix",
    title: "Rotation matrix",
    numbers: [{ key: "matrix", labels: () => ["x", "y", "z"], rows: 3, check: "rotation" }],
    to: { paths: ["/v1/rotations/from-matrix"], run: (v) => versor.fromMatrix(v.matrix, o()) },
    from: { path: "/v1/rotations/to-matrix", run: (q) => versor.toMatrix(q, o()),
      read: (matrix) => ({ matrix }) },
  },
  {
    id: "euler",
    title: "Euler angles",
    numbers: [{ key: "angles",
      labels: (v) => [...v.sequence].map((c) => `about ${c}${c === c.toUpperCase() ? "′" : ""} (${unit(v)})`) }],
    options: [
      { key: "sequence", kind: "select", label: "sequence", choices: () => EULER_SEQUENCES,
        initial: EULER_INITIAL },
      { key: "degrees", kind: "checkbox", label: "degrees", initial: true },
    ],
    to: { paths: ["/v1/rotations/from-euler"],
      run: (v) => versor.fromEuler(v.sequence, v.angles, o({ degrees: v.degrees })) },
    from: { path: "/v1/rotations/to-euler",
      run: (q, v) => versor.toEuler(q, v.sequence, o({ degrees: v.degrees })),
      read: (a) => ({ angles: a.angles }),
      // to-euler's gimbal_lock: the middle angle is at its limit, where the first and third
      // axes line up and only the sum (or difference) of their angles is the rotation.
      flag: (a) => (a.gimbal_lock ? "Gimbal lock" : ""),
      note: (a, source) => (a.gimbal_lock
        ? "Gimbal lock: the middle angle is at its limit, so the first and third axes line up "
          + "and only their combined turn counts. The API gives the whole of it to the first "
          + `angle and 0 to the third${source ? `: [${a.angles.map(show).join(", ")}]` : ""}.`
        : "") },
  },
  {
    id: "rotation-vector",
    title: "Rotation vector",
    numbers: [{ key: "rotation_vector", labels: (v) => ["x", "y", "z"].map((c) => `${c} (${unit(v)})`) }],
    options: [{ key: "degrees", kind: "checkbox", label: "degrees", initial: false }],
    to: { paths: ["/v1/rotations/from-rotation-vector"],
      run: (v) => versor.fromRotationVector(v.rotation_vector, o({ degrees: v.degrees })) },
    from: { path: "/v1/rotations/to-rotation-vector",
      run: (q, v) => versor.toRotationVector(q, o({ degrees: v.degrees })),
      read: (rotation_vector) => ({ rotation_vector }) },
  },
];

const PAIR_OPERATIONS = [
  {
    id: "compose",
    path: "/v1/rotations/compose",
    requests: (p) => [
      { output: "q2·q1 (q1, then q2)", run: () => versor.compose([p.q1, p.q2], o()),
        pointers: { "/rotations/0": "q1", "/rotations/1": "q2" } },
      { output: "q1·q2 (q2, then q1)", run: () => versor.compose([p.q2, p.q1], o()),
        pointers: { "/rotations/0": "q2", "/rotations/1": "q1" } },
    ],
  },
  {
    id: "slerp",
    path: "/v1/rotations/slerp",
    requests: (p) => [
      { output: "slerp(q1, q2, t)", run: () => versor.slerp(p.q1, p.q2, p.t, o()),
        pointers: { "/start": "q1", "/end": "q2" }, view: true },
    ],
  },
];

const TRANSFORM_PATHS = ["/v1/transforms/to-matrix", "/v1/transforms/to-dual-quaternion",
  "/v1/transforms/to-exp-coords"];
const SCREW_PATH = "/v1/transforms/interpolate";
// Where the screw motion's trail is drawn: s = 0, 0.05, ..., 1 (one request).
const TRAIL = Array.from({ length: 21 }, (_, i) => i / 20);

const INITIAL = { source: "axis-angle", values: { axis: ["1", "2", "3"], angle: "1.2" } };
const INITIAL_PAIR = { q1: ["0.7071067811865476", "0.7071067811865476", "0", "0"],
  q2: ["0.7071067811865476", "0", "0", "0.7071067811865476"] };
const INITIAL_POSES = {
  t1: { rotation: ["0.9238795325112867", "0", "0", "0.3826834323650898"], translation: ["1", "0", "0.5"] },
  t2: { rotation: ["0.5", "0.5", "0.5", "0.5"], translation: ["-0.5", "1.5", "1"] },
};

// ---- Numbers as typed ------------------------------------------------------------------

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
// What can still become a number with more keystrokes: "", "-", "0.", "1e", "1e-".
const PREFIX = /^[+-]?((\d+\.?\d*|\.\d*)([eE][+-]?\d*)?)?$/;

// One field's text: { number } where it is one, { partial } on its way to one, else { bad }.
function parse(text) {
  const t = text.trim();
  if (NUMBER.test(t)) {
    const number = Number(t);
    return Number.isFinite(number) ? { number } : { bad: `${t} is out of the float64 range` };
  }
  if (PREFIX.test(t)) return { partial: t === "" ? "empty" : `${t} is not a whole number yet` };
  return { bad: `${JSON.stringify(t)} is not a number` };
}

const show = (n) => (Object.is(n, -0) ? "-0" : String(n));

// ---- The page's quaternion order -------------------------------------------------------

const state = { order: "wxyz", spec: null, current: null, viewing: "current" };
const orderLabels = () => (state.order === "wxyz" ? ["w", "x", "y", "z"] : ["x", "y", "z", "w"]);
const toWxyz = (q) => (state.order === "wxyz" ? q : [q[3], q[0], q[1], q[2]]);
const fromWxyz = (q) => (state.order === "wxyz" ? q : [q[1], q[2], q[3], q[0]]);

// ---- What the server offers ------------------------------------------------------------

const offered = (path) => Boolean(state.spec && state.spec.paths && state.spec.paths[path]);

// ---- Requests, as the page made them ---------------------------------------------------

const log = document.getElementById("log");
const LOG_LENGTH = 40;

// The client's fetch: every request it sends is listed as a curl command, with the answer's
// status and its body as the server sent it (a JSON number such as 0.0 as it was written).
async function loggingFetch(input, init = {}) {
  const url = String(input instanceof Request ? input.url : input);
  const method = init.method || "GET";
  const headers = new Headers(init.headers);
  const body = typeof init.body === "string" ? init.body : undefined;
  const entry = logRequest(method, url, headers, body);
  let response;
  try {
    response = await fetch(input, init);
  } catch (error) {
    entry.answer("no answer", String(error), true);
    throw error;
  }
  entry.answer(response.status, await response.clone().text(), !response.ok);
  return response;
}

function curl(method, url, headers, body) {
  const quote = (text) => `'${text.replace(/'/g, "'\\''")}'`;
  const parts = [`curl -s ${url}`]; // a GET without a body, a POST with one
  for (const name of ["content-type", "accept"]) {
    if (headers.has(name) && body !== undefined) parts.push(`-H ${quote(`${name}: ${headers.get(name)}`)}`);
  }
  let command = parts.join(" ");
  if (body !== undefined) command += ` \\\n  -d ${quote(body)}`;
  return command;
}

function logRequest(method, url, headers, body) {
  const path = new URL(url).pathname;
  const li = element("li", { class: "entry" });
  const heading = element("div", { class: "entry-head" });
  const status = element("span", { class: "code" }, "…");
  const copy = element("button", { type: "button", class: "copy" }, "Copy");
  heading.append(element("code", { class: "path" }, `${method} ${path}`), status, copy);
  const command = element("pre", { class: "curl", tabindex: "0",
    "aria-label": `curl command for ${method} ${path}` }, curl(method, url, headers, body));
  const answer = element("pre", { class: "answer", tabindex: "0", "aria-label": "the answer, as the server sent it" });
  li.append(heading, command, answer);
  copy.addEventListener("click", () => copyText(command, copy));
  log.prepend(li);
  while (log.children.length > LOG_LENGTH) log.lastChild.remove();
  return {
    answer(code, text, failed) {
      status.textContent = String(code);
      status.classList.toggle("failed", failed);
      answer.textContent = text;
    },
  };
}

async function copyText(pre, button) {
  try {
    await navigator.clipboard.writeText(pre.textContent);
  } catch {
    const range = document.createRange();
    range.selectNodeContents(pre);
    getSelection().removeAllRanges();
    getSelection().addRange(range);
    document.execCommand("copy");
  }
  button.textContent = "Copied";
  setTimeout(() => (button.textContent = "Copy"), 1200);
}

// ---- Building the forms ----------------------------------------------------------------

function element(tag, attributes = {}, text) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, value);
  if (text !== undefined) node.textContent = text;
  return node;
}

// A group of number inputs named `key` (a vector, a single number, or rows of vectors),
// with its hint line (a quaternion's norm as typed, a matrix's distance from a rotation) and
// its error line. Its inputs carry the JSON pointer of the value they hold.
function numberGroup(owner, spec, labels) {
  const group = element("div", { class: `numbers${spec.rows ? " grid" : ""}`, "data-key": spec.key });
  const hint = element("p", { class: "hint-line", id: `${owner}-${spec.key}-hint`, "aria-live": "polite", hidden: "" });
  const error = element("p", { class: "error", id: `${owner}-${spec.key}-error`, hidden: "" });
  const rows = spec.rows || 1;
  const inputs = [];
  for (let r = 0; r < rows; r++) {
    const row = element("div", { class: "row" });
    labels.forEach((label, c) => {
      const pointer = spec.single ? `/${spec.key}` : spec.rows ? `/${spec.key}/${r}/${c}`
        : `/${spec.key}/${c}`;
      const id = `${owner}-${spec.key}-${r}-${c}`;
      const name = spec.rows ? `row ${r + 1}, column ${c + 1}` : label;
      const cell = element("div", { class: "cell" });
      const caption = element("label", { for: id }, spec.rows ? (r === 0 ? label : "") : label);
      if (spec.rows) caption.setAttribute("aria-hidden", "true");
      const input = element("input", {
        id, type: "text", inputmode: "decimal", autocomplete: "off", spellcheck: "false",
        "data-pointer": pointer, "aria-describedby": `${hint.id} ${error.id}`,
      });
      if (spec.rows) input.setAttribute("aria-label", `${owner} ${name}`);
      cell.append(caption, input);
      row.append(cell);
      inputs.push(input);
    });
    group.append(row);
  }
  group.append(hint, error);
  return { group, inputs, hint, error, spec, owner };
}

const texts = (g) => g.inputs.map((input) => input.value);

// The group's numbers, shaped as the API takes them (a number, a vector, rows); undefined
// where a field is not a number.
function readGroup(g) {
  const parsed = g.inputs.map((input) => parse(input.value));
  if (parsed.some((p) => p.number === undefined)) return undefined;
  const raw = parsed.map((p) => p.number);
  if (g.spec.single) return raw[0];
  if (!g.spec.rows) return raw;
  const n = raw.length / g.spec.rows;
  return Array.from({ length: g.spec.rows }, (_, r) => raw.slice(r * n, (r + 1) * n));
}

function writeGroup(g, value) {
  const flat = g.spec.single ? [value] : g.spec.rows ? value.flat() : value;
  flat.forEach((n, i) => {
    g.inputs[i].value = typeof n === "string" ? n : show(n);
    fit(g.inputs[i]);
  });
  assessGroup(g);
}

// A number longer than its field gets a smaller font rather than being cut off.
function fit(input) {
  input.classList.remove("tight");
  if (input.scrollWidth > input.clientWidth + 1) input.classList.add("tight");
}

// ---- What the page checks itself, as it is typed ---------------------------------------

const norm = (values) => Math.hypot(...values);

function orthonormality(m) {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const dot = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
      worst = Math.max(worst, Math.abs(dot - (i === j ? 1 : 0)));
    }
  }
  const det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
    - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
    + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return { worst, det };
}

// Mark the group's fields (a bad one at once: "x" cannot become a number), say what its
// numbers are so far, and tell whether it holds a complete candidate (`ready`), numbers in
// every field (`complete`), and what the page would say of it on Enter (`problems`).
function assessGroup(g) {
  const parsed = g.inputs.map((input) => parse(input.value));
  g.inputs.forEach((input, i) => {
    if (parsed[i].bad) input.setAttribute("aria-invalid", "true");
    else if (input.dataset.apiInvalid !== "true") input.removeAttribute("aria-invalid");
  });
  const problems = parsed.map((p, i) => (p.number === undefined
    ? { pointer: g.inputs[i].dataset.pointer, message: p.bad || p.partial, bad: Boolean(p.bad) } : null))
    .filter(Boolean);
  const bad = problems.filter((p) => p.bad);
  showPageErrors(g, bad);
  const complete = problems.length === 0;
  const values = parsed.map((p) => p.number);
  let ready = complete;
  g.hint.replaceChildren();
  g.hint.hidden = true;
  g.hint.classList.remove("off");
  if (g.spec.check === "unit") {
    const typed = values.filter((v) => v !== undefined);
    const n = norm(typed);
    ready = complete && Math.abs(n - 1) <= UNIT_TOLERANCE;
    g.hint.hidden = false;
    if (!complete) {
      g.hint.textContent = `‖${g.spec.symbol || "q"}‖ so far: ${show(n)} (${typed.length} of 4 components)`;
    } else if (ready) {
      g.hint.textContent = `‖${g.spec.symbol || "q"}‖ = ${show(n)}: a unit quaternion`;
    } else {
      g.hint.classList.add("off");
      g.hint.textContent = `‖${g.spec.symbol || "q"}‖ = ${show(n)}: not a unit quaternion yet; Enter sends it as it is. `;
      if (n > 0 && Number.isFinite(n) && g.normalize) {
        const button = element("button", { type: "button", class: "normalize" }, "Normalize");
        button.addEventListener("click", () => track(() => g.normalize().catch((e) => groupProblem(g, e))));
        g.hint.append(button);
      }
    }
  } else if (g.spec.check === "rotation" && complete) {
    const m = readGroup(g);
    const { worst, det } = orthonormality(m);
    ready = worst <= MATRIX_TOLERANCE && det > 0;
    if (!ready) {
      g.hint.hidden = false;
      g.hint.classList.add("off");
      g.hint.textContent = `Not a rotation matrix: max |RᵀR − I| = ${worst.toPrecision(3)}, `
        + `det = ${det.toPrecision(3)}; Enter sends it as it is. `;
      if (g.orthonormalize) {
        const button = element("button", { type: "button", class: "orthonormalize" }, "Orthonormalize");
        button.addEventListener("click", () => track(() => g.orthonormalize().catch((e) => groupProblem(g, e))));
        g.hint.append(button);
      }
    }
  } else if (g.spec.check === "nonzero" && complete) {
    ready = values.some((v) => v !== 0);
    if (!ready) {
      g.hint.hidden = false;
      g.hint.classList.add("off");
      g.hint.textContent = "The axis is zero: a rotation needs a direction.";
    }
  }
  return { ready, complete, problems };
}

// The page's own errors of a group: its fields that cannot be numbers (or, on Enter, are
// not yet), each with its pointer; the API's errors take the line once it has answered.
function showPageErrors(g, problems) {
  g.error.querySelectorAll(".page").forEach((node) => node.remove());
  for (const { pointer, message } of problems) {
    g.error.append(element("span", { class: "message page" }, `${pointer}: ${message}`));
  }
  g.error.hidden = g.error.children.length === 0;
}

// What the API (or the connection) said of a call made for one group (Normalize...).
function groupProblem(g, problem) {
  const items = problem instanceof VersorError && problem.errors.length
    ? problem.errors.map((e) => e.message) : [problem?.detail || problem?.message || String(problem)];
  for (const message of items) g.error.append(element("span", { class: "message api" }, message));
  g.error.hidden = false;
}

function assessPanel(panel) {
  const results = Object.values(panel.groups).map(assessGroup);
  return {
    ready: results.every((r) => r.ready),
    complete: results.every((r) => r.complete),
    problems: results.flatMap((r) => r.problems),
  };
}

// Wire a panel's inputs: a complete candidate is sent a pause after the last keystroke,
// anything else sends nothing (and cancels what was about to go); Enter sends the numbers as
// they are, or says which fields are not numbers.
function listen(panel, key, run) {
  const onInput = (input) => {
    fit(input);
    const { ready } = assessPanel(panel);
    if (ready) later(key, run);
    else cancel(key);
  };
  panel.fieldset.addEventListener("input", (event) => {
    if (event.target.matches("input[type='text']")) onInput(event.target);
  });
  panel.fieldset.addEventListener("keydown", (event) => {
    if (event.key !== "Enter" || !event.target.matches("input[type='text']")) return;
    event.preventDefault();
    const { complete, problems } = assessPanel(panel);
    if (complete) {
      cancel(key);
      track(run);
      return;
    }
    for (const g of Object.values(panel.groups)) {
      showPageErrors(g, problems.filter((p) => g.inputs.some((i) => i.dataset.pointer === p.pointer)));
      for (const input of g.inputs) {
        if (problems.some((p) => p.pointer === input.dataset.pointer)) input.setAttribute("aria-invalid", "true");
      }
    }
  });
}

// ---- Representations -------------------------------------------------------------------

const forms = {};

function buildRepresentation(entry) {
  const fieldset = element("fieldset", { class: "card", id: `form-${entry.id}` });
  const legend = element("legend", {}, entry.title);
  fieldset.append(legend);
  const form = { entry, fieldset, groups: {}, options: {} };
  if (entry.from?.flag) {
    form.flag = element("span", { class: "flag", id: `${entry.id}-flag`, hidden: "" });
    legend.append(" ", form.flag);
  }
  const optionRow = element("div", { class: "options" });
  for (const option of entry.options || []) {
    const id = `${entry.id}-${option.key}`;
    const wrap = element("div", { class: `option ${option.kind}` });
    let input;
    if (option.kind === "select") {
      input = element("select", { id });
      let group = null;
      for (const [value, text, heading] of option.choices()) {
        if (heading && heading !== group?.label) input.append(group = element("optgroup", { label: heading }));
        (group || input).append(element("option", { value }, text));
      }
      if (option.initial) input.value = option.initial;
      wrap.append(element("label", { for: id }, option.label), input);
    } else {
      input = element("input", { id, type: "checkbox" });
      input.checked = option.initial;
      wrap.append(input, element("label", { for: id }, option.label));
    }
    form.options[option.key] = input;
    input.addEventListener("change", () => track(() => optionChanged(form, option.key)));
    optionRow.append(wrap);
  }
  const body = element("div", { class: "groups" });
  form.body = body;
  fieldset.append(body);
  if (optionRow.children.length) fieldset.append(optionRow);
  form.note = element("p", { class: "note", hidden: "" });
  form.formError = element("p", { class: "error", hidden: "" });
  fieldset.append(form.note, form.formError);
  renderGroups(form);
  listen(form, entry.id, () => update(entry.id));
  const paths = [...(entry.to?.paths || []), entry.from?.path].filter(Boolean);
  const missing = paths.filter((p) => !offered(p));
  form.enabled = missing.length === 0;
  if (!form.enabled) {
    fieldset.disabled = true;
    fieldset.classList.add("unavailable");
    fieldset.dataset.missing = missing.join(" ");
    showNote(form, `This server does not offer ${missing.map((p) => `POST ${p}`).join(" and ")} yet.`);
  }
  forms[entry.id] = form;
  return fieldset;
}

function optionValues(form) {
  const values = {};
  for (const [key, input] of Object.entries(form.options)) {
    values[key] = input.type === "checkbox" ? input.checked : input.value;
  }
  return values;
}

// (Re)build the number inputs of a form: their labels may depend on its options.
function renderGroups(form) {
  const keep = {};
  for (const [key, g] of Object.entries(form.groups)) keep[key] = texts(g);
  form.body.replaceChildren();
  form.groups = {};
  const options = optionValues(form);
  for (const spec of form.entry.numbers) {
    const g = numberGroup(form.entry.id, spec, spec.labels(options));
    if (keep[spec.key]) g.inputs.forEach((input, i) => (input.value = keep[spec.key][i] ?? ""));
    form.groups[spec.key] = g;
    form.body.append(g.group);
  }
  if (form.groups.quaternion) {
    form.groups.quaternion.normalize = async () => {
      const g = form.groups.quaternion;
      writeGroup(g, await versor.normalize(readGroup(g), o()));
      await update("quaternion");
    };
  }
  if (form.groups.matrix) {
    // The nearest rotation (the API's orthonormalize), shown as its matrix in this form.
    form.groups.matrix.orthonormalize = async () => {
      const g = form.groups.matrix;
      clearErrors(form);
      try {
        const q = await versor.fromMatrix(readGroup(g), o({ orthonormalize: true }));
        writeGroup(g, await versor.toMatrix(q, o()));
      } catch (problem) {
        showProblem(form, problem);
        return;
      }
      await update("matrix");
    };
  }
  for (const g of Object.values(form.groups)) assessGroup(g);
}

function readForm(form) {
  const values = optionValues(form);
  for (const [key, g] of Object.entries(form.groups)) values[key] = readGroup(g);
  return values;
}

function writeForm(form, values) {
  for (const [key, value] of Object.entries(values)) if (form.groups[key]) writeGroup(form.groups[key], value);
}

function showNote(form, text) {
  form.note.textContent = text;
  form.note.hidden = !text;
}

// What a form's `from` answer says beside its numbers: its flag (in the legend) and note.
function showRemarks(form, answer, source = false) {
  const from = form.entry.from;
  showNote(form, answer && from?.note ? from.note(answer, source) : "");
  if (!form.flag) return;
  const flag = answer && from.flag ? from.flag(answer) : "";
  form.flag.textContent = flag;
  form.flag.hidden = !flag;
  form.fieldset.classList.toggle("flagged", Boolean(flag));
}

// ---- Errors as the API gives them ------------------------------------------------------

function clearErrors(panel) {
  for (const g of Object.values(panel.groups)) {
    g.error.querySelectorAll(".api").forEach((node) => node.remove());
    g.error.hidden = g.error.children.length === 0;
    for (const input of g.inputs) {
      delete input.dataset.apiInvalid;
      if (!parse(input.value).bad) input.removeAttribute("aria-invalid");
    }
  }
  panel.formError.hidden = true;
  panel.formError.textContent = "";
  panel.fieldset.classList.remove("stale", "invalid");
}

// Show an error's items next to the inputs their pointers name (through `rename`, which maps
// a request's pointer prefix to a group key), and its detail when none matches.
function showProblem(panel, problem, rename = (p) => p) {
  panel.fieldset.classList.add("invalid");
  if (!(problem instanceof VersorError)) {
    panel.formError.hidden = false;
    panel.formError.textContent = problem instanceof ConnectionFailed
      ? `No answer from the service: ${problem.message}` : String(problem?.message || problem);
    return [];
  }
  const errors = problem.errors || [];
  let placed = false;
  for (const { pointer, parameter, message } of errors) {
    const where = rename(pointer ?? "");
    const key = where.split("/")[1];
    const g = panel.groups[key];
    if (!g) continue;
    placed = true;
    for (const input of g.inputs) {
      if (input.dataset.pointer === where || input.dataset.pointer.startsWith(`${where}/`)
        || where.startsWith(`${input.dataset.pointer}/`)) {
        input.setAttribute("aria-invalid", "true");
        input.dataset.apiInvalid = "true";
      }
    }
    g.error.hidden = false;
    g.error.append(element("span", { class: "message api" }, message ?? parameter ?? ""));
  }
  if (!placed) {
    panel.formError.hidden = false;
    panel.formError.textContent = problem.detail || problem.message;
  }
  return errors;
}

// ---- Work in flight ----------------------------------------------------------------------

let generation = 0;
const status = document.getElementById("status");

// Work not yet answered (debounced edits and their requests), in body[data-pending], so
// that whoever drives the page (the browser test) can wait until it has settled.
let pending = 0;
function settle(delta) {
  pending += delta;
  document.body.dataset.pending = String(pending);
}
async function track(work) {
  settle(1);
  try {
    return await work();
  } finally {
    settle(-1);
  }
}
const timers = {};
function later(key, work) {
  if (timers[key]) clearTimeout(timers[key]);
  else settle(1);
  timers[key] = setTimeout(async () => {
    timers[key] = null;
    try {
      await work();
    } finally {
      settle(-1);
    }
  }, DEBOUNCE_MS);
}
function cancel(key) {
  if (!timers[key]) return;
  clearTimeout(timers[key]);
  timers[key] = null;
  settle(-1);
}

// ---- Updating every form from one ------------------------------------------------------

async function update(sourceId) {
  const mine = ++generation;
  const source = forms[sourceId];
  const values = readForm(source);
  if (Object.values(source.groups).some((g) => readGroup(g) === undefined)) return;
  const others = Object.values(forms).filter((f) => f !== source && f.enabled);
  for (const form of Object.values(forms)) clearErrors(form);
  let q;
  try {
    q = source.entry.to ? await source.entry.to.run(values) : values.quaternion;
  } catch (problem) {
    if (mine !== generation) return;
    refused(source, others, problem);
    return;
  }
  // The source's own `from` too when it has a note to give (gimbal lock).
  const targets = others.filter((f) => f.entry.from || f.entry.id === "quaternion");
  if (source.entry.from?.note) targets.push(source);
  const answers = await Promise.allSettled(targets.map((f) => (f.entry.from
    ? f.entry.from.run(q, optionValues(f)) : Promise.resolve(null))));
  if (mine !== generation) return;
  const failed = answers.find((a) => a.status === "rejected");
  if (failed) {
    refused(source, others, failed.reason);
    return;
  }
  targets.forEach((form, i) => {
    const answer = answers[i].value;
    if (form === source) {
      showRemarks(form, answer, true);
      return;
    }
    if (form.entry.id === "quaternion") writeForm(form, { quaternion: q });
    else writeForm(form, form.entry.from.read(answer));
    showRemarks(form, answer);
  });
  if (source.entry.from?.note === undefined) showRemarks(source, null);
  state.current = q;
  showCurrent();
  status.textContent = `Updated from the ${source.entry.title.toLowerCase()}.`;
}

function refused(source, others, problem) {
  showProblem(source, problem);
  for (const form of [source, ...others]) showRemarks(form, null);
  for (const form of others) form.fieldset.classList.add("stale");
  status.textContent = `${source.entry.title}: the API refused it.`;
}

// An option changed: the order is the page's; the others redisplay their own form.
async function optionChanged(form, key) {
  if (key === "order") {
    const reorder = (g) => (state.order === "wxyz"
      ? [texts(g)[1], texts(g)[2], texts(g)[3], texts(g)[0]]
      : [texts(g)[3], texts(g)[0], texts(g)[1], texts(g)[2]]);
    const quaternionGroups = [form.groups.quaternion, ...pairGroups(), ...transformRotationGroups()];
    const reordered = quaternionGroups.map(reorder);
    const previous = state.current && toWxyz(state.current);
    state.order = form.options.order.value;
    if (previous) state.current = fromWxyz(previous);
    renderGroups(form);
    buildPair();
    buildTransformFields();
    [form.groups.quaternion, ...pairGroups(), ...transformRotationGroups()]
      .forEach((g, i) => writeGroup(g, reordered[i]));
    await Promise.all([runPair(), runTransform()]);
    return;
  }
  renderGroups(form);
  if (!state.current || !form.enabled) return;
  clearErrors(form);
  try {
    const answer = await form.entry.from.run(state.current, optionValues(form));
    writeForm(form, form.entry.from.read(answer));
    showRemarks(form, answer);
  } catch (problem) {
    showRemarks(form, null);
    showProblem(form, problem);
  }
}

// ---- The 3D view -----------------------------------------------------------------------

const canvas = document.getElementById("view");
const caption = document.getElementById("view-caption");
const backToCurrent = document.getElementById("view-current");
const view = new window.RotationView(canvas);

function draw(q, what) {
  const [w0, x0, y0, z0] = toWxyz(q);
  const s = w0 < 0 ? -1 : 1;
  const [w, x, y, z] = [w0 * s, x0 * s, y0 * s, z0 * s];
  const sine = Math.hypot(x, y, z);
  const angle = 2 * Math.atan2(sine, w);
  const axis = sine > 0 ? [x / sine, y / sine, z / sine] : null;
  view.set([w, x, y, z], axis, angle);
  const degrees = (angle * 180 / Math.PI).toFixed(1);
  canvas.setAttribute("aria-label", axis
    ? `3D view of ${what}: the aircraft turned by ${degrees} degrees about the axis ${axis.map((c) => c.toFixed(3)).join(", ")}`
    : `3D view of ${what}: the aircraft unrotated`);
}

// The view draws the forms' rotation, or says plainly that it draws another.
function showCurrent() {
  if (!state.current) return;
  state.viewing = "current";
  draw(state.current, "the forms' rotation");
  caption.textContent = "The rotation of the forms.";
  caption.classList.remove("other");
  backToCurrent.hidden = true;
}

function showSlerp(q, t) {
  state.viewing = "slerp";
  draw(q, `slerp(q1, q2, ${t.toFixed(2)})`);
  caption.textContent = `Drawing slerp(q1, q2, ${t.toFixed(2)}) from the API, not the rotation of the forms.`;
  caption.classList.add("other");
  backToCurrent.hidden = false;
}

// ---- Two rotations ---------------------------------------------------------------------

const pairFields = document.getElementById("pair-fields");
const pairForm = { groups: {}, fieldset: document.getElementById("pair-inputs") };
const pairGroups = () => [pairForm.groups.q1, pairForm.groups.q2].filter(Boolean);
const operationForms = {};

function buildPair() {
  const keep = pairGroups().map(texts);
  pairFields.replaceChildren();
  pairForm.groups = {};
  ["q1", "q2"].forEach((key, i) => {
    const g = numberGroup("pair", { key, check: "unit", symbol: key }, orderLabels());
    g.group.prepend(element("p", { class: "group-title" }, key));
    if (keep[i]) g.inputs.forEach((input, j) => (input.value = keep[i][j]));
    g.normalize = async () => {
      writeGroup(g, await versor.normalize(readGroup(g), o()));
      await runPair();
    };
    pairForm.groups[key] = g;
    pairFields.append(g.group);
    assessGroup(g);
  });
}

Object.assign(pairForm, { formError: element("p", { class: "error", hidden: "" }) });
pairForm.fieldset.append(pairForm.formError);

function buildOperations() {
  for (const operation of PAIR_OPERATIONS) {
    const fieldset = document.getElementById(operation.id);
    const outputs = document.getElementById(`${operation.id}-outputs`);
    const sample = operation.requests({ q1: [], q2: [], t: 0 });
    const rows = sample.map((r) => {
      const id = `${operation.id}-${outputs.children.length}`;
      const row = element("div", { class: "output" });
      row.append(element("span", { class: "output-label", id: `${id}-label` }, r.output));
      const value = element("output", { id, "aria-labelledby": `${id}-label` }, "");
      const use = element("button", { type: "button", class: "use" }, "Use as current");
      use.addEventListener("click", () => useAsCurrent(value.dataset.value));
      row.append(value, use);
      outputs.append(row);
      return { value, use };
    });
    const enabled = offered(operation.path);
    if (!enabled) disable(fieldset, [operation.path]);
    operationForms[operation.id] = { operation, rows, enabled, fieldset };
  }
}

function disable(fieldset, paths) {
  fieldset.disabled = true;
  fieldset.classList.add("unavailable");
  fieldset.dataset.missing = paths.join(" ");
  const note = fieldset.querySelector(".note") || element("p", { class: "note" });
  note.hidden = false;
  note.textContent = `This server does not offer ${paths.map((p) => `POST ${p}`).join(" and ")} yet.`;
  if (!note.parentNode) fieldset.append(note);
}

function useAsCurrent(json) {
  if (!json) return;
  writeGroup(forms.quaternion.groups.quaternion, JSON.parse(json));
  track(() => update("quaternion"));
}

const slider = document.getElementById("slerp-t");
const sliderValue = document.getElementById("slerp-t-value");
// The newest run of each operation: a slider move (slerp only) does not drop the answers of
// an edit's run (compose too), only those of an older slerp.
let pairRuns = 0;
const latestRun = {};

async function runPair(only) {
  const q1 = readGroup(pairForm.groups.q1);
  const q2 = readGroup(pairForm.groups.q2);
  if (q1 === undefined || q2 === undefined) return;
  const mine = ++pairRuns;
  const p = { q1, q2, t: Number(slider.value) };
  clearErrors(pairForm);
  const runs = Object.values(operationForms).filter((f) => f.enabled && (!only || f.operation.id === only));
  for (const f of runs) latestRun[f.operation.id] = mine;
  const jobs = runs.flatMap((f) => f.operation.requests(p).map((r, i) => ({ f, r, row: f.rows[i] })));
  const answers = await Promise.allSettled(jobs.map((j) => j.r.run()));
  let shown = false;
  jobs.forEach((job, i) => {
    if (latestRun[job.f.operation.id] !== mine) return;
    const a = answers[i];
    if (a.status === "fulfilled") {
      job.row.value.textContent = `[${a.value.map(show).join(", ")}]`;
      job.row.value.dataset.value = JSON.stringify(a.value);
      // The view follows slerp while the slider or Play moves it, and says so.
      if (job.r.view && only === "slerp") showSlerp(a.value, p.t);
    } else {
      job.row.value.textContent = "—";
      job.row.value.dataset.value = "";
      if (!shown) {
        shown = true;
        showProblem(pairForm, a.reason, renamer(job.r.pointers));
      }
    }
  });
}

const renamer = (pointers) => (pointer) => {
  for (const [prefix, key] of Object.entries(pointers)) {
    if (pointer === prefix || pointer.startsWith(`${prefix}/`)) return `/${key}${pointer.slice(prefix.length)}`;
  }
  return pointer;
};

function wirePair() {
  listen(pairForm, "pair", () => runPair());
  document.getElementById("q1-current").addEventListener("click", () => fromCurrent("q1"));
  document.getElementById("q2-current").addEventListener("click", () => fromCurrent("q2"));
  backToCurrent.addEventListener("click", () => showCurrent());
  slider.addEventListener("input", () => {
    sliderValue.textContent = Number(slider.value).toFixed(2);
    track(() => runPair("slerp"));
  });
  const play = document.getElementById("slerp-play");
  let playing = false;
  play.addEventListener("click", () => {
    if (playing) {
      playing = false;
      return;
    }
    track(animate);
  });
  async function animate() {
    playing = true;
    play.textContent = "Stop";
    play.setAttribute("aria-pressed", "true");
    for (let step = 0; step <= 50 && playing; step++) {
      slider.value = String(step / 50);
      sliderValue.textContent = (step / 50).toFixed(2);
      const started = performance.now();
      await runPair("slerp");
      await new Promise((r) => setTimeout(r, Math.max(0, 40 - (performance.now() - started))));
    }
    playing = false;
    play.textContent = "Play";
    play.setAttribute("aria-pressed", "false");
  }
}

function fromCurrent(key) {
  if (!state.current) return;
  writeGroup(pairForm.groups[key], state.current);
  track(() => runPair());
}

// ---- The rigid transform ---------------------------------------------------------------

const transformPanel = { groups: {}, fieldset: document.getElementById("transform-inputs") };
const screwPanel = { groups: {}, fieldset: document.getElementById("screw") };
const transformCanvas = document.getElementById("transform-view");
const transformCaption = document.getElementById("transform-caption");
const transformView = new window.TransformView(transformCanvas);
const screwSlider = document.getElementById("screw-s");
const screwValue = document.getElementById("screw-s-value");
const transformRotationGroups = () => [transformPanel.groups.rotation, screwPanel.groups.rotation].filter(Boolean);
const transformState = { enabled: false, screw: false, pose: null, trail: [], t1: null, t2: null };

function buildTransformFields() {
  for (const [panel, holder, key] of [[transformPanel, "transform-fields", "t1"], [screwPanel, "screw-fields", "t2"]]) {
    const keep = {};
    for (const [name, g] of Object.entries(panel.groups)) keep[name] = texts(g);
    const container = document.getElementById(holder);
    container.replaceChildren();
    panel.groups = {};
    const rotation = numberGroup(key, { key: "rotation", check: "unit", symbol: `q of ${key.toUpperCase()}` }, orderLabels());
    rotation.group.prepend(element("p", { class: "group-title" }, `rotation of ${key.toUpperCase()} (unit quaternion)`));
    const translation = numberGroup(key, { key: "translation" }, ["x", "y", "z"]);
    translation.group.prepend(element("p", { class: "group-title" }, `translation of ${key.toUpperCase()}`));
    for (const [name, g] of [["rotation", rotation], ["translation", translation]]) {
      if (keep[name]) g.inputs.forEach((input, i) => (input.value = keep[name][i]));
      panel.groups[name] = g;
      container.append(g.group);
      assessGroup(g);
    }
    rotation.normalize = async () => {
      writeGroup(rotation, await versor.normalize(readGroup(rotation), o()));
      await runTransform();
    };
  }
}

Object.assign(transformPanel, { formError: element("p", { class: "error", hidden: "" }) });
transformPanel.fieldset.append(transformPanel.formError);
Object.assign(screwPanel, { formError: element("p", { class: "error", hidden: "" }) });
screwPanel.fieldset.append(screwPanel.formError);

const pose = (panel) => ({ rotation: readGroup(panel.groups.rotation), translation: readGroup(panel.groups.translation) });
const outputOf = (id) => document.getElementById(id);

function showOutput(id, value, text) {
  const node = outputOf(id);
  node.textContent = text ?? (value === undefined ? "—" : `[${value.map(show).join(", ")}]`);
  node.dataset.value = value === undefined ? "" : JSON.stringify(value);
}

function showMatrix4(matrix) {
  const cells = document.querySelectorAll("#transform-matrix output");
  cells.forEach((cell, i) => {
    const value = matrix?.[Math.floor(i / 4)][i % 4];
    cell.textContent = value === undefined ? "—" : show(value);
  });
  document.getElementById("transform-matrix").dataset.value = matrix ? JSON.stringify(matrix) : "";
}

let transformRuns = 0;

// T1's matrix, dual quaternion and exponential coordinates; then the screw motion.
async function runTransform() {
  if (!transformState.enabled) return;
  const t1 = pose(transformPanel);
  if (t1.rotation === undefined || t1.translation === undefined) return;
  const mine = ++transformRuns;
  clearErrors(transformPanel);
  const answers = await Promise.allSettled([
    versor.transformToMatrix(t1.rotation, t1.translation, o()),
    versor.transformToDualQuaternion(t1.rotation, t1.translation, o()),
    versor.transformToExpCoords(t1.rotation, t1.translation, o()),
  ]);
  if (mine !== transformRuns) return;
  const failed = answers.find((a) => a.status === "rejected");
  if (failed) {
    showProblem(transformPanel, failed.reason);
    showMatrix4(undefined);
    showOutput("transform-dual-quaternion", undefined);
    showOutput("transform-exp-coords", undefined);
    return;
  }
  const [matrix, dual, exp] = answers.map((a) => a.value);
  showMatrix4(matrix);
  showOutput("transform-dual-quaternion", dual);
  showOutput("transform-exp-coords", exp);
  transformState.t1 = t1;
  await runScrew(true);
}

let screwRuns = 0;

// The pose at s of the screw motion from T1 to T2 (and, when a pose changed, its trail).
async function runScrew(posesChanged) {
  if (!transformState.enabled || !transformState.screw) {
    drawTransform();
    return;
  }
  const t1 = pose(transformPanel);
  const t2 = pose(screwPanel);
  if ([t1.rotation, t1.translation, t2.rotation, t2.translation].includes(undefined)) return;
  const mine = ++screwRuns;
  const s = Number(screwSlider.value);
  clearErrors(screwPanel);
  const keyframes = [[0, 1], [t1.rotation, t2.rotation], [t1.translation, t2.translation]];
  const calls = [versor.transformInterpolate(...keyframes, s, o({ method: "screw" }))];
  if (posesChanged) calls.push(versor.transformInterpolate(...keyframes, TRAIL, o({ method: "screw" })));
  const answers = await Promise.allSettled(calls);
  if (mine !== screwRuns) return;
  const failed = answers.find((a) => a.status === "rejected");
  if (failed) {
    showProblem(screwPanel, failed.reason, renamer({ "/rotation/1": "rotation", "/translation/1": "translation" }));
    showOutput("screw-rotation", undefined);
    showOutput("screw-translation", undefined);
    return;
  }
  const at = answers[0].value;
  showOutput("screw-rotation", at.rotation);
  showOutput("screw-translation", at.translation);
  transformState.pose = at;
  transformState.t1 = t1;
  transformState.t2 = t2;
  if (posesChanged) transformState.trail = answers[1].value.translation;
  drawTransform();
}

function drawTransform() {
  const { t1, t2, pose: at, trail } = transformState;
  if (!t1) return;
  const s = Number(screwSlider.value);
  const frames = [{ q: toWxyz(t1.rotation), t: t1.translation, label: "T1", ghost: true }];
  if (t2) frames.push({ q: toWxyz(t2.rotation), t: t2.translation, label: "T2", ghost: true });
  const body = at ? { q: toWxyz(at.rotation), t: at.translation } : { q: toWxyz(t1.rotation), t: t1.translation };
  transformView.set({ body, frames, trail: at ? trail : [] });
  const where = `(${body.t.map((c) => c.toFixed(3)).join(", ")})`;
  const text = at
    ? `The body frame at s = ${s.toFixed(2)} of the screw motion from T1 (s = 0) to T2 (s = 1), its origin at ${where}.`
    : `The body frame moved by T1, its origin at ${where}.`;
  transformCaption.textContent = text;
  transformCanvas.setAttribute("aria-label", `3D view: ${text}`);
}

function buildTransform() {
  const enabled = TRANSFORM_PATHS.every(offered);
  transformState.enabled = enabled;
  transformState.screw = enabled && offered(SCREW_PATH);
  buildTransformFields();
  const matrix = document.getElementById("transform-matrix");
  for (let i = 0; i < 16; i++) {
    matrix.append(element("output", { "aria-label": `row ${Math.floor(i / 4) + 1}, column ${(i % 4) + 1}` }, "—"));
  }
  if (!enabled) {
    for (const id of ["transform-inputs", "transform-outputs", "screw"]) {
      disable(document.getElementById(id), TRANSFORM_PATHS.filter((p) => !offered(p)));
    }
    return;
  }
  if (!transformState.screw) disable(screwPanel.fieldset, [SCREW_PATH]);
  for (const [panel, g] of [["t1", INITIAL_POSES.t1], ["t2", INITIAL_POSES.t2]]) {
    const target = panel === "t1" ? transformPanel : screwPanel;
    writeGroup(target.groups.rotation, g.rotation);
    writeGroup(target.groups.translation, g.translation);
  }
  listen(transformPanel, "transform", () => runTransform());
  listen(screwPanel, "screw", () => runScrew(true));
  screwSlider.addEventListener("input", () => {
    screwValue.textContent = Number(screwSlider.value).toFixed(2);
    track(() => runScrew(false));
  });
}

// ---- Start -----------------------------------------------------------------------------

async function start() {
  try {
    const response = await fetch(new URL("openapi.json", document.baseURI));
    state.spec = await response.json();
  } catch (error) {
    status.textContent = `Could not read the service's openapi.json: ${error}`;
    return;
  }
  const container = document.getElementById("representations");
  for (const entry of REPRESENTATIONS) container.append(buildRepresentation(entry));
  buildPair();
  buildOperations();
  wirePair();
  buildTransform();
  pairGroups().forEach((g, i) => writeGroup(g, INITIAL_PAIR[`q${i + 1}`]));
  writeForm(forms[INITIAL.source], INITIAL.values);
  await track(async () => {
    await update(INITIAL.source);
    await Promise.all([runPair(), runTransform()]);
  });
  document.body.dataset.ready = "true";
}

// A number's field that became narrower (a phone turned, a window resized) shrinks its font.
addEventListener("resize", () => document.querySelectorAll(".numbers input").forEach(fit));

start();
