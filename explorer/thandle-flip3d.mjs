// The flip you can see: the T-handle tumbling in space, drawn with three.js, driven by the
// exact closed-form attitude R(t) of thandle.poinsot.orientation_exact (ported in
// ./thandle-explorer-model.mjs: attitudeAt), not by a numerical integration in the page.
//
// The page loads it as the classic script _static/thandle-flip3d.js, which
// tools/write_explorer_data.py joins from this file, the model and the data (a classic
// script also runs in a book opened from disk). When a view first comes near the screen it
// loads _static/thandle-three.js, the few classes of three.js that tools/fetch_assets.py
// bundles (window.thandleThree), and starts.
//
// A chapter places a view with <div class="thandle-flip3d" data-a="3" data-b="4" ...>; the
// static explorer embeds one with window.thandleFlip3d.mount(element, options).
//   window.thandleFlip3d.instances: the views on the page, each with
//     state() -> {t, playing, rate, window, matrix (row-major, body -> space, read back from
//              the three.js scene), ends: the crossbar's +x2 and -x2 ends and centre: the centre of
//              mass, on the canvas (CSS px)}
//     setParams({a, b, R, axis, epsilon}), setTime(t), play(), pause(), frameCosts (ms)
// Where WebGL is missing the view says so and shows a still picture of the handle.

import DATA from "./thandle-explorer-data.mjs";
import * as model from "./thandle-explorer-model.mjs";

const { element } = model;

const COLORS = DATA.colors.axes;
const BLACK = DATA.colors.palette.black;
const STILL = new URL("thandle-flip3d-still.png", import.meta.url).href;
const SPEEDS = [
  ["0.25", "0.25\u00d7 real time"], ["0.5", "0.5\u00d7 real time"], ["1", "real time"],
  ["2", "2\u00d7 real time"], ["4", "4\u00d7 real time"], ["flip", "one flip per 3 s"],
];
const TRACE_POINTS = 1200;
let counter = 0;

/** True where the browser can draw WebGL (asked once, on a canvas of our own, so that
 *  three.js never meets a missing context and logs an error). */
function webglAvailable() {
  try {
    const canvas = document.createElement("canvas");
    return Boolean(window.WebGLRenderingContext && (canvas.getContext("webgl2") || canvas.getContext("webgl")));
  } catch (error) {
    return false;
  }
}

function reducedMotion() {
  return Boolean(window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches);
}

function cross(u, v) {
  return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
}

function unit(v) {
  const size = Math.hypot(...v);
  return v.map((x) => x / size);
}

/** The handle in units of R, body axes from the centre of mass (thandle.bodies.THandle). */
function handleShape(a, b) {
  const zc = (0.5 * a * a + b * (a + 1)) / (a + b); // centre of mass on x3 (volumes pi a, pi b)
  return { a, b, zc, extent: Math.max(a + 2, b) };
}

// ------------------------------------------------------------------------------------

class FlipView {
  constructor(root, options = {}) {
    this.root = root;
    this.id = `thandle-flip3d-${++counter}`;
    this.onTime = options.onTime || null;
    this.showPlane = Boolean(options.plane);
    this.frameCosts = [];
    this.frameTimes = [];
    this.t = 0;
    this.rate = 1;
    this.speed = options.speed || "flip";
    this.azim = 0.6;
    this.elev = 0.35;
    this.zoom = 1;
    this.playing = false;
    this.values = null;
    root.classList.add("thandle-flip3d--ready");
    if (!(window.thandleThree && webglAvailable())) {
      this.fallback();
      return;
    }
    this.THREE = window.thandleThree;
    this.build();
    this.setParams(options.values || {});
    if (!reducedMotion() && options.autoplay !== false) {
      // it starts when it first comes into sight (at once where that cannot be known)
      if (this.onScreen) this.play();
      else this.waiting = true;
    } else {
      this.pause(); // reduced motion: it starts paused, and says so on its button
      this.render();
    }
  }

  fallback() {
    this.webgl = false;
    this.root.replaceChildren(
      element("p", {
        class: "tf-nowebgl", role: "note",
        text: "This browser cannot draw the 3D view of the tumbling handle (WebGL is not available). " +
          "The picture shows the book's handle (a = 3, b = 4) at t = 0, spinning about its crossbar x2 with J " +
          "(black) up; a moment later the crossbar turns over, and it flips back again and again.",
      }),
      element("img", {
        class: "tf-still", src: STILL,
        alt: "The T-handle at the start of its motion: the stem hangs below the crossbar, which spins about " +
          "its own axis x2, nearly along the angular momentum J.",
      }),
    );
  }

  // ----------------------------------------------------------------------------------
  build() {
    const THREE = this.THREE;
    this.webgl = true;
    this.canvas = element("canvas", {
      class: "tf-canvas", tabindex: "0", role: "img",
      title: "drag to turn the view, wheel or pinch to zoom; keys: arrows turn, + and - zoom, space plays or pauses",
    });
    this.clock = element("p", { class: "tf-clock", "aria-live": "off" });
    this.playButton = element("button", { type: "button", class: "tf-play", "aria-pressed": "false" });
    this.playButton.addEventListener("click", () => (this.playing ? this.pause() : this.play()));
    this.speedSelect = element("select", { id: `${this.id}-speed`, class: "tf-speed" });
    for (const [value, label] of SPEEDS) this.speedSelect.append(element("option", { value, text: label }));
    this.speedSelect.value = this.speed;
    this.speedSelect.addEventListener("change", () => this.setSpeed(this.speedSelect.value));
    this.slider = element("input", {
      type: "range", id: `${this.id}-time`, class: "tf-time", min: "0", max: "1", step: "any", value: "0",
    });
    this.slider.addEventListener("input", () => this.setTime(Number(this.slider.value)));
    const reset = element("button", { type: "button", class: "tf-reset", text: "Reset" });
    reset.addEventListener("click", () => this.reset());
    this.planeBox = element("input", { type: "checkbox", id: `${this.id}-plane`, class: "tf-plane" });
    this.planeBox.checked = this.showPlane;
    this.planeBox.addEventListener("change", () => {
      this.showPlane = this.planeBox.checked;
      this.updateTraces();
      this.drawFrame();
    });
    const controls = element("div", { class: "tf-controls", role: "group", "aria-label": "3D view controls" }, [
      this.playButton,
      element("label", { for: this.speedSelect.id, text: "speed" }), this.speedSelect,
      element("label", { for: this.slider.id, text: "time" }), this.slider,
      reset,
      element("span", { class: "tf-check" }, [this.planeBox,
        element("label", { for: this.planeBox.id, text: "invariable plane, herpolhode and the stem's tip" })]),
    ]);
    this.root.replaceChildren(element("div", { class: "tf-stage" }, [this.canvas, this.clock]), controls);

    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0xffffff, 1);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1.6, 0.1, 1000);
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.1));
    const light = new THREE.DirectionalLight(0xffffff, 2.2);
    light.position.set(3, 5, 8);
    this.camera.add(light);
    this.scene.add(this.camera);
    this.body = new THREE.Group();
    this.body.matrixAutoUpdate = false;
    this.scene.add(this.body);
    this.space = new THREE.Group();
    this.scene.add(this.space);
    this.bindOrbit();
    this.resize();
    if (window.ResizeObserver) new ResizeObserver(() => this.resize()).observe(this.root);
    // off screen the clock runs on but nothing is drawn (no work for a view no one sees)
    this.onScreen = !window.IntersectionObserver;
    if (window.IntersectionObserver) {
      new IntersectionObserver((entries) => {
        this.onScreen = entries[entries.length - 1].isIntersecting;
        if (!this.onScreen) return;
        if (this.waiting) {
          this.waiting = false;
          this.play();
        }
        this.render();
      }).observe(this.canvas);
    }
  }

  resize() {
    if (!this.webgl) return;
    const width = Math.max(240, Math.min(this.root.clientWidth || 640, 760));
    const height = Math.round(Math.min(0.62 * width, 440));
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setSize(width, height, true);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  clearGroup(group) {
    for (const child of [...group.children]) {
      group.remove(child);
      child.traverse((node) => {
        if (node.geometry) node.geometry.dispose();
        if (node.material) node.material.dispose();
      });
    }
  }

  arrow(direction, length, color, radius) {
    const THREE = this.THREE;
    const group = new THREE.Group();
    const material = new THREE.MeshStandardMaterial({ color, roughness: 0.6 });
    const head = 0.16 * length;
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length - head, 12), material);
    shaft.position.y = (length - head) / 2;
    const cone = new THREE.Mesh(new THREE.ConeGeometry(2.6 * radius, head, 16), material);
    cone.position.y = length - head / 2;
    group.add(shaft, cone);
    // the group's +y along direction
    const d = unit(direction);
    const axis = unit(Math.abs(d[1]) > 0.999999 ? [1, 0, 0] : cross([0, 1, 0], d));
    const angle = Math.acos(Math.max(-1, Math.min(1, d[1])));
    group.quaternion.setFromAxisAngle(new THREE.Vector3(...axis), d[1] > 0.999999 ? 0 : angle);
    return group;
  }

  /** Reshape the handle and restart the motion at t = 0 (clamped values, as the explorer's). */
  setParams(values) {
    if (!this.webgl) return;
    const limits = model.ranges(DATA);
    const v = {};
    for (const name of ["a", "b", "R", "epsilon"]) {
      const raw = Number(values[name] ?? limits[name].start);
      v[name] = Number.isFinite(raw) ? Math.min(Math.max(raw, limits[name].min), limits[name].max) : limits[name].start;
    }
    v.axis = [1, 2, 3].includes(Number(values.axis)) ? Number(values.axis) : 2;
    this.values = v;
    const views = model.explorerViews(DATA, v);
    const { moments, omega0 } = model.explorerSpin(DATA, v);
    this.free = model.freeMotion(moments, omega0);
    this.motion = views.motion;
    this.window = views.motion.t[views.motion.t.length - 1];
    this.flipInterval = views.motion.flipInterval;
    this.shape = handleShape(v.a, v.b);
    this.jHat = unit(moments.map((I, k) => I * omega0[k]));
    this.buildScene();
    this.slider.max = String(this.window);
    this.slider.step = String(this.window / 2000);
    this.setSpeed(this.speed);
    this.traces = null;
    this.updateTraces();
    this.setTime(0);
  }

  buildScene() {
    const THREE = this.THREE;
    const { a, b, zc, extent } = this.shape;
    this.clearGroup(this.body);
    this.clearGroup(this.space);
    const metal = new THREE.MeshStandardMaterial({ color: 0xb8bec6, metalness: 0.35, roughness: 0.45 });
    const stem = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, a, 40), metal);
    stem.rotation.x = Math.PI / 2; // three's cylinders stand on y; the stem lies along x3
    stem.position.z = a / 2 - zc;
    const bar = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, b, 40), metal.clone());
    bar.position.z = a + 1 - zc; // along x2, centred at x1 = 0, x3 = H1 + R
    const cap = new THREE.Mesh(new THREE.CircleGeometry(1.001, 40),
      new THREE.MeshBasicMaterial({ color: COLORS[2], side: THREE.DoubleSide }));
    cap.rotation.x = -Math.PI / 2; // facing +x2
    cap.position.set(0, b / 2 + 0.002, a + 1 - zc);
    this.body.add(stem, bar, cap);
    const reach = 0.75 * extent;
    for (const k of [1, 2, 3]) {
      const direction = [0, 0, 0];
      direction[k - 1] = 1;
      this.body.add(this.arrow(direction, reach, COLORS[k], 0.05 * Math.max(1, extent / 8)));
    }
    this.space.add(this.arrow(this.jHat, 0.95 * extent, BLACK, 0.07 * Math.max(1, extent / 8)));
    // the invariable plane above the handle: omega drawn to the scale that puts its tip on it
    const height = 0.9 * extent;
    this.omegaScale = height / (2 * this.free.T / this.free.J);
    const disc = new THREE.Mesh(new THREE.CircleGeometry(0.8 * extent, 64), new THREE.MeshBasicMaterial({
      color: 0x56b4e9, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false,
    }));
    const n = this.jHat;
    disc.position.set(height * n[0], height * n[1], height * n[2]);
    disc.lookAt(2 * height * n[0], 2 * height * n[1], 2 * height * n[2]);
    this.plane = new THREE.Group();
    this.plane.add(disc);
    this.herpolhode = this.traceLine(0x000000);
    this.tipTrace = this.traceLine(0xcc79a7);
    this.plane.add(this.herpolhode, this.tipTrace);
    this.space.add(this.plane);
    this.bodyEnds = [[0, b / 2, a + 1 - zc], [0, -b / 2, a + 1 - zc]];
    this.stemTip = [0, 0, -zc];
    this.placeCamera();
  }

  traceLine(color) {
    const THREE = this.THREE;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(3 * TRACE_POINTS), 3));
    geometry.setDrawRange(0, 0);
    return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color }));
  }

  /** The herpolhode (the tip of s omega, on the plane) and the stem tip's path over the whole
   *  window, computed once per handle; a frame only shows the part up to its time. */
  updateTraces() {
    if (!this.webgl) return;
    this.plane.visible = this.showPlane;
    if (!this.showPlane || this.traces) return;
    const her = this.herpolhode.geometry.attributes.position;
    const tip = this.tipTrace.geometry.attributes.position;
    const s = this.omegaScale;
    for (let i = 0; i < TRACE_POINTS; i++) {
      const t = (i * this.window) / (TRACE_POINTS - 1);
      const { matrix: R, omega } = model.attitudeAt(this.free, t);
      const apply = (v) => [0, 1, 2].map((r) => R[3 * r] * v[0] + R[3 * r + 1] * v[1] + R[3 * r + 2] * v[2]);
      const w = apply(omega);
      her.setXYZ(i, s * w[0], s * w[1], s * w[2]);
      const p = apply(this.stemTip);
      tip.setXYZ(i, p[0], p[1], p[2]);
    }
    her.needsUpdate = true;
    tip.needsUpdate = true;
    this.traces = true;
  }

  placeCamera() {
    const n = this.jHat;
    const e1 = unit(Math.abs(n[2]) < 0.9 ? cross(n, [0, 0, 1]) : cross(n, [1, 0, 0]));
    const e2 = cross(n, e1);
    const distance = 3.3 * this.shape.extent * this.zoom;
    const [ca, sa, ce, se] = [Math.cos(this.azim), Math.sin(this.azim), Math.cos(this.elev), Math.sin(this.elev)];
    const p = [0, 1, 2].map((k) => distance * (ce * ca * e1[k] + ce * sa * e2[k] + se * n[k]));
    this.camera.position.set(p[0], p[1], p[2]);
    this.camera.up.set(n[0], n[1], n[2]);
    this.camera.lookAt(0, 0, 0);
    this.camera.updateMatrixWorld();
  }

  // ----------------------------------------------------------------------------------
  setSpeed(value) {
    this.speed = SPEEDS.some(([v]) => v === value) ? value : "flip";
    if (this.speedSelect) this.speedSelect.value = this.speed;
    const cycle = this.flipInterval || (Number.isFinite(this.motion?.period) ? this.motion.period : 6);
    this.rate = this.speed === "flip" ? cycle / 3 : Number(this.speed);
    this.showClock();
  }

  play() {
    this.waiting = false;
    if (!this.webgl || this.playing) return;
    this.playing = true;
    this.last = null;
    this.playButton.textContent = "Pause";
    this.playButton.setAttribute("aria-pressed", "true");
    this.playButton.setAttribute("aria-label", "pause the motion");
    const step = (now) => {
      if (!this.playing) return;
      const start = performance.now();
      if (this.last !== null) {
        const dt = Math.min(now - this.last, 100) / 1000;
        this.frameTimes.push(now - this.last);
        this.advance(dt * this.rate);
      }
      this.last = now;
      // drawn at most about 30 times a second: smooth enough, and half the work on a fast screen
      if (this.onScreen && now - (this.drawnAt || -Infinity) >= 30) {
        this.render();
        this.drawnAt = now;
      }
      this.wholeFrame = performance.now() - start;
      this.keep(this.frameTimes);
      this.frame = requestAnimationFrame(step);
    };
    this.frame = requestAnimationFrame(step);
  }

  pause() {
    this.waiting = false;
    if (!this.webgl) return;
    this.playing = false;
    if (this.frame) cancelAnimationFrame(this.frame);
    this.playButton.textContent = "Play";
    this.playButton.setAttribute("aria-pressed", "false");
    this.playButton.setAttribute("aria-label", "play the motion");
  }

  reset() {
    this.azim = 0.6;
    this.elev = 0.35;
    this.zoom = 1;
    this.placeCamera();
    this.setTime(0);
  }

  advance(dt) {
    let t = this.t + dt;
    if (t > this.window) t %= this.window;
    this.update(t);
  }

  /** Show time t (s), clamped to the window; redraws when paused. */
  setTime(t) {
    if (!this.webgl) return;
    this.update(Math.min(Math.max(Number(t) || 0, 0), this.window));
    this.render();
  }

  /** The JavaScript part of a frame: the exact attitude at t and the scene's update. */
  update(t) {
    const start = performance.now();
    this.t = t;
    const { matrix: R, omega } = model.attitudeAt(this.free, t);
    this.body.matrix.set(R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, 0, 0, 0, 1);
    this.body.matrixWorldNeedsUpdate = true;
    if (this.showPlane) {
      const count = Math.min(TRACE_POINTS, 1 + Math.floor((t / this.window) * (TRACE_POINTS - 1)));
      this.herpolhode.geometry.setDrawRange(0, count);
      this.tipTrace.geometry.setDrawRange(0, count);
    }
    this.omega = omega;
    this.frameCosts.push(performance.now() - start);
    this.keep(this.frameCosts);
    this.slider.value = String(t);
    this.showClock();
    if (this.onTime) this.onTime(t, omega);
  }

  keep(list) {
    if (list.length > 2000) list.splice(0, list.length - 2000);
  }

  showClock() {
    if (!this.clock || this.window === undefined) return;
    const flips = this.flipInterval ? Math.floor(this.t / this.flipInterval + 0.5) : 0;
    const label = SPEEDS.find(([v]) => v === this.speed)[1];
    this.clock.textContent = `t = ${this.t.toFixed(1)} s of ${model.formatG(this.window, 3)} s (${label})` +
      (this.flipInterval ? `; flips so far: ${flips}, one every ${model.formatG(this.flipInterval, 3)} s` : "; no flips");
    this.slider.setAttribute("aria-valuetext", `${this.t.toFixed(1)} seconds`);
    this.canvas.setAttribute("aria-label",
      `The handle in 3D at t = ${this.t.toFixed(1)} s: the stem and crossbar, the body axes x1 blue, x2 ` +
      `vermillion, x3 green, and the fixed angular momentum J in black` +
      (this.flipInterval ? `; the spin about x${this.values.axis} flips every ${model.formatG(this.flipInterval, 3)} s.` : "."));
  }

  render() {
    if (!this.webgl || !this.free) return;
    this.renderer.render(this.scene, this.camera);
  }

  drawFrame() {
    this.setTime(this.t);
  }

  // ----------------------------------------------------------------------------------
  bindOrbit() {
    const canvas = this.canvas;
    canvas.style.touchAction = "none";
    const pointers = new Map();
    let spread = null;
    canvas.addEventListener("pointerdown", (event) => {
      pointers.set(event.pointerId, [event.clientX, event.clientY]);
      try {
        canvas.setPointerCapture(event.pointerId);
      } catch (error) {
        /* a synthetic pointer has no capture; dragging still works */
      }
    });
    canvas.addEventListener("pointermove", (event) => {
      const last = pointers.get(event.pointerId);
      if (!last) return;
      pointers.set(event.pointerId, [event.clientX, event.clientY]);
      if (pointers.size === 2) {
        const [p, q] = [...pointers.values()];
        const now = Math.hypot(p[0] - q[0], p[1] - q[1]);
        if (spread) this.zoomBy(spread / now);
        spread = now;
        return;
      }
      this.orbit(-0.01 * (event.clientX - last[0]), 0.01 * (event.clientY - last[1]));
    });
    const up = (event) => {
      pointers.delete(event.pointerId);
      spread = null;
    };
    canvas.addEventListener("pointerup", up);
    canvas.addEventListener("pointercancel", up);
    canvas.addEventListener("wheel", (event) => {
      event.preventDefault();
      this.zoomBy(Math.exp(0.001 * event.deltaY));
    }, { passive: false });
    canvas.addEventListener("keydown", (event) => {
      const turns = { ArrowLeft: [0.1, 0], ArrowRight: [-0.1, 0], ArrowUp: [0, -0.1], ArrowDown: [0, 0.1] };
      if (turns[event.key]) this.orbit(...turns[event.key]);
      else if (event.key === "+" || event.key === "=") this.zoomBy(1 / 1.1);
      else if (event.key === "-") this.zoomBy(1.1);
      else if (event.key === " ") this.playing ? this.pause() : this.play();
      else return;
      event.preventDefault();
    });
  }

  orbit(dAzim, dElev) {
    this.azim += dAzim;
    this.elev = Math.max(-1.5, Math.min(1.5, this.elev + dElev));
    this.placeCamera();
    this.render();
  }

  zoomBy(factor) {
    this.zoom = Math.max(0.3, Math.min(4, this.zoom * factor));
    this.placeCamera();
    this.render();
  }

  // ----------------------------------------------------------------------------------
  /** What the scene shows, read back from three.js: for tests and instructors. */
  state() {
    if (!this.webgl) return { webgl: false };
    this.body.updateMatrixWorld(true);
    const e = this.body.matrixWorld.elements; // column-major
    const matrix = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
    const width = this.canvas.clientWidth;
    const height = this.canvas.clientHeight;
    const toCanvas = (p) => {
      const v = new this.THREE.Vector3(...p).project(this.camera);
      return [(v.x + 1) * 0.5 * width, (1 - v.y) * 0.5 * height];
    };
    const ends = this.bodyEnds.map((p) => toCanvas(new this.THREE.Vector3(...p).applyMatrix4(this.body.matrixWorld).toArray()));
    return {
      webgl: true, t: this.t, playing: this.playing, rate: this.rate, speed: this.speed, window: this.window,
      flipInterval: this.flipInterval, matrix, ends, centre: toCanvas([0, 0, 0]), values: { ...this.values },
    };
  }
}

// ------------------------------------------------------------------------------------

const instances = [];
const THREE_URL = new URL("thandle-three.js", import.meta.url).href;
let threeLoading = null;

/** three.js's bundle, loaded once, when the first view comes near the screen: a page whose
 *  view no one scrolls to never parses it. Resolves to whether it is there. */
function loadThree() {
  if (window.thandleThree) return Promise.resolve(true);
  if (!threeLoading) {
    threeLoading = new Promise((resolve) => {
      const script = document.createElement("script");
      script.src = THREE_URL;
      script.onload = () => resolve(Boolean(window.thandleThree));
      script.onerror = () => resolve(false);
      document.head.append(script);
    });
  }
  return threeLoading;
}

/** A view that starts (three.js loaded, the scene built) when it first comes near the screen;
 *  until then it keeps the latest values it was given. */
class LazyView {
  constructor(root, options) {
    this.root = root;
    this.options = { ...options };
    this.view = null;
    const begin = () => loadThree().then(() => {
      try {
        this.view = new FlipView(root, this.options);
        instances.push(this.view);
      } catch (error) {
        root.append(element("p", { class: "tf-nowebgl", text: `The 3D view could not start: ${error && error.message}` }));
      }
    });
    if (!window.IntersectionObserver) {
      begin();
      return;
    }
    const observer = new IntersectionObserver((entries) => {
      if (!entries.some((entry) => entry.isIntersecting)) return;
      observer.disconnect();
      begin();
    }, { rootMargin: "200px" });
    observer.observe(root);
  }

  setParams(values) {
    if (this.view) this.view.setParams(values);
    else this.options.values = { ...values };
  }
}

function mount(root, options = {}) {
  return new LazyView(root, options);
}

function start() {
  for (const root of document.querySelectorAll(".thandle-flip3d")) {
    if (root.dataset.started) continue;
    root.dataset.started = "1";
    const d = root.dataset;
    mount(root, { values: { a: d.a, b: d.b, R: d.r, axis: d.axis, epsilon: d.epsilon }, plane: d.plane === "on" });
  }
  window.thandleFlip3d.ready = true;
}

window.thandleFlip3d = { mount, instances, ready: false, attitude: model.makeApi(DATA).attitude };
if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
