// The static explorer's numbers: a port of thandle.explorer_model.explorer_views to JavaScript.
//
// Every formula here is the package's, in the same order of operations, so that the
// browser and Python agree to rounding (tests/js/*.test.mjs with fixtures written by
// Python, and tests/book/test_static_explorer.py in a real browser):
//
//   momentsFromRatios        thandle.bodies.moments_from_ratios (times pi mu R^5 / 12: steel, R in cm)
//   intermediateAxisCode     thandle.stability.intermediate_axis_map
//   axisStability            thandle.stability.axis_stability
//   flipIntervalEstimate     thandle.flip.flip_interval_estimate
//   motionParameters         thandle.euler._motion (regimes, orderings, separatrix, signs, phase)
//   torqueFreeExact          thandle.euler.torque_free_exact
//   polhodePeriod            thandle.euler.polhode_period
//   polhode, separatrices,   thandle.polhode (closed-form curves on the energy ellipsoid)
//   polhodeFamily
//   freeMotion, attitudeAt,  thandle.poinsot.orientation_exact (Carlson's R_F and R_J for the
//   attitudeExact            elliptic integral of the third kind in the precession angle)
//   explorerViews            thandle.explorer_model.explorer_views
//   summaryLines             thandle.explorer_model.summary_lines
//
// The Jacobi functions sn, cn, dn come from the arithmetic-geometric mean (descending
// Landen) scale of DLMF 22.20(ii), as scipy.special.ellipj (Cephes ellpj) computes them,
// with the ascending Landen transformation of thandle.euler near m = 1; K(m) is the AGM,
// K = pi / (2 AGM(1, sqrt(1 - m))); the incomplete integral F(phi|m) is Carlson's R_F.
//
// Constants that Python owns (the slider ranges, the material and its density, the unit
// of the radius, the tolerance for equal moments, the window of the omega(t) view, the
// number of curves and points) are not written here:
// they come in `config`, which tools/write_explorer_data.py writes from thandle itself.
//
// This module touches no DOM (element() alone makes nodes, when a page calls it: the
// explorer and the 3D view share it here, the one module both of them import), so
// node's test runner imports it as it is.

const EPS = Number.EPSILON; // numpy.finfo(float).eps
const MACHEP = 1.11022302462515654042e-16; // Cephes' machine epsilon (2^-53)

// ------------------------------------------------------------------------------------
// small helpers

/** numpy.argsort of three numbers (ties keep their order, as kind="stable"). */
export function argsort3(values) {
  return [0, 1, 2].sort((i, j) => (values[i] - values[j]) || (i - j));
}

/** numpy.linspace(start, stop, num). */
export function linspace(start, stop, num) {
  const out = new Float64Array(num);
  if (num === 1) {
    out[0] = start;
    return out;
  }
  const step = (stop - start) / (num - 1);
  for (let i = 0; i < num; i++) out[i] = start + i * step;
  out[num - 1] = stop;
  return out;
}

/** numpy.round (round half to even). */
function roundHalfEven(x) {
  const r = Math.round(x);
  return Math.abs(x - Math.trunc(x)) === 0.5 ? 2 * Math.round(x / 2) : r;
}

function copysign(magnitude, sign) {
  const m = Math.abs(magnitude);
  return sign < 0 || Object.is(sign, -0) ? -m : m;
}

// ------------------------------------------------------------------------------------
// elliptic functions

/** Complete elliptic integral K(m) from m1 = 1 - m, by the arithmetic-geometric mean;
 *  Infinity at m1 = 0 (scipy.special.ellipkm1). */
export function ellipKm1(m1) {
  if (!(m1 >= 0 && m1 <= 1)) return NaN;
  if (m1 === 0) return Infinity;
  let a = 1.0;
  let b = Math.sqrt(m1);
  for (let i = 0; i < 64 && Math.abs(a - b) > 2 * EPS * a; i++) {
    const next = 0.5 * (a + b);
    b = Math.sqrt(a * b);
    a = next;
  }
  return Math.PI / (a + b);
}

/** Carlson's symmetric integral R_F(x, y, z) (DLMF 19.16.1), by duplication (DLMF 19.36.1). */
export function carlsonRF(x, y, z) {
  let xn = x;
  let yn = y;
  let zn = z;
  const a0 = (x + y + z) / 3;
  let an = a0;
  // stop when 4^-n Q < |A_n|; then the fifth-order series is exact to rounding
  const q = Math.pow(3 * EPS, -1 / 6) * Math.max(Math.abs(a0 - x), Math.abs(a0 - y), Math.abs(a0 - z));
  let f = 1.0;
  for (let i = 0; i < 200 && q * f >= Math.abs(an); i++) {
    const sx = Math.sqrt(xn);
    const sy = Math.sqrt(yn);
    const sz = Math.sqrt(zn);
    const lam = sx * sy + sx * sz + sy * sz;
    xn = 0.25 * (xn + lam);
    yn = 0.25 * (yn + lam);
    zn = 0.25 * (zn + lam);
    an = 0.25 * (an + lam);
    f *= 0.25;
  }
  const X = ((a0 - x) * f) / an;
  const Y = ((a0 - y) * f) / an;
  const Z = -(X + Y);
  const e2 = X * Y - Z * Z;
  const e3 = X * Y * Z;
  return (1 - e2 / 10 + e3 / 14 + (e2 * e2) / 24 - (3 * e2 * e3) / 44) / Math.sqrt(an);
}

/** Carlson's degenerate integral R_C(x, y) for x >= 0, y > 0 (DLMF 19.2.17), by duplication
 *  (Carlson 1995, section 2: the series in s = (y - x) / (3 A) after the steps). */
export function carlsonRC(x, y) {
  let xn = x;
  let yn = y;
  const a0 = (x + 2 * y) / 3;
  let an = a0;
  const q = Math.pow(3 * EPS, -1 / 8) * Math.abs(a0 - x);
  let f = 1.0;
  for (let i = 0; i < 200 && q * f >= Math.abs(an); i++) {
    const lam = 2 * Math.sqrt(xn) * Math.sqrt(yn) + yn;
    xn = 0.25 * (xn + lam);
    yn = 0.25 * (yn + lam);
    an = 0.25 * (an + lam);
    f *= 0.25;
  }
  const s = ((y - a0) * f) / an;
  const s2 = s * s;
  return (1 + s2 * (3 / 10 + s * (1 / 7 + s * (3 / 8 + s * (9 / 22 + s * (159 / 208 + s * (9 / 8))))))) / Math.sqrt(an);
}

/** Carlson's symmetric integral R_J(x, y, z, p) for x, y, z >= 0 (at most one zero) and
 *  p > 0 (DLMF 19.16.2), by duplication (Carlson 1995, section 2), as scipy.special.elliprj. */
export function carlsonRJ(x, y, z, p) {
  let xn = x;
  let yn = y;
  let zn = z;
  let pn = p;
  const a0 = (x + y + z + 2 * p) / 5;
  let an = a0;
  const delta = (p - x) * (p - y) * (p - z);
  const q = Math.pow(EPS / 4, -1 / 6) *
    Math.max(Math.abs(a0 - x), Math.abs(a0 - y), Math.abs(a0 - z), Math.abs(a0 - p));
  let f = 1.0; // 4^-n
  let sum = 0.0;
  for (let i = 0; i < 200 && q * f >= Math.abs(an); i++) {
    const sx = Math.sqrt(xn);
    const sy = Math.sqrt(yn);
    const sz = Math.sqrt(zn);
    const sp = Math.sqrt(pn);
    const lam = sx * sy + sx * sz + sy * sz;
    const d = (sp + sx) * (sp + sy) * (sp + sz);
    const e = (f * f * f * delta) / (d * d);
    sum += (f / d) * carlsonRC(1, 1 + e);
    xn = 0.25 * (xn + lam);
    yn = 0.25 * (yn + lam);
    zn = 0.25 * (zn + lam);
    pn = 0.25 * (pn + lam);
    an = 0.25 * (an + lam);
    f *= 0.25;
  }
  const X = ((a0 - x) * f) / an;
  const Y = ((a0 - y) * f) / an;
  const Z = ((a0 - z) * f) / an;
  const P = -(X + Y + Z) / 2;
  const xyz = X * Y * Z;
  const e2 = X * Y + X * Z + Y * Z - 3 * P * P;
  const e3 = xyz + 2 * e2 * P + 4 * P * P * P;
  const e4 = (2 * xyz + e2 * P + 3 * P * P * P) * P;
  const e5 = xyz * P * P;
  const series = 1 - (3 * e2) / 14 + e3 / 6 + (9 * e2 * e2) / 88 - (3 * e4) / 22 - (9 * e2 * e3) / 52 + (3 * e5) / 26;
  return (f * series) / (an * Math.sqrt(an)) + 6 * sum;
}

/** Incomplete elliptic integral F(phi|m) for |phi| <= pi/2 (scipy.special.ellipkinc). */
export function ellipF(phi, m) {
  const s = Math.sin(phi);
  const c = Math.cos(phi);
  return s * carlsonRF(c * c, 1 - m * s * s, 1);
}

/** sn(u|m), cn(u|m), dn(u|m) for 0 <= m <= 1: Cephes ellpj, as scipy.special.ellipj. */
export function ellipj(u, m) {
  if (!(m >= 0 && m <= 1)) return [NaN, NaN, NaN];
  if (m < 1.0e-9) {
    const t = Math.sin(u);
    const b = Math.cos(u);
    const ai = 0.25 * m * (u - t * b);
    return [t - ai * b, b + ai * t, 1.0 - 0.5 * m * t * t];
  }
  if (m >= 0.9999999999) {
    let ai = 0.25 * (1.0 - m);
    const b = Math.cosh(u);
    const t = Math.tanh(u);
    const phi = 1.0 / b;
    const twon = b * Math.sinh(u);
    const sn = t + (ai * (twon - u)) / (b * b);
    ai *= t * phi;
    return [sn, phi - ai * (twon - u), phi + ai * (twon + u)];
  }
  // the AGM scale (DLMF 22.20(ii))
  const a = [1.0];
  const c = [Math.sqrt(m)];
  let b = Math.sqrt(1.0 - m);
  let twon = 1.0;
  let i = 0;
  while (Math.abs(c[i] / a[i]) > MACHEP && i <= 7) {
    const ai = a[i];
    ++i;
    c[i] = (ai - b) / 2.0;
    const t = Math.sqrt(ai * b);
    a[i] = (ai + b) / 2.0;
    b = t;
    twon *= 2.0;
  }
  // backward recurrence
  let phi = twon * a[i] * u;
  let last = phi;
  do {
    const t = (c[i] * Math.sin(phi)) / a[i];
    last = phi;
    phi = (Math.asin(t) + phi) / 2.0;
  } while (--i);
  const sn = Math.sin(phi);
  const cn = Math.cos(phi);
  const dnfix = Math.cos(phi - last);
  const dn = Math.abs(dnfix) < 0.1 ? Math.sqrt(1 - m * sn * sn) : cn / dnfix;
  return [sn, cn, dn];
}

// Below this value of 1 - m the Jacobi functions go through one ascending Landen
// transformation (A&S 16.14), as in thandle.euler (_LANDEN_BELOW there).
const LANDEN_BELOW = 1e-3;

/** sn, cn, dn for 0 <= v <= K/2 and m close to 1 (thandle.euler._jacobi_quarter). */
function jacobiQuarter(v, m, m1) {
  const k = Math.sqrt(m);
  const root = m1 / ((1.0 + k) * (1.0 + k));
  const mu = (4.0 * k) / ((1.0 + k) * (1.0 + k));
  const [s, c, d] = ellipj(v / (1.0 + root), 1.0 - root * root);
  return [
    ((1.0 + root) * s * c) / d,
    (((1.0 + root) / mu) * (d * d - root)) / d,
    (((1.0 - root) / mu) * (d * d + root)) / d,
  ];
}

/** sn(u|m), cn(u|m), dn(u|m) for any real u (thandle.euler._jacobi). */
export function jacobi(u, m, m1, K) {
  if (m1 === 0.0) {
    const decay = Math.exp(-Math.abs(u));
    const sech = (2.0 * decay) / (1.0 + decay * decay);
    return [Math.tanh(u), sech, sech];
  }
  u = u - 4.0 * K * roundHalfEven(u / (4.0 * K));
  if (m1 >= LANDEN_BELOW) return ellipj(u, m);
  const sign = u < 0 ? -1.0 : 1.0;
  let w = Math.abs(u);
  const mirror = w > K;
  if (mirror) w = 2.0 * K - w;
  const upper = w > 0.5 * K;
  const v = upper ? K - w : w;
  const [s, c, d] = jacobiQuarter(v, m, m1);
  const root = Math.sqrt(m1);
  const sn = (upper ? c / d : s) * sign;
  const cn = (upper ? (root * s) / d : c) * (mirror ? -1.0 : 1.0);
  const dn = upper ? root / d : d;
  return [sn, cn, dn];
}

// ------------------------------------------------------------------------------------
// the exact torque-free solution (thandle.euler)

const SEPARATRIX_ULPS = 8.0;
const EVEN = new Set(["0,1,2", "1,2,0", "2,0,1"]);

function parity(p, q, r) {
  return EVEN.has(`${p},${q},${r}`) ? 1 : -1;
}

function isSteady(moments, w) {
  return [[0, 1], [1, 2], [0, 2]].every(([i, j]) => w[i] * w[j] === 0 || moments[i] === moments[j]);
}

/** u0 with sn(u0|m) = sn0 and cn(u0|m) = cn0 >= 0 (thandle.euler._phase). */
function phase(sn0, cn0, m, m1, K) {
  const norm = Math.hypot(sn0, cn0);
  sn0 /= norm;
  cn0 /= norm;
  if (m1 === 0.0) {
    if (cn0 < 1e-150) {
      return copysign(cn0 > 0 ? Math.log(2.0 * Math.abs(sn0)) - Math.log(cn0) : Infinity, sn0);
    }
    return Math.asinh(sn0 / cn0);
  }
  if (m1 + m * cn0 * cn0 > Math.sqrt(m1)) return ellipF(Math.atan2(sn0, cn0), m);
  const psi = Math.atan2(cn0, Math.sqrt(m1) * Math.abs(sn0));
  return copysign(K - ellipF(psi, m), sn0);
}

/** Elliptic parameters of the free motion from omega0 (thandle.euler._motion). */
export function motionParameters(moments, w0) {
  const scale = Math.max(Math.abs(w0[0]), Math.abs(w0[1]), Math.abs(w0[2]));
  if (scale === 0.0) {
    return { constant: true, p: 0, q: 1, r: 2, amplitude: [...w0], lam: 0, u0: 0, m: 0, m1: 1, K: Infinity };
  }
  const w = w0.map((x) => x / scale);
  const [a, b, c] = argsort3(moments);
  const Ia = moments[a];
  const Ib = moments[b];
  const Ic = moments[c];
  const termA = Ia * (Ia - Ib) * (w[a] * w[a]);
  const termC = Ic * (Ic - Ib) * (w[c] * w[c]);
  let dMid = termA + termC;
  const onSeparatrix = Math.abs(dMid) <= SEPARATRIX_ULPS * EPS * (Math.abs(termA) + Math.abs(termC));
  if (onSeparatrix) dMid = 0.0;
  const [p, q, r] = dMid >= 0 ? [a, b, c] : [c, b, a];
  const Ip = moments[p];
  const Iq = moments[q];
  const Ir = moments[r];
  const nR = Ip * (Ir - Ip) * (w[p] * w[p]) + Iq * (Ir - Iq) * (w[q] * w[q]);
  const dP = Iq * (Iq - Ip) * (w[q] * w[q]) + Ir * (Ir - Ip) * (w[r] * w[r]);
  const lam2 = ((Ir - Iq) * dP) / (Ip * Iq * Ir);
  const lam = lam2 > 0 ? Math.sqrt(lam2) : 0.0;
  let m;
  let m1;
  if (lam > 0) {
    m = Math.min(Math.max(((Iq - Ip) * nR) / ((Ir - Iq) * dP), 0.0), 1.0);
    m1 = onSeparatrix ? 0.0 : Math.min(Math.max(((Ir - Ip) * dMid) / ((Ir - Iq) * dP), 0.0), 1.0);
  } else {
    m = 0.0;
    m1 = 1.0;
  }
  const K = ellipKm1(m1);
  if (lam === 0 || nR === 0 || isSteady(moments, w)) {
    return { constant: true, p, q, r, amplitude: [...w0], lam: lam * scale, u0: 0, m, m1, K };
  }
  const ampP = Math.sqrt(nR / (Ip * (Ir - Ip)));
  const ampQ = Math.sqrt(nR / (Iq * (Ir - Iq)));
  const ampR = Math.sqrt(dP / (Ir * (Ir - Ip)));
  const sP = w[p] < 0 ? -1.0 : 1.0;
  const sR = w[r] < 0 ? -1.0 : 1.0;
  const sQ = parity(p, q, r) * Math.sign(Ir - Iq) * sP * sR;
  const u0 = phase(w[q] / (sQ * ampQ), w[p] / (sP * ampP), m, m1, K);
  const amplitude = [0.0, 0.0, 0.0];
  amplitude[p] = scale * sP * ampP;
  amplitude[q] = scale * sQ * ampQ;
  amplitude[r] = scale * sR * ampR;
  return { constant: false, p, q, r, amplitude, lam: scale * lam, u0, m, m1, K };
}

/** Exact body-frame omega(t), rows [w1, w2, w3] (thandle.euler.torque_free_exact). */
export function torqueFreeExact(moments, w0, times) {
  const n = times.length;
  const out = new Array(n);
  const scale = Math.max(Math.abs(w0[0]), Math.abs(w0[1]), Math.abs(w0[2]));
  if (scale === 0.0) {
    for (let i = 0; i < n; i++) out[i] = [0, 0, 0];
    return out;
  }
  const motion = motionParameters(moments, w0.map((x) => x / scale));
  if (motion.constant) {
    for (let i = 0; i < n; i++) out[i] = [w0[0], w0[1], w0[2]];
    return out;
  }
  const { lam, u0 } = motion;
  for (let i = 0; i < n; i++) {
    out[i] = omegaAt(motion, u0 + lam * (scale * times[i])).map((w) => scale * w);
  }
  return out;
}

/** omega [w1, w2, w3] of a non-constant `motion` at the elliptic argument u (thandle.euler._omega_at). */
function omegaAt(motion, u) {
  const { p, q, r, amplitude, m, m1, K } = motion;
  // m = 0: a symmetric body, uniform precession, exact trigonometry
  const [sn, cn, dn] = m === 0.0 ? [Math.sin(u), Math.cos(u), 1.0] : jacobi(u, m, m1, K);
  const omega = [0, 0, 0];
  omega[p] = amplitude[p] * cn;
  omega[q] = amplitude[q] * sn;
  omega[r] = amplitude[r] * dn;
  return omega;
}

/** Period of omega(t); Infinity on a separatrix (thandle.euler.polhode_period). */
export function polhodePeriod(moments, w0) {
  const motion = motionParameters(moments, w0);
  if (motion.lam === 0.0 || motion.m1 === 0.0) return Infinity;
  return (4.0 * motion.K) / motion.lam;
}

// ------------------------------------------------------------------------------------
// the attitude in space (thandle.poinsot.orientation_exact)

/** The motion that starts at omega0, ready for attitudeAt: the elliptic parameters, the
 *  axes (a, b, r) of the Euler angles, |J|, T, the characteristic n <= 0 and the complete
 *  integral Pi(n|m) of the precession angle, and the space frame (X, Y, Z along J).
 *  Throws on a separatrix, where thandle.poinsot refuses too (no finite period). */
export function freeMotion(moments, w0) {
  const motion = motionParameters(moments, w0);
  const J = Math.hypot(moments[0] * w0[0], moments[1] * w0[1], moments[2] * w0[2]);
  if (motion.constant) return { constant: true, moments, w0, J };
  if (motion.m1 === 0.0) {
    throw new Error(`omega0 = [${w0}] lies on a separatrix of I = [${moments}]: the motion has no finite period`);
  }
  const { p, q, r, amplitude, m, m1 } = motion;
  const [a, b] = parity(p, q, r) === 1 ? [p, q] : [q, p];
  const T = 0.5 * (moments[0] * w0[0] * w0[0] + moments[1] * w0[1] * w0[1] + moments[2] * w0[2] * w0[2]);
  const n = m === 0.0 ? 0.0 : (-m * (moments[r] * amplitude[r]) ** 2) / (moments[p] * amplitude[p]) ** 2;
  const complete = carlsonRF(0.0, m1, 1.0) + (n / 3.0) * carlsonRJ(0.0, m1, 1.0, 1.0 - n);
  // the space frame, rows X, Y, Z in space components (poinsot._frame)
  const Z = [0, 1, 2].map((k) => (moments[k] * w0[k]) / J);
  const X = [Z[1] * (r === 2 ? 1 : 0) - Z[2] * (r === 1 ? 1 : 0),
    Z[2] * (r === 0 ? 1 : 0) - Z[0] * (r === 2 ? 1 : 0),
    Z[0] * (r === 1 ? 1 : 0) - Z[1] * (r === 0 ? 1 : 0)];
  const size = Math.hypot(...X);
  for (let k = 0; k < 3; k++) X[k] /= size;
  const Y = [Z[1] * X[2] - Z[2] * X[1], Z[2] * X[0] - Z[0] * X[2], Z[0] * X[1] - Z[1] * X[0]];
  const free = { constant: false, moments, w0, motion, axes: [a, b, r], J, T, n, complete, frame: [X, Y, Z] };
  free.phase0 = thirdKind(free, motion.u0);
  return free;
}

/** G(u) = int_0^u dv / (1 - n sn^2 v) for any real u (thandle.poinsot._third_kind): u reduced
 *  by the period 2K of the integrand, then Carlson's R_F and R_J (DLMF 19.25.14). */
function thirdKind(free, u) {
  const { m, m1, K } = free.motion;
  if (m === 0.0) return u;
  const n = free.n;
  const turns = roundHalfEven(u / (2.0 * K));
  const w = u - 2.0 * K * turns;
  const [sn, cnRaw, dn] = jacobi(w, m, m1, K);
  const cn = Math.max(cnRaw, 0.0);
  const s2 = sn * sn;
  const partial = sn * carlsonRF(cn * cn, dn * dn, 1.0) + (n / 3.0) * sn * s2 * carlsonRJ(cn * cn, dn * dn, 1.0, 1.0 - n * s2);
  return 2.0 * free.complete * turns + partial;
}

/** The body -> space rotation at time t (s) as a row-major array of 9 numbers, R(0) = 1,
 *  and the body omega(t): Z-X-Z Euler angles relative to the frame of J (poinsot._rotations). */
export function attitudeAt(free, t) {
  if (free.constant) return steadyAttitude(free.w0, t);
  const { moments, motion, J } = free;
  const [a, b, r] = free.axes;
  const { p, lam, u0 } = motion;
  const u = u0 + lam * t;
  const omega = omegaAt(motion, u);
  const Jb = [moments[0] * omega[0], moments[1] * omega[1], moments[2] * omega[2]];
  const theta = Math.acos(Math.min(Math.max(Jb[r] / J, -1.0), 1.0));
  const psi = Math.atan2(Jb[a], Jb[b]);
  const coefficient = (J * (moments[r] - moments[p])) / (moments[r] * moments[p] * lam);
  const phi = (J * t) / moments[r] + coefficient * (thirdKind(free, u) - free.phase0);
  // E = Rz(phi) Rx(theta) Rz(psi), then R = F^T E P with P the rows e_a, e_b, e_r
  const [c1, s1] = [Math.cos(phi), Math.sin(phi)];
  const [c2, s2] = [Math.cos(theta), Math.sin(theta)];
  const [c3, s3] = [Math.cos(psi), Math.sin(psi)];
  const E = [
    [c1 * c3 - s1 * c2 * s3, -c1 * s3 - s1 * c2 * c3, s1 * s2],
    [s1 * c3 + c1 * c2 * s3, -s1 * s3 + c1 * c2 * c3, -c1 * s2],
    [s2 * s3, s2 * c3, c2],
  ];
  const F = free.frame;
  const out = new Array(9);
  const columns = [a, b, r];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[3 * i + columns[j]] = F[0][i] * E[0][j] + F[1][i] * E[1][j] + F[2][i] * E[2][j];
    }
  }
  return { matrix: out, omega };
}

/** Steady spin: a uniform rotation about omega0 (Rodrigues' formula); omega stays omega0. */
function steadyAttitude(w0, t) {
  const rate = Math.hypot(...w0);
  const [x, y, z] = w0.map((w) => w / rate);
  const angle = rate * t;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const v = 1 - c;
  const matrix = [
    c + x * x * v, x * y * v - z * s, x * z * v + y * s,
    y * x * v + z * s, c + y * y * v, y * z * v - x * s,
    z * x * v - y * s, z * y * v + x * s, c + z * z * v,
  ];
  return { matrix, omega: [...w0] };
}

/** Body -> space rotations at the times, each as 3 rows of 3 numbers (orientation_exact). */
export function attitudeExact(moments, w0, times) {
  const free = freeMotion(moments, w0);
  return Array.from(times, (t) => {
    const R = attitudeAt(free, t).matrix;
    return [R.slice(0, 3), R.slice(3, 6), R.slice(6, 9)];
  });
}

// ------------------------------------------------------------------------------------
// the body: moments, intermediate axis, stability

/** Principal moments (kg m^2) and mass (kg) of the explorer's handle of ratios a, b and
 *  radius R in the slider's unit (thandle.explorer_model.body_views: steel, R in cm). */
export function momentsFromRatios(config, a, b, R) {
  const common = a ** 4 + 4 * a ** 3 * b + 3 * a ** 2 * (4 * b + 1);
  const i1 = (common + a * b * (b ** 2 + 18) + b ** 2 * (b ** 2 + 3)) / (a + b);
  const i2 = (common + 21 * a * b + 6 * b ** 2) / (a + b);
  const i3 = 6 * a + b ** 3 + 3 * b;
  const r = R * config.length_unit; // m
  // products, not powers, as in Python: the same rounding on both sides
  const scale = (config.density * Math.PI * (r * r * r * r * r)) / 12;
  const mass = config.density * Math.PI * (r * r * r) * (a + b);
  return { reduced: [i1, i2, i3], moments: [i1 * scale, i2 * scale, i3 * scale], mass };
}

/** 1, 2 or 3 for the intermediate axis; 0 where two moments are equal (intermediate_axis_map). */
export function intermediateAxisCode(reduced, rtol) {
  const order = argsort3(reduced);
  const ordered = order.map((k) => reduced[k]);
  const spread = rtol * ordered[2];
  const degenerate = ordered[1] - ordered[0] <= spread || ordered[2] - ordered[1] <= spread;
  return degenerate ? 0 : order[1] + 1;
}

/** Linear stability of spin about axis k (thandle.stability.axis_stability). */
export function axisStability(moments, k, spin, rtol = 1e-9) {
  const [i, j] = [0, 1, 2].filter((x) => x !== k - 1);
  const Ik = moments[k - 1];
  const Ii = moments[i];
  const Ij = moments[j];
  const lambdaSquared = (spin ** 2 * (Ik - Ii) * (Ij - Ik)) / (Ii * Ij);
  const spread = rtol * Math.max(...moments);
  if (Math.abs(Ik - Ii) <= spread || Math.abs(Ik - Ij) <= spread) {
    return { axis: k, kind: "degenerate", rate: 0.0, lambdaSquared: 0.0 };
  }
  return {
    axis: k,
    kind: lambdaSquared > 0 ? "unstable" : "stable",
    rate: Math.sqrt(Math.abs(lambdaSquared)),
    lambdaSquared,
  };
}

/** The other axis with the larger moment (the default `toward` of thandle.flip). */
export function towardAxis(moments, k) {
  let best = null;
  for (const j of [1, 2, 3]) {
    if (j !== k && (best === null || moments[j - 1] > moments[best - 1])) best = j;
  }
  return best;
}

/** (2 / lambda) ln(C / epsilon), the small-tip flip interval (thandle.flip.flip_interval_estimate). */
export function flipIntervalEstimate(moments, spin, epsilon) {
  const q = argsort3(moments)[1] + 1;
  const j = towardAxis(moments, q);
  const k = 6 - q - j;
  const Iq = moments[q - 1];
  const Ij = moments[j - 1];
  const Ik = moments[k - 1];
  const rate = axisStability(moments, q, spin).rate;
  const C = 4.0 * Math.sqrt((Iq * (Iq - Ik)) / (Ij * (Ij - Ik)));
  return (2.0 / rate) * Math.log(C / epsilon);
}

// ------------------------------------------------------------------------------------
// polhodes on the energy ellipsoid (thandle.polhode), in coordinates J / sqrt(2T)

const POLHODE_RTOL = 1e-12;

/** The two branches of the polhode |J| = J at energy T: [branch][point] = [J1, J2, J3]. */
export function polhode(moments, T, J, n) {
  const order = argsort3(moments);
  const separatrix = 2 * T * moments[order[1]];
  const J2 = J * J;
  const regime = Math.abs(J2 - separatrix) <= POLHODE_RTOL * 2 * T * moments[order[2]] ? 0 : J2 > separatrix ? 1 : -1;
  if (regime === 0) return null;
  const p = regime > 0 ? order[2] : order[0];
  const [q, r] = [0, 1, 2].filter((k) => k !== p);
  const inverse = moments.map((x) => 1.0 / x);
  const rhs = 2 * T - J2 * inverse[p];
  const A = Math.sqrt(Math.max(rhs / (inverse[q] - inverse[p]), 0.0));
  const B = Math.sqrt(Math.max(rhs / (inverse[r] - inverse[p]), 0.0));
  const phi = linspace(0.0, 2 * Math.PI, n);
  const branches = [[], []];
  for (let i = 0; i < n; i++) {
    const Jq = A * Math.cos(phi[i]);
    const Jr = B * Math.sin(phi[i]);
    const Jp = Math.sqrt(Math.max(J2 - Jq * Jq - Jr * Jr, 0.0));
    [1.0, -1.0].forEach((sign, branch) => {
      const point = [0, 0, 0];
      point[p] = sign * Jp;
      point[q] = Jq;
      point[r] = Jr;
      branches[branch].push(point);
    });
  }
  return branches;
}

/** Polhodes for |J|^2 spaced evenly on both sides of the separatrix (polhode_family),
 *  with the axis (1, 2, 3) each one circles. */
export function polhodeFamily(moments, T, perRegime, n) {
  const order = argsort3(moments);
  const [low, mid, high] = order.map((k) => 2 * T * moments[k]);
  const squares = [];
  for (const [lo, hi] of [[low, mid], [mid, high]]) {
    if (hi - lo > POLHODE_RTOL * high) {
      for (let i = 1; i <= perRegime; i++) squares.push(lo + ((hi - lo) * i) / (perRegime + 1));
    }
  }
  const ordered = order.map((k) => moments[k]);
  return squares.map((square) => {
    const J = Math.sqrt(square);
    // explorer_model: J^2 > I_mid (at 2T = 1) circles the largest moment, else the smallest
    const axis = J ** 2 > ordered[1] ? order[2] + 1 : order[0] + 1;
    return { J, axis, branches: polhode(moments, T, J, n) };
  });
}

/** The two separatrices, great circles through the middle axis (thandle.polhode.separatrices). */
export function separatrices(moments, T, n) {
  const [a, m, c] = argsort3(moments);
  if (moments[c] - moments[a] <= POLHODE_RTOL * moments[c]) return [];
  const inverse = moments.map((x) => 1.0 / x);
  const alpha = Math.sqrt(Math.max(inverse[m] - inverse[c], 0.0));
  const beta = Math.sqrt(Math.max(inverse[a] - inverse[m], 0.0));
  const radius = Math.sqrt(2 * T * moments[m]);
  const theta = linspace(0.0, 2 * Math.PI, n);
  return [1.0, -1.0].map((sign) => {
    const u = [0, 0, 0];
    u[a] = alpha;
    u[c] = sign * beta;
    const norm = Math.hypot(u[0], u[1], u[2]);
    const unit = u.map((x) => x / norm);
    const curve = [];
    for (let i = 0; i < n; i++) {
      const point = [0, 0, 0];
      for (let k = 0; k < 3; k++) {
        point[k] = radius * (Math.cos(theta[i]) * (k === m ? 1 : 0) + Math.sin(theta[i]) * unit[k]);
      }
      curve.push(point);
    }
    return curve;
  });
}

// ------------------------------------------------------------------------------------
// checking the explorer's inputs

const AXES = [1, 2, 3];

/** The slider ranges, as {name: {min, max, step, start}}, from the config Python wrote. */
export function ranges(config) {
  const out = {};
  for (const [name, [min, max, step, start]] of Object.entries(config.sliders)) {
    out[name] = { min, max, step, start };
  }
  const log = out.log10_epsilon;
  out.epsilon = { min: 10 ** log.min, max: 10 ** log.max, step: null, start: 10 ** log.start };
  return out;
}

/** Checks {a, b, R, axis, epsilon}; returns {values} or {error} naming the bad value. */
export function checkParams(config, params) {
  if (params === null || typeof params !== "object") {
    return { error: `params must be an object {a, b, R, axis, epsilon}, got ${String(params)}` };
  }
  const limits = ranges(config);
  const values = {};
  for (const name of ["a", "b", "R", "epsilon"]) {
    const raw = params[name] === undefined ? limits[name].start : params[name];
    const value = typeof raw === "string" && raw.trim() !== "" ? Number(raw) : raw;
    if (typeof value !== "number" || !Number.isFinite(value)) {
      return { error: `${name} must be a finite number, got ${typeof raw === "string" ? JSON.stringify(raw) : String(raw)}` };
    }
    if (value <= 0) return { error: `${name} must be positive, got ${value}` };
    const { min, max } = limits[name];
    // a relative slack of 1e-12 lets 10**-0.5 and friends through after a round trip
    if (value < min * (1 - 1e-12) || value > max * (1 + 1e-12)) {
      return { error: `${name} must lie between ${formatG(min, 3)} and ${formatG(max, 3)} (the slider's range), got ${value}` };
    }
    values[name] = value;
  }
  const axis = params.axis === undefined ? 2 : typeof params.axis === "string" ? Number(params.axis) : params.axis;
  if (!AXES.includes(axis)) return { error: `axis must be 1, 2 or 3, got ${JSON.stringify(params.axis)}` };
  values.axis = axis;
  return { values };
}

// ------------------------------------------------------------------------------------
// the explorer's views (thandle.explorer_model)

/** What the explorer shows that depends on the body alone (thandle.explorer_model.body_views). */
export function bodyViews(config, a, b, R) {
  const { reduced, moments, mass } = momentsFromRatios(config, a, b, R);
  const code = intermediateAxisCode(reduced, config.rtol);
  let equalPair = null;
  if (code === 0) {
    const order = argsort3(moments);
    const gaps = [moments[order[1]] - moments[order[0]], moments[order[2]] - moments[order[1]]];
    const low = gaps[1] < gaps[0] ? 1 : 0;
    equalPair = [order[low] + 1, order[low + 1] + 1].sort((x, y) => x - y);
  }
  const ordered = [...moments].sort((x, y) => x - y);
  const family = polhodeFamily(moments, 0.5, config.per_regime, config.curve_points);
  const seps = ordered[2] - ordered[0] > config.rtol * ordered[2] ? separatrices(moments, 0.5, config.curve_points) : [];
  const fixedPoints = moments.map((I, k) => {
    const point = [0, 0, 0];
    point[k] = Math.sqrt(I);
    return point;
  });
  return { a, b, R, mass, moments, intermediate: code || null, equalPair, family, separatrices: seps, fixedPoints };
}

/** The motion after spinning `body` about `axis` with tip `epsilon` (explorer_model.motion_views). */
export function motionViews(config, body, axis, epsilon, spin = config.spin) {
  const moments = body.moments;
  const toward = towardAxis(moments, axis);
  // perturbed_spin for the intermediate axis gives the same vector
  const omega0 = [0.0, 0.0, 0.0];
  omega0[axis - 1] = spin;
  omega0[toward - 1] = epsilon * spin;
  const status = axisStability(moments, axis, spin, config.rtol);
  const period = polhodePeriod(moments, omega0);
  let flipInterval = null;
  let predicted = null;
  let window;
  if (status.kind === "unstable") {
    flipInterval = 0.5 * period;
    predicted = flipIntervalEstimate(moments, spin, epsilon);
    window = config.window * flipInterval;
  } else if (Number.isFinite(period)) {
    window = config.window * period;
  } else {
    window = (20.0 * 2 * Math.PI) / Math.abs(spin);
  }
  window = Math.min(window, config.max_window / Math.abs(spin));
  const t = linspace(0.0, window, config.time_points);
  const omega = torqueFreeExact(moments, omega0, t);
  const J = omega.map((row) => row.map((w, k) => moments[k] * w));
  const norm = Math.sqrt(J[0][0] * omega[0][0] + J[0][1] * omega[0][1] + J[0][2] * omega[0][2]);
  const trajectory = J.map((row) => row.map((x) => x / norm));
  const flipTimes = [];
  if (flipInterval !== null) {
    const count = Math.trunc(window / flipInterval + 0.5);
    for (let i = 0; i < count; i++) {
      const time = (i + 0.5) * flipInterval;
      if (time <= window) flipTimes.push(time);
    }
  }
  return {
    axis, toward, epsilon, spin, kind: status.kind, omega0, period, flipInterval,
    predictedInterval: predicted, growthRate: status.rate, flipTimes, t, omega, trajectory,
  };
}

/** Every view's data from the slider values (explorer_model.explorer_views); params are checked. */
export function explorerViews(config, params) {
  const checked = checkParams(config, params);
  if (checked.error) return { error: checked.error };
  const { a, b, R, axis, epsilon } = checked.values;
  const body = bodyViews(config, a, b, R);
  return { body, motion: motionViews(config, body, axis, epsilon) };
}

// ------------------------------------------------------------------------------------
// text (thandle.explorer_model.summary_lines), with Python's "g" format

/** The digits and decimal exponent of x rounded to p significant digits, ties to even
 *  (Python's rounding); x finite and nonzero. */
function roundedDigits(x, p) {
  const ax = Math.abs(x);
  let text = ax.toExponential(p - 1); // ties away from zero ...
  const longer = ax.toExponential(Math.min(p + 40, 100));
  const [mantissa, exponent] = longer.split("e");
  const digits = mantissa.replace(".", "");
  if (/^50*$/.test(digits.slice(p))) {
    // ... an exact tie: Python rounds to the even neighbour
    const last = Number(digits[p - 1]);
    if (last % 2 === 0) {
      const truncated = `${digits[0]}.${digits.slice(1, p)}e${exponent}`;
      text = Number(truncated).toExponential(p - 1);
    }
  }
  const [m, e] = text.split("e");
  return { digits: m.replace(".", ""), exponent: Number(e) };
}

/** Python's format(x, f".{p}g"). */
export function formatG(x, p) {
  if (Number.isNaN(x)) return "nan";
  if (!Number.isFinite(x)) return x > 0 ? "inf" : "-inf";
  const sign = x < 0 || Object.is(x, -0) ? "-" : "";
  if (x === 0) return `${sign}0`;
  const { digits, exponent } = roundedDigits(x, p);
  if (exponent >= -4 && exponent < p) {
    let body;
    if (exponent >= 0) {
      const whole = digits.slice(0, exponent + 1).padEnd(exponent + 1, "0");
      const frac = digits.slice(exponent + 1);
      body = frac ? `${whole}.${frac}` : whole;
    } else {
      body = `0.${"0".repeat(-exponent - 1)}${digits}`;
    }
    if (body.includes(".")) body = body.replace(/0+$/, "").replace(/\.$/, "");
    return sign + body;
  }
  let mantissa = digits.length > 1 ? `${digits[0]}.${digits.slice(1)}` : digits;
  if (mantissa.includes(".")) mantissa = mantissa.replace(/0+$/, "").replace(/\.$/, "");
  const e = Math.abs(exponent).toString().padStart(2, "0");
  return `${sign}${mantissa}e${exponent < 0 ? "-" : "+"}${e}`;
}

function time(seconds) {
  return Number.isFinite(seconds) ? `${formatG(seconds, 4)} s` : "never (infinite)";
}

/** The explorer's text, line for line as thandle.explorer_model.summary_lines. */
export function summaryLines(config, views) {
  const { body, motion } = views;
  const [I1, I2, I3] = body.moments;
  const lines = [
    `Handle: ${config.material}, R1 = R2 = ${formatG(body.R, 3)} cm, H1 = ${formatG(body.a * body.R, 3)} cm, ` +
      `H2 = ${formatG(body.b * body.R, 3)} cm (a = ${formatG(body.a, 3)}, b = ${formatG(body.b, 3)}), ` +
      `mass ${formatG(1000 * body.mass, 4)} g`,
    `Moments: I1 = ${formatG(I1, 4)}, I2 = ${formatG(I2, 4)}, I3 = ${formatG(I3, 4)} kg m^2`,
  ];
  if (body.intermediate === null) {
    const [i, j] = body.equalPair;
    const third = 6 - i - j;
    lines.push(
      `No intermediate axis: I${i} = I${j}, so this handle is symmetric about x${third} as far as ` +
        `rotation goes. Every axis in the x${i}-x${j} plane is principal; the separatrices ` +
        "merge and nothing can flip.",
    );
  } else {
    lines.push(`Intermediate axis: x${body.intermediate}`);
    const order = argsort3(body.moments);
    const ordered = order.map((k) => body.moments[k]);
    const gaps = [(ordered[1] - ordered[0]) / ordered[1], (ordered[2] - ordered[1]) / ordered[2]];
    const close = gaps[1] < gaps[0] ? 1 : 0;
    if (gaps[close] < config.near) {
      const [i, j] = [order[close] + 1, order[close + 1] + 1].sort((x, y) => x - y);
      lines.push(
        `Near a boundary of the map: I${i} and I${j} differ by only ${formatG(100 * gaps[close], 2)} %, ` +
          "so any wobble grows slowly and flips are far apart.",
      );
    }
  }
  const head =
    `Spin about x${motion.axis} at ${formatG(motion.spin, 3)} rad/s, tipped by epsilon = ${formatG(motion.epsilon, 3)} ` +
    `towards x${motion.toward}: `;
  if (motion.kind === "unstable") {
    lines.push(`${head}unstable, the tip grows at ${formatG(motion.growthRate, 4)} 1/s.`);
    lines.push(
      `It flips: omega_${motion.axis} changes sign every ${formatG(motion.flipInterval, 4)} s (exact); ` +
        `predicted (2/lambda) ln(C/epsilon) = ${formatG(motion.predictedInterval, 4)} s.`,
    );
  } else if (motion.kind === "stable") {
    lines.push(
      `${head}stable, it wobbles at ${formatG(motion.growthRate, 4)} rad/s and never flips ` +
        `(omega repeats every ${time(motion.period)}).`,
    );
  } else {
    lines.push(
      `${head}degenerate: I${motion.axis} equals another moment, so the linear ` +
        "growth rate is zero and there is no flip " +
        `(omega repeats every ${time(motion.period)}).`,
    );
  }
  return lines;
}

// ------------------------------------------------------------------------------------
// the public API: window.thandleExplorer is makeApi(config) plus the page's instances

/** The moments and the starting omega of the explorer's spin (explorer_model.motion_views). */
export function explorerSpin(config, values) {
  const { a, b, R, axis, epsilon } = values;
  const { moments } = momentsFromRatios(config, a, b, R);
  const toward = towardAxis(moments, axis);
  const omega0 = [0.0, 0.0, 0.0];
  omega0[axis - 1] = config.spin;
  omega0[toward - 1] = epsilon * config.spin;
  return { moments, omega0 };
}

/** An array of finite times, or {error} naming the bad one. */
function checkTimes(times) {
  if (!Array.isArray(times) && !ArrayBuffer.isView(times)) {
    return { error: `times must be an array of numbers, got ${String(times)}` };
  }
  const values = Array.from(times, Number);
  const bad = values.findIndex((x) => !Number.isFinite(x));
  if (bad >= 0) return { error: `times must be finite numbers, got ${String(times[bad])} at index ${bad}` };
  return values;
}

/** views(params), omega(params, times) and attitude(params, times) as documented in the
 *  chapter; nothing throws: bad input gives {error: message}. */
export function makeApi(config) {
  function views(params) {
    try {
      const v = explorerViews(config, params);
      if (v.error) return { error: v.error };
      return {
        moments: [...v.body.moments],
        mass: v.body.mass,
        intermediate: v.body.intermediate ?? 0,
        kind: v.motion.kind,
        period: v.motion.period,
        flipInterval: v.motion.flipInterval,
        predictedInterval: v.motion.predictedInterval,
        growthRate: v.motion.growthRate,
        toward: v.motion.toward,
        omega0: [...v.motion.omega0],
        flipTimes: [...v.motion.flipTimes],
        summary: summaryLines(config, v),
      };
    } catch (error) {
      return { error: `could not compute the views: ${error && error.message}` };
    }
  }

  /** solution(moments, omega0, times) of the spin that params start, at the checked times;
   *  what names it in the error message. */
  function atTimes(params, times, what, solution) {
    try {
      const checked = checkParams(config, params);
      if (checked.error) return { error: checked.error };
      const values = checkTimes(times);
      if (values.error) return values;
      const { moments, omega0 } = explorerSpin(config, checked.values);
      return solution(moments, omega0, values);
    } catch (error) {
      return { error: `could not compute ${what}: ${error && error.message}` };
    }
  }

  return {
    views,
    omega: (params, times) => atTimes(params, times, "omega(t)", torqueFreeExact),
    attitude: (params, times) => atTimes(params, times, "the attitude", attitudeExact),
    summary: (params) => views(params).summary ?? null,
    config,
  };
}

// ------------------------------------------------------------------------------------
// the page: the DOM helper of thandle-explorer.mjs and thandle-flip3d.mjs

/** A new <tag> element with the attributes (`text` sets its text) and the children. */
export function element(tag, attributes = {}, children = []) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (name === "text") node.textContent = value;
    else node.setAttribute(name, value);
  }
  for (const child of children) node.append(child);
  return node;
}
