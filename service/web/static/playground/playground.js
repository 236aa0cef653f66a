// The versor playground: every number it shows is an answer of the versor API.
//
// REPRESENTATIONS has one entry per form of a rotation: its inputs, the request that turns
// the form into a quaternion (`to`) and the request that turns a quaternion into the form
// (`from`). Editing a form sends its `to` request, then the `from` request of every other
// form. PAIR_OPERATIONS does the same for what takes two rotations (compose, slerp). A form
// or operation whose paths the server's /openapi.json does not list is shown disabled, so
// the page works with any version of the service.
//
// Numbers travel as typed: the text of each input is sent as a JSON number when it is one
// and as a string otherwise, so that what is wrong with it is said by the API, not the page.
"use strict";

(function () {
  // ---- The table ------------------------------------------------------------------------

  const EULER_SEQUENCES = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
    "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

  const REPRESENTATIONS = [
    {
      id: "quaternion",
      title: "Unit quaternion",
      numbers: [{ key: "quaternion", labels: () => orderLabels() }],
      options: [{
        key: "order", kind: "select", label: "order",
        choices: () => [["wxyz", "w, x, y, z (scalar first)"], ["xyzw", "x, y, z, w (scalar last)"]],
      }],
      // The quaternion is its own form: checked by the requests that use it.
    },
    {
      id: "axis-angle",
      title: "Axis and angle",
      numbers: [{ key: "axis", labels: () => ["x", "y", "z"] },
        { key: "angle", labels: () => ["angle (rad)"], single: true }],
      to: { path: "/v1/rotations/from-axis-angle", body: (v) => ({ axis: v.axis, angle: v.angle }) },
      from: { path: "/v1/rotations/to-axis-angle", body: (q) => ({ quaternion: q }),
        read: (a) => ({ axis: a.axis, angle: a.angle }) },
    },
    {
      id: "matrix",
      title: "Rotation matrix",
      numbers: [{ key: "matrix", labels: () => ["x", "y", "z"], rows: 3 }],
      to: { path: "/v1/rotations/from-matrix", body: (v) => ({ matrix: v.matrix }) },
      from: { path: "/v1/rotations/to-matrix", body: (q) => ({ quaternion: q }),
        read: (a) => ({ matrix: a.matrix }) },
    },
    {
      id: "euler",
      title: "Euler angles",
      numbers: [{ key: "angles", labels: (v) => [...v.sequence].map((c) => `about ${c}`) }],
      options: [
        { key: "sequence", kind: "select", label: "sequence", choices: () => eulerSequences() },
        { key: "degrees", kind: "checkbox", label: "degrees", initial: true },
      ],
      to: { path: "/v1/rotations/from-euler",
        body: (v) => ({ sequence: v.sequence, angles: v.angles, degrees: v.degrees }) },
      from: { path: "/v1/rotations/to-euler",
        body: (q, v) => ({ quaternion: q, sequence: v.sequence, degrees: v.degrees }),
        read: (a) => ({ angles: a.angles }),
        note: (a) => (a.gimbal_lock
          ? "Gimbal lock: the first and third rotations turn about one line here, so the "
            + "angles are not unique (the API answers one choice of them)." : "") },
    },
    {
      id: "rotation-vector",
      title: "Rotation vector",
      numbers: [{ key: "rotation_vector", labels: () => ["x", "y", "z"] }],
      options: [{ key: "degrees", kind: "checkbox", label: "degrees", initial: false }],
      to: { path: "/v1/rotations/from-rotation-vector",
        body: (v) => ({ rotation_vector: v.rotation_vector, degrees: v.degrees }) },
      from: { path: "/v1/rotations/to-rotation-vector",
        body: (q, v) => ({ quaternion: q, degrees: v.degrees }),
        read: (a) => ({ rotation_vector: a.rotation_vector }) },
    },
  ];

  // q1 and q2 are in the page's quaternion order; `pointers` maps the problem pointers of
  // each request to the input they name.
  const PAIR_OPERATIONS = [
    {
      id: "compose",
      path: "/v1/rotations/compose",
      requests: (p) => [
        { output: "q2·q1 (q1, then q2)", body: { rotations: [p.q1, p.q2] },
          pointers: { "/rotations/0": "q1", "/rotations/1": "q2" } },
        { output: "q1·q2 (q2, then q1)", body: { rotations: [p.q2, p.q1] },
          pointers: { "/rotations/0": "q2", "/rotations/1": "q1" } },
      ],
    },
    {
      id: "slerp",
      path: "/v1/rotations/slerp",
      requests: (p) => [
        { output: "slerp(q1, q2, t)", body: { start: p.q1, end: p.q2, t: p.t },
          pointers: { "/start": "q1", "/end": "q2" }, view: true },
      ],
    },
  ];

  const INITIAL = { source: "axis-angle", values: { axis: ["1", "2", "3"], angle: "1.2" } };
  const INITIAL_PAIR = { q1: ["0.7071067811865476", "0.7071067811865476", "0", "0"],
    q2: ["0.7071067811865476", "0", "0", "0.7071067811865476"] };

  // ---- Numbers as typed ------------------------------------------------------------------

  class Raw {
    constructor(text) { this.text = String(text).trim(); }
  }
  const JSON_NUMBER = /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?$/;

  function serialize(value) {
    if (value instanceof Raw) {
      return JSON_NUMBER.test(value.text) ? value.text : JSON.stringify(value.text);
    }
    if (Array.isArray(value)) return `[${value.map(serialize).join(", ")}]`;
    if (value && typeof value === "object") {
      return `{${Object.entries(value).filter(([, v]) => v !== undefined)
        .map(([k, v]) => `${JSON.stringify(k)}: ${serialize(v)}`).join(", ")}}`;
    }
    return JSON.stringify(value);
  }
  const show = (n) => (n instanceof Raw ? n.text : Object.is(n, -0) ? "-0" : String(n));
  const numeric = (n) => (n instanceof Raw ? Number(n.text) : n);

  // ---- The page's quaternion order -------------------------------------------------------

  const state = { order: "wxyz", spec: null, current: null, values: {} };
  const orderLabels = () => (state.order === "wxyz" ? ["w", "x", "y", "z"] : ["x", "y", "z", "w"]);
  const toWxyz = (q) => (state.order === "wxyz" ? q : [q[3], q[0], q[1], q[2]]);
  const fromWxyz = (q) => (state.order === "wxyz" ? q : [q[1], q[2], q[3], q[0]]);
  const QUATERNION_FIELDS = ["quaternion", "start", "end"];

  // ---- What the server offers ------------------------------------------------------------

  const offered = (path) => Boolean(state.spec && state.spec.paths && state.spec.paths[path]);

  function requestSchema(path) {
    const ref = state.spec?.paths?.[path]?.post?.requestBody?.content?.["application/json"]
      ?.schema?.$ref;
    return ref ? state.spec.components.schemas[ref.split("/").pop()] : null;
  }

  function eulerSequences() {
    const property = requestSchema("/v1/rotations/from-euler")?.properties?.sequence;
    const listed = property?.enum || property?.anyOf?.flatMap((s) => s.enum || []);
    const names = listed && listed.length ? listed : EULER_SEQUENCES;
    return names.map((s) => [s, s]);
  }

  // ---- Requests --------------------------------------------------------------------------

  class Problem extends Error {
    constructor(document, status) {
      super(document?.detail || `HTTP ${status}`);
      this.document = document;
      this.status = status;
    }
  }

  // POST a JSON body to `path`, in the page's quaternion order: with "order": "xyzw" where
  // the request model takes it, else reordered here both ways. Logs the request as curl.
  async function call(path, body) {
    let send = { ...body };
    let reorder = false;
    if (state.order === "xyzw") {
      if (requestSchema(path)?.properties?.order) {
        send.order = "xyzw";
      } else {
        reorder = true;
        for (const key of QUATERNION_FIELDS) if (send[key]) send[key] = toWxyz(send[key]);
        if (send.rotations) send.rotations = send.rotations.map(toWxyz);
      }
    }
    const text = serialize(send);
    const item = logRequest(path, text);
    let response;
    let answer;
    try {
      response = await fetch(new URL(path.slice(1), base()), {
        method: "POST", headers: { "content-type": "application/json" }, body: text,
      });
      answer = await response.json();
    } catch (error) {
      item.answer("no answer", String(error), true);
      throw new Problem({ detail: `No answer from the service: ${error}` }, 0);
    }
    item.answer(response.status, JSON.stringify(answer), !response.ok);
    if (!response.ok) throw new Problem(answer, response.status);
    if (reorder && answer.quaternion) answer.quaternion = fromWxyz(answer.quaternion);
    return answer;
  }
  // The page's own directory: the API is beside it, also when served under a prefix.
  const base = () => new URL(".", document.baseURI);

  const log = document.getElementById("log");
  let logGroup = 0;

  function curl(path, text) {
    const url = new URL(path.slice(1), base()).href;
    return `curl -s ${url} -H 'content-type: application/json' \\\n  -d '${text.replace(/'/g, "'\\''")}'`;
  }

  function logRequest(path, text) {
    const li = element("li", { class: "entry" });
    const heading = element("div", { class: "entry-head" });
    const status = element("span", { class: "code" }, "…");
    const copy = element("button", { type: "button", class: "copy" }, "Copy");
    heading.append(element("code", { class: "path" }, `POST ${path}`), status, copy);
    const command = element("pre", { class: "curl", tabindex: "0",
      "aria-label": `curl command for POST ${path}` }, curl(path, text));
    const answer = element("pre", { class: "answer", "aria-label": "the answer" });
    li.append(heading, command, answer);
    copy.addEventListener("click", () => copyText(command, copy));
    log.prepend(li);
    while (log.children.length > 24) log.lastChild.remove();
    return {
      answer(code, body, failed) {
        status.textContent = String(code);
        status.classList.toggle("failed", failed);
        answer.textContent = body.length > 600 ? `${body.slice(0, 600)}…` : body;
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
  // with its error line. Its inputs carry the JSON pointer of the value they hold.
  function numberGroup(owner, spec, labels) {
    const group = element("div", { class: `numbers${spec.rows ? " grid" : ""}`, "data-key": spec.key });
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
          "data-pointer": pointer, "aria-describedby": error.id,
        });
        if (spec.rows) input.setAttribute("aria-label", `${owner} ${name}`);
        cell.append(caption, input);
        row.append(cell);
        inputs.push(input);
      });
      group.append(row);
    }
    group.append(error);
    return { group, inputs, error, spec };
  }

  function readGroup(g) {
    const raw = g.inputs.map((input) => new Raw(input.value));
    if (g.spec.single) return raw[0];
    if (!g.spec.rows) return raw;
    const n = raw.length / g.spec.rows;
    return Array.from({ length: g.spec.rows }, (_, r) => raw.slice(r * n, (r + 1) * n));
  }

  function writeGroup(g, value) {
    const flat = g.spec.single ? [value] : g.spec.rows ? value.flat() : value;
    flat.forEach((n, i) => {
      g.inputs[i].value = show(n);
      g.inputs[i].title = show(n); // the whole number, where the field is too narrow for it
    });
  }

  const forms = {};

  function buildRepresentation(entry) {
    const fieldset = element("fieldset", { class: "card", id: `form-${entry.id}` });
    fieldset.append(element("legend", {}, entry.title));
    const form = { entry, fieldset, groups: {}, options: {} };
    const optionRow = element("div", { class: "options" });
    for (const option of entry.options || []) {
      const id = `${entry.id}-${option.key}`;
      const wrap = element("div", { class: `option ${option.kind}` });
      let input;
      if (option.kind === "select") {
        input = element("select", { id });
        for (const [value, text] of option.choices()) input.append(element("option", { value }, text));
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
    form.actions = element("div", { class: "buttons" });
    fieldset.append(form.note, form.formError, form.actions);
    renderGroups(form);
    const paths = [entry.to?.path, entry.from?.path].filter(Boolean);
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
    for (const [key, g] of Object.entries(form.groups)) keep[key] = g.inputs.map((i) => i.value);
    form.body.replaceChildren();
    form.groups = {};
    const options = optionValues(form);
    for (const spec of form.entry.numbers) {
      const g = numberGroup(form.entry.id, spec, spec.labels(options));
      if (keep[spec.key]) g.inputs.forEach((input, i) => (input.value = keep[spec.key][i] ?? ""));
      for (const input of g.inputs) input.addEventListener("input", () => edited(form.entry.id));
      form.groups[spec.key] = g;
      form.body.append(g.group);
    }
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

  // ---- Errors as the API gives them ------------------------------------------------------

  function clearErrors(form) {
    for (const g of Object.values(form.groups)) {
      g.error.hidden = true;
      g.error.replaceChildren();
      for (const input of g.inputs) input.removeAttribute("aria-invalid");
    }
    form.formError.hidden = true;
    form.formError.textContent = "";
    form.actions.replaceChildren();
    form.fieldset.classList.remove("stale", "invalid");
  }

  // Show a problem's errors next to the inputs their pointers name (through `rename`, which
  // maps a request's pointer prefix to a group key), and its detail when none matches.
  function showProblem(form, problem, rename = (p) => p) {
    form.fieldset.classList.add("invalid");
    const errors = problem.document?.errors || [];
    let placed = false;
    for (const { pointer, parameter, message } of errors) {
      const where = rename(pointer ?? "");
      const key = where.split("/")[1];
      const g = form.groups[key];
      if (!g) continue;
      placed = true;
      for (const input of g.inputs) {
        if (input.dataset.pointer === where || input.dataset.pointer.startsWith(`${where}/`)
          || where.startsWith(`${input.dataset.pointer}/`)) input.setAttribute("aria-invalid", "true");
      }
      g.error.hidden = false;
      g.error.append(element("span", { class: "message" }, message ?? parameter ?? ""));
    }
    if (!placed) {
      form.formError.hidden = false;
      form.formError.textContent = problem.document?.detail || problem.message;
    }
    return errors;
  }

  function offerNormalize(form, key, errors) {
    if (!errors.some((e) => e.pointer === `/${key}` && /^norm /.test(e.message))) return;
    const g = form.groups[key];
    const button = element("button", { type: "button", class: "normalize" }, "Normalize");
    button.addEventListener("click", () => track(async () => {
      try {
        const answer = await call("/v1/quaternions/normalize", { quaternion: readGroup(g) });
        writeGroup(g, answer.quaternion);
        await form.afterNormalize();
      } catch (problem) {
        clearErrors(form);
        showProblem(form, problem);
      }
    }));
    g.error.append(button);
  }

  // ---- Updating every form from one ------------------------------------------------------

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
    }, 180);
  }
  const edited = (id) => later(id, () => update(id));

  async function update(sourceId) {
    const mine = ++generation;
    const source = forms[sourceId];
    const values = readForm(source);
    const others = Object.values(forms).filter((f) => f !== source && f.enabled);
    for (const form of Object.values(forms)) clearErrors(form);
    log.replaceChildren();
    let q;
    try {
      q = source.entry.to ? (await call(source.entry.to.path, source.entry.to.body(values))).quaternion
        : values.quaternion;
    } catch (problem) {
      if (mine !== generation) return;
      showProblem(source, problem);
      for (const form of others) form.fieldset.classList.add("stale");
      status.textContent = `${source.entry.title}: the API refused it.`;
      return;
    }
    // The source's own `from` too when it has a note to give (gimbal lock).
    const targets = others.filter((f) => f.entry.from || f.entry.id === "quaternion");
    if (source.entry.from?.note) targets.push(source);
    const answers = await Promise.allSettled(targets.map((f) => (f.entry.from
      ? call(f.entry.from.path, f.entry.from.body(q, optionValues(f))) : Promise.resolve(null))));
    if (mine !== generation) return;
    const refused = answers.find((a) => a.status === "rejected");
    if (refused) {
      const errors = showProblem(source, refused.reason);
      if (sourceId === "quaternion") offerNormalize(source, "quaternion", errors);
      for (const form of others) form.fieldset.classList.add("stale");
      status.textContent = `${source.entry.title}: the API refused it.`;
      return;
    }
    targets.forEach((form, i) => {
      const answer = answers[i].value;
      if (form === source) {
        showNote(form, form.entry.from.note(answer));
        return;
      }
      if (form.entry.id === "quaternion") writeForm(form, { quaternion: q });
      else writeForm(form, form.entry.from.read(answer));
      showNote(form, form.entry.from?.note ? form.entry.from.note(answer) : "");
    });
    if (source.entry.from?.note === undefined) showNote(source, "");
    state.current = q.map(numeric);
    showRotation(state.current, "The current rotation.");
    status.textContent = `Updated from the ${source.entry.title.toLowerCase()}.`;
  }

  // An option changed: the order is the page's; the others redisplay their own form.
  async function optionChanged(form, key) {
    if (key === "order") {
      const previous = state.current && toWxyz(state.current);
      const pairs = pairGroups.map((g) => toWxyz(readGroup(g)));
      const typed = toWxyz(readGroup(form.groups.quaternion));
      state.order = form.options.order.value;
      renderGroups(form);
      writeGroup(form.groups.quaternion, fromWxyz(typed));
      buildPair();
      pairGroups.forEach((g, i) => writeGroup(g, fromWxyz(pairs[i])));
      if (previous) state.current = fromWxyz(previous);
      await runPair("compose");
      return;
    }
    renderGroups(form);
    if (!state.current || !form.enabled) return;
    clearErrors(form);
    try {
      const answer = await call(form.entry.from.path, form.entry.from.body(state.current, optionValues(form)));
      writeForm(form, form.entry.from.read(answer));
      showNote(form, form.entry.from.note ? form.entry.from.note(answer) : "");
    } catch (problem) {
      showProblem(form, problem);
    }
  }

  // ---- The 3D view -----------------------------------------------------------------------

  const canvas = document.getElementById("view");
  const caption = document.getElementById("view-caption");
  const view = new window.RotationView(canvas);

  // Axis and angle for the drawing (the forms show the API's): q read with w >= 0.
  function showRotation(q, text) {
    const [w0, x0, y0, z0] = toWxyz(q);
    const s = w0 < 0 ? -1 : 1;
    const [w, x, y, z] = [w0 * s, x0 * s, y0 * s, z0 * s];
    const sine = Math.hypot(x, y, z);
    const angle = 2 * Math.atan2(sine, w);
    const axis = sine > 0 ? [x / sine, y / sine, z / sine] : null;
    view.set([w, x, y, z], axis, angle);
    caption.textContent = text;
    const degrees = (angle * 180 / Math.PI).toFixed(1);
    canvas.setAttribute("aria-label", axis
      ? `3D view: the aircraft turned by ${degrees} degrees about the axis ${axis.map((c) => c.toFixed(3)).join(", ")}`
      : "3D view: the aircraft unrotated");
  }

  // ---- Two rotations ---------------------------------------------------------------------

  const pairFields = document.getElementById("pair-fields");
  const pairForm = { groups: {}, fieldset: document.getElementById("pair-inputs") };
  let pairGroups = [];
  const operationForms = {};

  function buildPair() {
    const keep = pairGroups.map((g) => g.inputs.map((i) => i.value));
    pairFields.replaceChildren();
    pairGroups = ["q1", "q2"].map((key, i) => {
      const g = numberGroup("pair", { key }, orderLabels());
      const title = element("p", { class: "group-title" }, key);
      g.group.prepend(title);
      if (keep[i]) g.inputs.forEach((input, j) => (input.value = keep[i][j]));
      for (const input of g.inputs) input.addEventListener("input", () => pairEdited());
      pairForm.groups[key] = g;
      pairFields.append(g.group);
      return g;
    });
  }

  Object.assign(pairForm, {
    formError: element("p", { class: "error", hidden: "" }),
    actions: element("div"),
  });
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
      if (!enabled) {
        fieldset.disabled = true;
        fieldset.classList.add("unavailable");
        fieldset.dataset.missing = operation.path;
        const note = fieldset.querySelector(".note") || element("p", { class: "note" });
        note.hidden = false;
        note.textContent = `This server does not offer POST ${operation.path} yet.`;
        if (!note.parentNode) fieldset.append(note);
      }
      operationForms[operation.id] = { operation, rows, enabled, fieldset };
    }
  }

  function useAsCurrent(json) {
    if (!json) return;
    const form = forms.quaternion;
    writeGroup(form.groups.quaternion, JSON.parse(json));
    track(() => update("quaternion"));
  }

  const pairEdited = () => later("pair", () => runPair());

  const slider = document.getElementById("slerp-t");
  const sliderValue = document.getElementById("slerp-t-value");
  let pairGeneration = 0;

  async function runPair(only) {
    const mine = ++pairGeneration;
    const p = { q1: readGroup(pairGroups[0]), q2: readGroup(pairGroups[1]), t: Number(slider.value) };
    clearErrors(pairForm);
    const runs = Object.values(operationForms).filter((o) => o.enabled && (!only || o.operation.id === only));
    const jobs = runs.flatMap((o) => o.operation.requests(p).map((r, i) => ({ o, r, row: o.rows[i] })));
    const answers = await Promise.allSettled(jobs.map((j) => call(j.o.operation.path, j.r.body)));
    if (mine !== pairGeneration) return;
    let shown = false;
    jobs.forEach((job, i) => {
      const a = answers[i];
      if (a.status === "fulfilled") {
        job.row.value.textContent = `[${a.value.quaternion.map(show).join(", ")}]`;
        job.row.value.dataset.value = JSON.stringify(a.value.quaternion);
        // The view follows slerp while the slider or Play moves it.
        if (job.r.view && only === "slerp") showRotation(a.value.quaternion, `slerp(q1, q2, ${p.t.toFixed(2)}) from the API.`);
      } else {
        job.row.value.textContent = "—";
        job.row.value.dataset.value = "";
        if (!shown) {
          shown = true;
          const rename = (pointer) => {
            for (const [prefix, key] of Object.entries(job.r.pointers)) {
              if (pointer === prefix || pointer.startsWith(`${prefix}/`)) return `/${key}${pointer.slice(prefix.length)}`;
            }
            return pointer;
          };
          showProblem(pairForm, a.reason, rename);
        }
      }
    });
  }

  function wirePair() {
    document.getElementById("q1-current").addEventListener("click", () => fromCurrent(0));
    document.getElementById("q2-current").addEventListener("click", () => fromCurrent(1));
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

  function fromCurrent(i) {
    if (!state.current) return;
    writeGroup(pairGroups[i], state.current);
    track(() => runPair());
  }

  // ---- Start -----------------------------------------------------------------------------

  async function start() {
    try {
      const response = await fetch(new URL("openapi.json", base()));
      state.spec = await response.json();
    } catch (error) {
      status.textContent = `Could not read the service's openapi.json: ${error}`;
      return;
    }
    const container = document.getElementById("representations");
    for (const entry of REPRESENTATIONS) container.append(buildRepresentation(entry));
    forms.quaternion.afterNormalize = () => update("quaternion");
    buildPair();
    buildOperations();
    wirePair();
    pairGroups.forEach((g, i) => writeGroup(g, INITIAL_PAIR[`q${i + 1}`].map((t) => new Raw(t))));
    const first = forms[INITIAL.source];
    writeForm(first, Object.fromEntries(Object.entries(INITIAL.values)
      .map(([k, v]) => [k, Array.isArray(v) ? v.map((t) => new Raw(t)) : new Raw(v)])));
    await track(async () => {
      await update(INITIAL.source);
      await runPair();
    });
    document.body.dataset.ready = "true";
  }

  start();
})();
