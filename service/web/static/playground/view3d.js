// The 3D view of the playground: a canvas 2D drawing, no library.
//
// An orthographic projection of the fixed frame (grey), the rotated body frame (x, y, z in
// red, green, blue), a small aircraft (nose along body x, left wing along body y, fin up
// along body z; red light on the left wing tip, green on the right, as on real aircraft), the
// rotation axis and an arc marking the angle. Faces and segments are painted far to near.
// Drag, or use the arrow keys on the focused canvas, to orbit the camera; Home resets it.
//
// RotationView draws one rotation about the origin. TransformView draws rigid transforms: the
// body frame (and the aircraft) moved by one, the frames of other poses thinner and labelled,
// and a trail of points (the path of the body's origin), scaled to fit them all.
"use strict";

(function () {
  const DEG = Math.PI / 180;
  const COLORS = {
    background: "#f7f8fb",
    fixed: "#9aa3b5",
    x: "#d62828",
    y: "#2a9d4b",
    z: "#1f5fd1",
    axis: "#7b2cbf",
    arc: "#e07a00",
    body: [198, 206, 222],
    wing: [120, 137, 170],
    fin: [242, 193, 78],
    port: "#e63946",
    starboard: "#2a9d4b",
  };

  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ];
  const unit = (a) => scale(a, 1 / Math.hypot(a[0], a[1], a[2]));

  // The matrix of a quaternion [w, x, y, z] (normalized here: this only draws).
  function matrixOf(q) {
    const n = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
    const [w, x, y, z] = q.map((c) => c / n);
    return [
      [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ];
  }
  const apply = (m, p) => [dot(m[0], p), dot(m[1], p), dot(m[2], p)];

  // Body-frame faces of the aircraft: [vertices, colour].
  function aircraft() {
    const faces = [];
    const box = (x0, x1, h, color) => {
      const c = [
        [x0, -h, -h], [x1, -h, -h], [x1, h, -h], [x0, h, -h],
        [x0, -h, h], [x1, -h, h], [x1, h, h], [x0, h, h],
      ];
      for (const f of [[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [3, 2, 6, 7], [0, 3, 7, 4]]) {
        faces.push([f.map((i) => c[i]), color]);
      }
      return c;
    };
    const c = box(-0.85, 0.55, 0.09, COLORS.body);
    const nose = [1.0, 0, 0];
    for (const [i, j] of [[1, 2], [2, 6], [6, 5], [5, 1]]) faces.push([[c[i], c[j], nose], COLORS.body]);
    faces.push([[[0.3, 0.08, 0], [-0.1, 0.08, 0], [-0.3, 0.95, 0], [-0.08, 0.95, 0]], COLORS.wing]);
    faces.push([[[0.3, -0.08, 0], [-0.1, -0.08, 0], [-0.3, -0.95, 0], [-0.08, -0.95, 0]], COLORS.wing]);
    faces.push([[[-0.62, 0, 0], [-0.85, 0, 0], [-0.9, 0.36, 0], [-0.78, 0.36, 0]], COLORS.wing]);
    faces.push([[[-0.62, 0, 0], [-0.85, 0, 0], [-0.9, -0.36, 0], [-0.78, -0.36, 0]], COLORS.wing]);
    faces.push([[[-0.55, 0, 0.08], [-0.85, 0, 0.08], [-0.92, 0, 0.46], [-0.8, 0, 0.46]], COLORS.fin]);
    return faces;
  }
  const AIRCRAFT = aircraft();

  // A canvas with an orbiting camera; `scene(paint)` adds what to draw through `paint`.
  class View {
    constructor(canvas) {
      this.canvas = canvas;
      this.context = canvas.getContext("2d");
      this.azimuth = 40 * DEG;
      this.elevation = 22 * DEG;
      this._orbit();
      new ResizeObserver(() => this.draw()).observe(canvas);
    }

    _orbit() {
      let last = null;
      const c = this.canvas;
      c.addEventListener("pointerdown", (e) => {
        last = [e.clientX, e.clientY];
        c.setPointerCapture(e.pointerId);
      });
      c.addEventListener("pointermove", (e) => {
        if (!last) return;
        this._turn((last[0] - e.clientX) * 0.6 * DEG, (e.clientY - last[1]) * 0.6 * DEG);
        last = [e.clientX, e.clientY];
      });
      const end = () => (last = null);
      c.addEventListener("pointerup", end);
      c.addEventListener("pointercancel", end);
      c.addEventListener("keydown", (e) => {
        const steps = {
          ArrowLeft: [10, 0], ArrowRight: [-10, 0], ArrowUp: [0, 10], ArrowDown: [0, -10],
        };
        if (e.key === "Home") {
          this.azimuth = 40 * DEG;
          this.elevation = 22 * DEG;
          this.draw();
        } else if (steps[e.key]) {
          this._turn(steps[e.key][0] * DEG, steps[e.key][1] * DEG);
        } else {
          return;
        }
        e.preventDefault();
      });
    }

    _turn(dAzimuth, dElevation) {
      this.azimuth += dAzimuth;
      this.elevation = Math.max(-89 * DEG, Math.min(89 * DEG, this.elevation + dElevation));
      this.draw();
    }

    // How far from the origin the scene reaches (the view is scaled to show it all).
    extent() {
      return 1.8;
    }

    draw() {
      const canvas = this.canvas;
      const ratio = window.devicePixelRatio || 1;
      const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
      const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
      if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
      }
      const g = this.context;
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.fillStyle = COLORS.background;
      g.fillRect(0, 0, width, height);

      // The camera looks at the origin from the direction `eye`; world z is up.
      const ce = Math.cos(this.elevation);
      const eye = [ce * Math.cos(this.azimuth), ce * Math.sin(this.azimuth), Math.sin(this.elevation)];
      const right = unit(cross(scale(eye, -1), [0, 0, 1]));
      const up = cross(right, scale(eye, -1));
      const size = Math.min(width, height) / (2 * this.extent());
      const project = (p) => [width / 2 + size * dot(p, right), height / 2 - size * dot(p, up), dot(p, eye)];

      const items = []; // [depth, paint(g)]
      const segment = (a, b, color, lineWidth, dash) => {
        const n = 10;
        for (let i = 0; i < n; i++) {
          const p = project(add(a, scale(sub(b, a), i / n)));
          const r = project(add(a, scale(sub(b, a), (i + 1) / n)));
          items.push([(p[2] + r[2]) / 2, () => {
            g.strokeStyle = color;
            g.lineWidth = lineWidth * ratio;
            g.setLineDash(dash ? [5 * ratio, 4 * ratio] : []);
            g.beginPath();
            g.moveTo(p[0], p[1]);
            g.lineTo(r[0], r[1]);
            g.stroke();
          }]);
        }
      };
      const head = (from, to, color) => {
        const a = project(from), b = project(to);
        const angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
        const s = 9 * ratio;
        items.push([b[2] + 0.01, () => {
          g.fillStyle = color;
          g.beginPath();
          g.moveTo(b[0], b[1]);
          g.lineTo(b[0] - s * Math.cos(angle - 0.4), b[1] - s * Math.sin(angle - 0.4));
          g.lineTo(b[0] - s * Math.cos(angle + 0.4), b[1] - s * Math.sin(angle + 0.4));
          g.closePath();
          g.fill();
        }]);
      };
      const label = (p, text, color, bold) => {
        const s = project(p);
        items.push([s[2] + 0.5, () => {
          g.font = `${bold ? "600 " : ""}${13 * ratio}px system-ui, sans-serif`;
          g.textAlign = "center";
          g.textBaseline = "middle";
          g.fillStyle = color;
          g.fillText(text, s[0], s[1]);
        }]);
      };
      const dotAt = (p, color, radius = 4) => {
        const s = project(p);
        items.push([s[2] + 0.02, () => {
          g.fillStyle = color;
          g.beginPath();
          g.arc(s[0], s[1], radius * ratio, 0, 2 * Math.PI);
          g.fill();
        }]);
      };
      const face = (points3, fill) => {
        const points = points3.map(project);
        const depth = points.reduce((s, p) => s + p[2], 0) / points.length;
        items.push([depth, () => {
          g.fillStyle = fill;
          g.strokeStyle = "rgba(29, 43, 79, 0.35)";
          g.lineWidth = ratio;
          g.setLineDash([]);
          g.beginPath();
          points.forEach((p, i) => (i ? g.lineTo(p[0], p[1]) : g.moveTo(p[0], p[1])));
          g.closePath();
          g.fill();
          g.stroke();
        }]);
      };

      this.scene({ segment, head, label, dotAt, face });
      items.sort((p, q) => p[0] - q[0]);
      for (const [, paint] of items) paint(g);
    }
  }

  const E = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

  function fixedFrame(paint) {
    ["x", "y", "z"].forEach((name, i) => {
      paint.segment([0, 0, 0], scale(E[i], 1.5), COLORS.fixed, 1.2, true);
      paint.label(scale(E[i], 1.66), name, COLORS.fixed, false);
    });
  }

  // The aircraft and the body frame, rotated by m, scaled by `size` and moved to `origin`.
  function body(paint, m, origin, size = 1, axisLabels = ["x′", "y′", "z′"], width = 2.6) {
    const at = (p) => add(origin, apply(m, scale(p, size)));
    const light = unit([0.4, 0.3, 1]);
    for (const [vertices, color] of AIRCRAFT) {
      const world = vertices.map((v) => apply(m, scale(v, size)));
      const normal = unit(cross(sub(world[1], world[0]), sub(world[2], world[0])));
      const shade = 0.55 + 0.45 * Math.abs(dot(normal, light));
      paint.face(world.map((p) => add(origin, p)), `rgb(${color.map((c) => Math.round(c * shade)).join(",")})`);
    }
    paint.dotAt(at([-0.2, 0.97, 0]), COLORS.port);
    paint.dotAt(at([-0.2, -0.97, 0]), COLORS.starboard);
    frame(paint, m, origin, axisLabels, width, 1.3 * size);
  }

  function frame(paint, m, origin, axisLabels, width, length = 1.3) {
    [COLORS.x, COLORS.y, COLORS.z].forEach((color, i) => {
      const tip = add(origin, apply(m, scale(E[i], length)));
      paint.segment(origin, tip, color, width, false);
      paint.head(add(origin, apply(m, scale(E[i], length * 0.85))), tip, color);
      if (axisLabels) paint.label(add(origin, apply(m, scale(E[i], length + 0.16))), axisLabels[i], color, true);
    });
  }

  class RotationView extends View {
    constructor(canvas) {
      super(canvas);
      this.q = [1, 0, 0, 0];
      this.axis = null;
      this.angle = 0;
    }

    // The rotation to show: a quaternion [w, x, y, z], and its axis and angle (radians).
    set(q, axis, angle) {
      this.q = q;
      this.axis = axis;
      this.angle = angle;
      this.draw();
    }

    scene(paint) {
      fixedFrame(paint);
      body(paint, matrixOf(this.q || [1, 0, 0, 0]), [0, 0, 0]);
      // The rotation axis and the angle about it.
      if (this.axis && this.angle > 1e-9) {
        const a = unit(this.axis);
        paint.segment(scale(a, -1.55), scale(a, 1.55), COLORS.axis, 2, true);
        paint.head(scale(a, 1.35), scale(a, 1.6), COLORS.axis);
        paint.label(scale(a, 1.78), "axis", COLORS.axis, true);
        // An arc from u ⊥ a to u turned by the angle, around the axis at 1.05 along it.
        const helper = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
        const u = unit(cross(a, helper));
        const v = cross(a, u);
        const centre = scale(a, 1.05);
        const at = (phi) => add(centre, add(scale(u, 0.42 * Math.cos(phi)), scale(v, 0.42 * Math.sin(phi))));
        const steps = Math.max(2, Math.ceil(this.angle / (4 * DEG)));
        for (let i = 0; i < steps; i++) {
          paint.segment(at((this.angle * i) / steps), at((this.angle * (i + 1)) / steps), COLORS.arc, 2.4, false);
        }
        paint.head(at(this.angle * 0.9), at(this.angle), COLORS.arc);
        paint.label(add(at(this.angle / 2), scale(sub(at(this.angle / 2), centre), 0.45)),
          `${(this.angle / DEG).toFixed(1)}°`, COLORS.arc, true);
      }
    }
  }

  class TransformView extends View {
    constructor(canvas) {
      super(canvas);
      this.body = null;
      this.frames = [];
      this.trail = [];
    }

    // body: { q: [w, x, y, z], t: [x, y, z] }, drawn with the aircraft; frames: the same with
    // a label, drawn thin; trail: points [x, y, z] joined by a dotted line.
    set({ body: pose, frames = [], trail = [] }) {
      this.body = pose;
      this.frames = frames;
      this.trail = trail;
      this.draw();
    }

    extent() {
      const points = [this.body, ...this.frames].filter(Boolean).map((f) => f.t).concat(this.trail);
      const far = Math.max(0, ...points.map((p) => Math.hypot(p[0], p[1], p[2])));
      return Math.max(1.8, far + 1.1);
    }

    scene(paint) {
      fixedFrame(paint);
      for (let i = 1; i < this.trail.length; i++) {
        paint.segment(this.trail[i - 1], this.trail[i], COLORS.arc, 2, true);
      }
      for (const p of this.trail) paint.dotAt(p, COLORS.arc, 2.5);
      for (const f of this.frames) {
        frame(paint, matrixOf(f.q), f.t, null, 1.3, 0.8);
        paint.label(add(f.t, [0, 0, -0.25]), f.label, COLORS.axis, true);
      }
      if (this.body) body(paint, matrixOf(this.body.q), this.body.t, 0.6);
    }
  }

  window.RotationView = RotationView;
  window.TransformView = TransformView;
})();
