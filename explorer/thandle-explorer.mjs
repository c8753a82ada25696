// The static explorer: the live ipywidgets explorer's controls and views, with no kernel.
//
// Loaded as an ES module from the book's own _static/ folder (no CDN, no network) on the
// pages that hold a <div class="thandle-static-explorer">; the numbers come from
// ./thandle-explorer-model.mjs (the formulas of thandle, ported) and the constants and the
// region-map image from ./thandle-explorer-data.mjs, which tools/write_explorer_data.py
// writes from thandle when the book is built.
//
// The page's API, for tests and instructors' pages:
//   window.thandleExplorer.views({a, b, R, axis, epsilon})
//     (a, b = H1/R, H2/R; R in cm, the handle is steel)
//     -> {moments: [I1, I2, I3] (kg m^2), mass (kg), intermediate: 1|2|3 (0 where two moments are equal),
//         kind: "unstable"|"stable"|"degenerate", period, flipInterval, ...}
//        (Infinity for an infinite period, null where Python has None), or {error}
//   window.thandleExplorer.omega({a, b, R, axis, epsilon}, times) -> [[w1, w2, w3], ...] or {error}
//   window.thandleExplorer.attitude({a, b, R, axis, epsilon}, times) -> for each time (s), the rotation
//     taking body to space components as 3 rows of 3 numbers, R(0) = identity, or {error}
//     (thandle.poinsot.orientation_exact of the motion that .views starts: moments and omega0)
//   window.thandleExplorer.instances: the explorers on the page (set(values), timings)
// Nothing here throws: bad values are clamped or refused with a message in the page.

import DATA from "./thandle-explorer-data.mjs";
import * as model from "./thandle-explorer-model.mjs";

const { element } = model;

const COLORS = DATA.colors.axes;
const BLACK = DATA.colors.palette.black;
const SKY = DATA.colors.palette.sky;
const LIMITS = model.ranges(DATA);
const LABELS = { a: "a = H1/R", b: "b = H2/R", R: "R (cm)", epsilon: "tip \u03b5" };
const HELP = {
  a: "stem height over radius",
  b: "crossbar length over radius",
  R: "radius of both cylinders, in centimetres (the handle is steel)",
  epsilon: "tip of the initial spin towards the other axis with the larger moment",
};
const FONT = "12px system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif";
const SMALL = "11px system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif";

let counter = 0;
const mapImage = new Image();
const mapReady = new Promise((resolve) => {
  mapImage.onload = () => resolve(true);
  mapImage.onerror = () => resolve(false);
});
mapImage.alt = "";
mapImage.src = new URL(DATA.map.image, import.meta.url).href;

/** A canvas of a given CSS size, sharp on high-density screens; returns {ctx}. */
function sharpCanvas(canvas, width, height) {
  const ratio = Math.max(1, Math.min(3, window.devicePixelRatio || 1));
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  canvas.style.width = `${width}px`;
  canvas.style.aspectRatio = `${width} / ${height}`;
  const ctx = canvas.getContext("2d");
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return { ctx };
}

/** Round tick values between lo and hi, about `count` of them (like MaxNLocator). */
function niceTicks(lo, hi, count) {
  const span = hi - lo;
  if (!(span > 0) || !Number.isFinite(span)) return [lo];
  const raw = span / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((f) => f * power).find((s) => s >= raw) ?? 10 * power;
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

function tickText(value) {
  return model.formatG(value, 4);
}

// ------------------------------------------------------------------------------------

class StaticExplorer {
  constructor(root) {
    this.root = root;
    this.id = `thandle-explorer-${++counter}`;
    this.timings = [];
    this.pending = [];
    this.views = null;
    this.azim = 35;
    this.elev = 22;
    this.values = this.initialValues(root.dataset);
    this.build();
    this.update();
    mapReady.then(() => this.safely(() => {
      if (this.views) {
        this.drawMap(this.views);
        this.flush();
      }
    }));
  }

  initialValues(dataset) {
    const values = {};
    const notes = [];
    for (const name of ["a", "b", "R", "epsilon"]) {
      const key = name === "R" ? "r" : name;
      const given = dataset[key] ?? dataset[name];
      const [value, note] = given === undefined ? [LIMITS[name].start, null] : this.clampValue(name, given);
      values[name] = value;
      if (note) notes.push(note);
    }
    values.axis = ["1", "2", "3"].includes(dataset.axis) ? Number(dataset.axis) : 2;
    this.initialNotes = notes;
    return values;
  }

  /** A typed or given value, clamped into the slider's range: [value, message or null];
   *  [null, message] when it is not a number at all. */
  clampValue(name, raw) {
    const text = String(raw).trim();
    const value = text === "" ? NaN : Number(text);
    const { min, max } = LIMITS[name];
    const label = LABELS[name];
    if (!Number.isFinite(value)) return [null, `${label}: "${text}" is not a number; the value stays as it was.`];
    if (value <= 0) return [min, `${label} must be positive, got ${text}; set to the smallest value, ${model.formatG(min, 3)}.`];
    if (value < min) return [min, `${label} = ${text} is below the slider's range; set to ${model.formatG(min, 3)}.`];
    if (value > max) return [max, `${label} = ${text} is above the slider's range; set to ${model.formatG(max, 3)}.`];
    return [value, null];
  }

  build() {
    const root = this.root;
    root.replaceChildren();
    root.classList.add("thandle-static-explorer--ready");
    const controls = element("div", { class: "tx-controls", role: "group", "aria-label": "handle and spin" });
    this.inputs = {};
    for (const name of ["a", "b", "R", "epsilon"]) controls.append(this.buildSlider(name));
    controls.append(this.buildAxis());
    this.message = element("p", { class: "tx-message", role: "status", "aria-live": "polite", hidden: "" });
    this.summary = element("div", { class: "tx-summary", "aria-live": "polite" });
    const top = element("div", { class: "tx-top" }, [controls, this.summary]);
    this.mapCanvas = element("canvas", { class: "tx-map", role: "img" });
    this.polhodeCanvas = element("canvas", {
      class: "tx-polhode", role: "img", tabindex: "0",
      title: "drag, or use the arrow keys, to turn the ellipsoid",
    });
    this.omegaCanvas = element("canvas", { class: "tx-omega", role: "img" });
    this.mapView = sharpCanvas(this.mapCanvas, DATA.map.width, DATA.map.height);
    this.polhodeView = sharpCanvas(this.polhodeCanvas, 400, 336);
    this.omegaView = sharpCanvas(this.omegaCanvas, 680, 240);
    const figures = element("div", { class: "tx-figures" }, [
      element("figure", { class: "tx-figure" }, [this.mapCanvas,
        element("figcaption", { text: "The region map: which axis is intermediate for each (a, b); the marker is this handle." })]),
      element("figure", { class: "tx-figure" }, [this.polhodeCanvas,
        element("figcaption", { text: "Polhodes on the energy ellipsoid (J/\u221a(2T)); the current motion in black. Drag or use the arrow keys to turn it." })]),
    ]);
    const omegaFigure = element("figure", { class: "tx-figure tx-figure--wide" }, [this.omegaCanvas,
      element("figcaption", { text: "The body components of \u03c9(t) from the exact solution; dotted lines mark the flips." })]);
    root.append(top, this.message, figures, omegaFigure);
    this.buildFlip3d(figures, omegaFigure);
    this.bindRotation();
    this.syncInputs();
    if (this.initialNotes.length) this.say(this.initialNotes.join(" "));
  }

  /** The handle tumbling in 3D (thandle-flip3d.js, when the page has it), with a marker of
   *  its time on the polhode and omega(t) views, drawn on transparent layers above them. */
  buildFlip3d(figures, omegaFigure) {
    if (!(window.thandleFlip3d && window.thandleFlip3d.mount)) return;
    // the layers wrap the canvases in place (the wrapper takes the canvas's slot)
    const wrap = (canvas, width, height) => {
      const holder = element("div", { class: "tx-layers" });
      canvas.parentNode.insertBefore(holder, canvas);
      holder.append(canvas);
      const top = element("canvas", { class: "tx-overlay", "aria-hidden": "true" });
      const view = sharpCanvas(top, width, height);
      top.style.width = "100%";
      top.style.height = "100%";
      holder.append(top);
      return { canvas: top, ctx: view.ctx };
    };
    this.polhodeLayer = wrap(this.polhodeCanvas, 400, 336);
    this.omegaLayer = wrap(this.omegaCanvas, 680, 240);
    const holder = element("div", { class: "tx-flip3d" });
    this.flipFigure = element("figure", { class: "tx-figure tx-figure--wide" }, [holder,
      element("figcaption", { text: "The handle itself, tumbling in space, from the exact attitude R(t): J the fixed " +
        "black arrow, the body axes coloured as above. Its time is marked on the polhode (ring) and on \u03c9(t) " +
        "(vertical line); changing a value restarts the motion." })]);
    figures.parentNode.insertBefore(this.flipFigure, omegaFigure.nextSibling);
    this.flipHolder = holder;
  }

  /** Mark the 3D view's time t and body omega on the polhode and omega(t) views. */
  showTime(t, omega) {
    if (!this.views || !this.polhodeLayer) return;
    const { body, motion } = this.views;
    const I = body.moments;
    const twoT = I[0] * motion.omega0[0] ** 2 + I[1] * motion.omega0[1] ** 2 + I[2] * motion.omega0[2] ** 2;
    const root = Math.sqrt(twoT);
    let ctx = this.polhodeLayer.ctx;
    ctx.clearRect(0, 0, 400, 336);
    if (this.polhodeProject) {
      const [x, y] = this.polhodeProject(omega.map((w, k) => (I[k] * w) / root));
      ctx.beginPath();
      ctx.arc(x, y, 6, 0, 2 * Math.PI);
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = BLACK;
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = "#ffffff";
      ctx.fill();
    }
    ctx = this.omegaLayer.ctx;
    ctx.clearRect(0, 0, 680, 240);
    if (this.omegaAxes) {
      const { X, Y, top, bottom } = this.omegaAxes;
      ctx.strokeStyle = BLACK;
      ctx.lineWidth = 1.2;
      ctx.beginPath();
      ctx.moveTo(X(t), top);
      ctx.lineTo(X(t), bottom);
      ctx.stroke();
      for (let k = 0; k < 3; k++) {
        ctx.beginPath();
        ctx.arc(X(t), Y(omega[k]), 3.5, 0, 2 * Math.PI);
        ctx.fillStyle = COLORS[k + 1];
        ctx.fill();
      }
    }
    this.shownTime = t;
    this.shownOmega = omega;
  }

  buildSlider(name) {
    const id = `${this.id}-${name}`;
    const isEps = name === "epsilon";
    const range = isEps ? LIMITS.log10_epsilon : LIMITS[name];
    const slider = element("input", {
      type: "range", id, name, min: String(range.min), max: String(range.max), step: String(range.step),
      "aria-describedby": `${id}-help`,
    });
    const box = element("input", {
      type: "text", inputmode: "decimal", class: "tx-value", id: `${id}-value`, size: "7",
      "aria-label": `${LABELS[name]}, typed value`, "aria-describedby": `${id}-help`,
    });
    const help = element("span", { class: "tx-help", id: `${id}-help`, text: HELP[name] });
    slider.addEventListener("input", () => this.safely(() => {
      const position = Number(slider.value);
      this.values[name] = isEps ? 10 ** position : position;
      this.update(() => this.say(""), () => this.syncInputs(name));
    }));
    const commit = () => this.safely(() => {
      if (box.value === box.dataset.shown) return; // Enter, then the change event: one commit
      const [value, note] = this.clampValue(name, box.value);
      if (value !== null) {
        this.values[name] = value;
        this.update(() => this.say(note ?? ""), () => this.syncInputs());
      } else {
        this.say(note ?? "");
        this.syncInputs();
      }
    });
    box.addEventListener("change", commit);
    box.addEventListener("keydown", (event) => {
      if (event.key === "Enter") {
        event.preventDefault();
        commit();
      }
    });
    this.inputs[name] = { slider, box };
    return element("div", { class: "tx-control" }, [
      element("label", { for: id, text: LABELS[name] }), slider, box, help,
    ]);
  }

  buildAxis() {
    const group = element("fieldset", { class: "tx-axis" }, [element("legend", { text: "spin about" })]);
    this.axisInputs = [1, 2, 3].map((k) => {
      const id = `${this.id}-axis-${k}`;
      const input = element("input", { type: "radio", name: `${this.id}-axis`, id, value: String(k) });
      input.addEventListener("change", () => this.safely(() => {
        if (input.checked) {
          this.values.axis = k;
          this.update(() => this.say(""));
        }
      }));
      group.append(element("span", { class: "tx-radio" }, [input, element("label", { for: id, text: `x${k}` })]));
      return input;
    });
    return group;
  }

  /** Show every current value in its slider and its box (except the slider being dragged). */
  syncInputs(dragged = null) {
    for (const [name, { slider, box }] of Object.entries(this.inputs)) {
      const value = this.values[name];
      if (name !== dragged) slider.value = String(name === "epsilon" ? Math.log10(value) : value);
      box.value = name === "epsilon" ? model.formatG(value, 3) : model.formatG(Number(value.toFixed(6)), 6);
      box.dataset.shown = box.value;
    }
    for (const input of this.axisInputs) input.checked = Number(input.value) === this.values.axis;
  }

  say(text) {
    this.message.textContent = text;
    this.message.hidden = !text;
  }

  safely(action) {
    try {
      action();
    } catch (error) {
      this.say(`The explorer could not show these values: ${error && error.message}`);
    }
  }

  /** Set any of {a, b, R, axis, epsilon} as if typed (clamped, with a message) and redraw. */
  set(values) {
    this.safely(() => {
      const notes = [];
      for (const [name, raw] of Object.entries(values || {})) {
        if (name === "axis") {
          if ([1, 2, 3].includes(Number(raw))) this.values.axis = Number(raw);
          else notes.push(`spin axis must be 1, 2 or 3, got ${String(raw)}; it stays x${this.values.axis}.`);
        } else if (name in LIMITS && name !== "log10_epsilon") {
          const [value, note] = this.clampValue(name, raw);
          if (note) notes.push(note);
          if (value !== null) this.values[name] = value;
        } else {
          notes.push(`unknown value ${name}`);
        }
      }
      this.update(() => this.say(notes.join(" ")), () => this.syncInputs());
    });
    return this.lastUpdateMs;
  }

  // ----------------------------------------------------------------------------------
  /** Queue a change to the document until the canvases are drawn (see flush). */
  later(change) {
    this.pending.push(change);
  }

  /** Apply the queued document changes. They come after the drawing because setting a
   *  canvas font makes the browser first bring the page's style up to date, and on a long
   *  chapter that costs more than all the drawing when the document has just changed. */
  flush() {
    const changes = this.pending.splice(0);
    for (const change of changes) change();
  }

  /** Recompute every view from this.values and redraw; `before` are document changes
   *  (messages, the inputs' shown values) to make once the canvases are drawn. */
  update(...before) {
    const start = performance.now();
    this.pending.push(...before);
    const views = model.explorerViews(DATA, this.values);
    if (views.error) {
      this.flush();
      this.say(`These values cannot be shown: ${views.error}`);
      return;
    }
    this.views = views;
    const lines = model.summaryLines(DATA, views);
    this.drawMap(views);
    this.drawPolhodes(views);
    this.drawOmega(views);
    this.summary.replaceChildren(...lines.map((line) => element("p", { text: line })));
    if (this.flipHolder && !this.flip) {
      this.flip = window.thandleFlip3d.mount(this.flipHolder, {
        values: this.values, onTime: (t, omega) => this.showTime(t, omega),
      });
    } else if (this.flip) {
      this.flip.setParams(this.values);
    }
    this.flush();
    this.lastUpdateMs = performance.now() - start;
    this.timings.push(this.lastUpdateMs);
    if (this.timings.length > 1000) this.timings.splice(0, this.timings.length - 1000);
  }

  // ----------------------------------------------------------------------------------
  drawMap(views) {
    const ctx = this.mapView.ctx;
    const { width, height, x0, x1, y0, y1, a_max: aMax, b_max: bMax } = DATA.map;
    ctx.clearRect(0, 0, width, height);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, width, height);
    if (mapImage.complete && mapImage.naturalWidth > 0) {
      ctx.drawImage(mapImage, 0, 0, width, height);
    } else {
      ctx.strokeStyle = BLACK;
      ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
    }
    const { a, b, intermediate, equalPair } = views.body;
    const x = x0 + (Math.min(a, aMax) / aMax) * (x1 - x0);
    const y = y1 - (Math.min(b, bMax) / bMax) * (y1 - y0);
    ctx.beginPath();
    ctx.arc(x, y, 7, 0, 2 * Math.PI);
    ctx.fillStyle = intermediate ? COLORS[intermediate] : "#ffffff";
    ctx.fill();
    ctx.lineWidth = 2;
    ctx.strokeStyle = BLACK;
    ctx.stroke();
    const label = intermediate ? `x${intermediate} intermediate` : `I${equalPair[0]} = I${equalPair[1]}`;
    const lines = [`a = ${model.formatG(a, 3)}, b = ${model.formatG(b, 3)}`, label];
    ctx.font = SMALL;
    const boxWidth = Math.max(...lines.map((line) => ctx.measureText(line).width)) + 10;
    const left = a < 0.7 * aMax;
    const bx = left ? x + 12 : x - 12 - boxWidth;
    const by = b < 0.85 * bMax ? y - 44 : y + 10;
    ctx.fillStyle = "rgba(255, 255, 255, 0.88)";
    ctx.strokeStyle = "#888888";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.roundRect ? ctx.roundRect(bx, by, boxWidth, 34, 5) : ctx.rect(bx, by, boxWidth, 34);
    ctx.fill();
    ctx.stroke();
    ctx.fillStyle = BLACK;
    ctx.textBaseline = "top";
    ctx.textAlign = "left";
    lines.forEach((line, i) => ctx.fillText(line, bx + 5, by + 4 + 14 * i));
    this.later(() => {
      this.mapCanvas.dataset.markerX = x.toFixed(2);
      this.mapCanvas.dataset.markerY = y.toFixed(2);
    });
    this.later(() => this.mapCanvas.setAttribute("aria-label",
      `Region map of the intermediate axis over a and b, with a marker at a = ${model.formatG(a, 3)}, ` +
      `b = ${model.formatG(b, 3)}: ${label}.`));
  }

  // ----------------------------------------------------------------------------------
  bindRotation() {
    const canvas = this.polhodeCanvas;
    let last = null;
    canvas.style.touchAction = "none";
    canvas.addEventListener("pointerdown", (event) => {
      last = [event.clientX, event.clientY];
      if (canvas.setPointerCapture) {
        try {
          canvas.setPointerCapture(event.pointerId);
        } catch (error) {
          /* a synthetic pointer has no capture; dragging still works */
        }
      }
    });
    canvas.addEventListener("pointermove", (event) => {
      if (!last) return;
      const [dx, dy] = [event.clientX - last[0], event.clientY - last[1]];
      last = [event.clientX, event.clientY];
      this.rotate(-0.5 * dx, 0.5 * dy);
    });
    const stop = () => {
      last = null;
    };
    canvas.addEventListener("pointerup", stop);
    canvas.addEventListener("pointercancel", stop);
    canvas.addEventListener("keydown", (event) => {
      const turns = { ArrowLeft: [5, 0], ArrowRight: [-5, 0], ArrowUp: [0, 5], ArrowDown: [0, -5] };
      if (turns[event.key]) {
        event.preventDefault();
        this.rotate(...turns[event.key]);
      }
    });
  }

  rotate(dAzim, dElev) {
    this.safely(() => {
      this.azim = (((this.azim + dAzim) % 360) + 360) % 360;
      this.elev = Math.max(-90, Math.min(90, this.elev + dElev));
      if (this.views) {
        this.drawPolhodes(this.views);
        if (this.shownOmega) this.showTime(this.shownTime, this.shownOmega);
        this.flush();
      }
    });
  }

  drawPolhodes(views) {
    const ctx = this.polhodeView.ctx;
    const width = 400;
    const height = 336;
    const { body, motion } = views;
    const semi = body.moments.map(Math.sqrt);
    const reach = 1.05 * Math.max(...semi);
    const az = (this.azim * Math.PI) / 180;
    const el = (this.elev * Math.PI) / 180;
    // matplotlib's view: right = (-sin az, cos az, 0), up = (-cos az sin el, -sin az sin el, cos el)
    const right = [-Math.sin(az), Math.cos(az), 0];
    const up = [-Math.cos(az) * Math.sin(el), -Math.sin(az) * Math.sin(el), Math.cos(el)];
    const toward = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
    const scale = (0.43 * Math.min(width, height - 30)) / reach;
    const cx = width / 2;
    const cy = 30 + (height - 30) / 2;
    const project = (p) => [
      cx + scale * (right[0] * p[0] + right[1] * p[1] + right[2] * p[2]),
      cy - scale * (up[0] * p[0] + up[1] * p[1] + up[2] * p[2]),
      toward[0] * p[0] + toward[1] * p[1] + toward[2] * p[2],
    ];
    this.polhodeProject = project;
    ctx.clearRect(0, 0, width, height);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, width, height);
    ctx.lineJoin = "round";
    ctx.lineCap = "round";
    // a curve, its far side (behind the centre plane) faded
    const curve = (points, color, lineWidth, dash = []) => {
      const projected = points.map(project);
      for (const front of [false, true]) {
        ctx.beginPath();
        let open = false;
        for (let i = 1; i < projected.length; i++) {
          const [xa, ya, za] = projected[i - 1];
          const [xb, yb, zb] = projected[i];
          if (za + zb >= 0 === front) {
            if (!open) ctx.moveTo(xa, ya);
            ctx.lineTo(xb, yb);
            open = true;
          } else {
            open = false;
          }
        }
        ctx.globalAlpha = front ? 1.0 : 0.3;
        ctx.strokeStyle = color;
        ctx.lineWidth = lineWidth;
        ctx.setLineDash(dash);
        ctx.stroke();
      }
      ctx.globalAlpha = 1.0;
      ctx.setLineDash([]);
    };
    // the body axes, labelled at their tips
    ctx.font = SMALL;
    for (let k = 0; k < 3; k++) {
      const tip = [0, 0, 0];
      tip[k] = reach;
      const minus = tip.map((x) => -x);
      curve([minus, tip], COLORS[k + 1], 0.8);
      const [tx, ty] = project(tip.map((x) => 1.1 * x));
      ctx.fillStyle = COLORS[k + 1];
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.fillText(`J${k + 1}/\u221a(2T)`, tx, ty);
    }
    // the three principal ellipses of the energy ellipsoid
    const angles = model.linspace(0, 2 * Math.PI, 73);
    for (let k = 0; k < 3; k++) {
      const [i, j] = [0, 1, 2].filter((x) => x !== k);
      const points = Array.from(angles, (t) => {
        const p = [0, 0, 0];
        p[i] = semi[i] * Math.cos(t);
        p[j] = semi[j] * Math.sin(t);
        return p;
      });
      curve(points, SKY, 0.8);
    }
    for (const { axis, branches } of body.family) {
      for (const branch of branches) curve(branch, COLORS[axis], 1.1);
    }
    for (const circle of body.separatrices) curve(circle, BLACK, 1.0, [5, 4]);
    // fixed points
    for (let k = 0; k < 3; k++) {
      for (const sign of [1, -1]) {
        const [x, y] = project(body.fixedPoints[k].map((v) => sign * v));
        ctx.beginPath();
        ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
        ctx.fillStyle = COLORS[k + 1];
        ctx.fill();
        ctx.strokeStyle = BLACK;
        ctx.lineWidth = 1;
        ctx.stroke();
      }
    }
    curve(motion.trajectory, BLACK, 2.6);
    const [sx, sy] = project(motion.trajectory[0]);
    ctx.beginPath();
    ctx.arc(sx, sy, 4, 0, 2 * Math.PI);
    ctx.fillStyle = BLACK;
    ctx.fill();
    ctx.font = FONT;
    ctx.fillStyle = BLACK;
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    ctx.fillText("polhodes; current trajectory in black", width / 2, 2);
    ctx.font = SMALL;
    ctx.fillText(`(semi-axes \u221aI, up to ${model.formatG(Math.max(...semi), 3)} kg^1/2 m)`, width / 2, 17);
    this.later(() => this.polhodeCanvas.setAttribute("aria-label",
      `Polhodes of this handle on its energy ellipsoid, seen from azimuth ${Math.round(this.azim)} and elevation ` +
      `${Math.round(this.elev)} degrees: curves coloured by the axis they circle, dashed separatrices, and in ` +
      `black the motion of the spin about x${motion.axis}, which is ${motion.kind}.`));
  }

  // ----------------------------------------------------------------------------------
  drawOmega(views) {
    const ctx = this.omegaView.ctx;
    const width = 680;
    const height = 240;
    const { motion } = views;
    const left = 64;
    const rightEdge = width - 14;
    const top = 24;
    const bottom = height - 38;
    ctx.clearRect(0, 0, width, height);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, width, height);
    const t = motion.t;
    const tMax = t[t.length - 1];
    let peak = 1e-12;
    for (const row of motion.omega) for (const w of row) peak = Math.max(peak, Math.abs(w));
    const yTop = 1.1 * peak;
    const X = (time) => left + (time / tMax) * (rightEdge - left);
    const Y = (w) => top + ((yTop - w) / (2 * yTop)) * (bottom - top);
    this.omegaAxes = { X, Y, top, bottom };
    // axes, ticks and labels
    ctx.strokeStyle = BLACK;
    ctx.lineWidth = 1;
    ctx.strokeRect(left, top, rightEdge - left, bottom - top);
    ctx.font = SMALL;
    ctx.fillStyle = BLACK;
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (const tick of niceTicks(0, tMax, 5)) {
      ctx.beginPath();
      ctx.moveTo(X(tick), bottom);
      ctx.lineTo(X(tick), bottom + 4);
      ctx.stroke();
      ctx.fillText(tickText(tick), X(tick), bottom + 6);
    }
    ctx.fillText("t (s)", (left + rightEdge) / 2, bottom + 21);
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (const tick of niceTicks(-yTop, yTop, 3)) {
      ctx.beginPath();
      ctx.moveTo(left - 4, Y(tick));
      ctx.lineTo(left, Y(tick));
      ctx.stroke();
      ctx.fillText(tickText(tick), left - 6, Y(tick));
    }
    ctx.save();
    ctx.translate(14, (top + bottom) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = "center";
    ctx.fillText("body \u03c9\u2096 (rad/s)", 0, 0);
    ctx.restore();
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, rightEdge - left, bottom - top);
    ctx.clip();
    ctx.lineWidth = 0.5;
    ctx.beginPath();
    ctx.moveTo(left, Y(0));
    ctx.lineTo(rightEdge, Y(0));
    ctx.stroke();
    ctx.setLineDash([1.5, 3]);
    ctx.lineWidth = 1;
    for (const flip of motion.flipTimes) {
      ctx.beginPath();
      ctx.moveTo(X(flip), top);
      ctx.lineTo(X(flip), bottom);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.lineWidth = 1.4;
    for (let k = 0; k < 3; k++) {
      ctx.beginPath();
      ctx.strokeStyle = COLORS[k + 1];
      for (let i = 0; i < t.length; i++) {
        const [x, y] = [X(t[i]), Y(motion.omega[i][k])];
        if (i === 0) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      }
      ctx.stroke();
    }
    ctx.restore();
    // a key in the corner and the heading
    const key = [["\u03c9\u2081", COLORS[1]], ["\u03c9\u2082", COLORS[2]], ["\u03c9\u2083", COLORS[3]], ["\u22ee flip", BLACK]];
    ctx.font = FONT;
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    key.forEach(([label, color], i) => {
      ctx.fillStyle = color;
      ctx.fillText(label, left + 0.66 * (rightEdge - left) + 44 * i, bottom - 4);
    });
    let title;
    if (motion.kind === "unstable") {
      title = `flips every ${model.formatG(motion.flipInterval, 4)} s (predicted ${model.formatG(motion.predictedInterval, 4)} s)`;
    } else if (motion.kind === "stable") {
      title = `spin about x${motion.axis} is stable: it wobbles, no flips`;
    } else {
      title = `x${motion.axis} has the same moment as another axis: no flips`;
    }
    ctx.fillStyle = BLACK;
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    ctx.fillText(title, (left + rightEdge) / 2, 4);
    this.later(() => this.omegaCanvas.setAttribute("aria-label",
      `omega(t) over ${model.formatG(tMax, 3)} s, the three body components of the exact solution: ${title}.`));
  }
}

// ------------------------------------------------------------------------------------

const api = model.makeApi(DATA);
const instances = [];
window.thandleExplorer = { ...api, instances, ready: false };

function start() {
  for (const root of document.querySelectorAll(".thandle-static-explorer")) {
    if (root.dataset.started) continue;
    root.dataset.started = "1";
    try {
      instances.push(new StaticExplorer(root));
    } catch (error) {
      root.append(element("p", { class: "tx-message", text: `The explorer could not start: ${error && error.message}` }));
    }
  }
  window.thandleExplorer.ready = true;
  document.dispatchEvent(new CustomEvent("thandle-explorer-ready"));
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
