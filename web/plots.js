// Canvas plots: a scrolling time plot with several series and an optional band, a line plot
// of whole curves, and the complex plane for poles. Each canvas reports the number of points
// it holds in `data-points` (tests and tools read it).

const DPR = () => window.devicePixelRatio || 1;
const FONT = "11px system-ui, sans-serif";
const AXIS = "#6b7785";
const GRID = "#e3e8ee";

function niceTicks(lo, hi, count = 5) {
  const span = hi - lo || 1;
  const step0 = span / count;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= step0) || mag * 10;
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-12; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

const label = (v) => (Math.abs(v) >= 1000 || (Math.abs(v) < 0.01 && v !== 0) ? v.toExponential(1) : String(Number(v.toPrecision(3))));

class Canvas {
  constructor(canvas, { title = "", unit = "", xunit = "s" } = {}) {
    this.canvas = canvas;
    this.title = title;
    this.unit = unit;
    this.xunit = xunit;
    this.pending = false;
    new ResizeObserver(() => this.request()).observe(canvas);
  }

  request() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.draw();
    });
  }

  frame() {
    const c = this.canvas;
    const w = c.clientWidth;
    const h = c.clientHeight;
    if (c.width !== Math.round(w * DPR()) || c.height !== Math.round(h * DPR())) {
      c.width = Math.round(w * DPR());
      c.height = Math.round(h * DPR());
    }
    const g = c.getContext("2d");
    g.setTransform(DPR(), 0, 0, DPR(), 0, 0);
    g.clearRect(0, 0, w, h);
    g.font = FONT;
    return { g, w, h, box: { left: 48, right: w - 10, top: 20, bottom: h - 20 } };
  }

  axes(g, box, [x0, x1], [y0, y1], w) {
    const sx = (x) => box.left + ((x - x0) / (x1 - x0 || 1)) * (box.right - box.left);
    const sy = (y) => box.bottom - ((y - y0) / (y1 - y0 || 1)) * (box.bottom - box.top);
    g.strokeStyle = GRID;
    g.fillStyle = AXIS;
    g.lineWidth = 1;
    g.textAlign = "right";
    g.textBaseline = "middle";
    for (const t of niceTicks(y0, y1, 4)) {
      g.beginPath();
      g.moveTo(box.left, sy(t));
      g.lineTo(box.right, sy(t));
      g.stroke();
      g.fillText(label(t), box.left - 4, sy(t));
    }
    g.textAlign = "center";
    g.textBaseline = "top";
    for (const t of niceTicks(x0, x1, 5)) g.fillText(label(t), sx(t), box.bottom + 4);
    g.strokeStyle = AXIS;
    g.strokeRect(box.left, box.top, box.right - box.left, box.bottom - box.top);
    g.textAlign = "left";
    g.textBaseline = "alphabetic";
    g.fillStyle = "#243040";
    g.font = "600 11px system-ui, sans-serif";
    g.fillText(`${this.title}${this.unit ? ` [${this.unit}]` : ""}`, box.left, 13);
    g.font = FONT;
    g.fillStyle = AXIS;
    g.textAlign = "right";
    g.textBaseline = "top";
    g.fillText(this.xunit, box.left - 10, box.bottom + 4);
    return { sx, sy };
  }

  // Swatches and labels right-aligned in the title row, above the plot area.
  legend(g, box, series) {
    const shown = series.filter((s) => s.label);
    g.font = FONT;
    g.textAlign = "left";
    g.textBaseline = "middle";
    let x = box.right - shown.reduce((sum, s) => sum + g.measureText(s.label).width + 22, 0) + 7;
    for (const s of shown) {
      g.fillStyle = s.color;
      g.fillRect(x, 8, 12, 3);
      g.fillStyle = "#243040";
      g.fillText(s.label, x + 15, 10);
      x += g.measureText(s.label).width + 22;
    }
  }
}

function extent(arrays, pad = 0.08) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const a of arrays) for (const v of a) if (v !== null && Number.isFinite(v)) ((lo = Math.min(lo, v)), (hi = Math.max(hi, v)));
  if (!Number.isFinite(lo)) return [-1, 1];
  if (hi - lo < 1e-9) return [lo - 1, hi + 1];
  const d = (hi - lo) * pad;
  return [lo - d, hi + d];
}

function line(g, xs, ys, sx, sy, color, dash = []) {
  g.strokeStyle = color;
  g.lineWidth = 1.5;
  g.setLineDash(dash);
  g.beginPath();
  let pen = false;
  for (let i = 0; i < xs.length; i++) {
    if (ys[i] === null || !Number.isFinite(ys[i])) {
      pen = false;
      continue;
    }
    if (pen) g.lineTo(sx(xs[i]), sy(ys[i]));
    else g.moveTo(sx(xs[i]), sy(ys[i]));
    pen = true;
  }
  g.stroke();
  g.setLineDash([]);
}

// A scrolling plot of series over time: push(t, {name: value}) per sample.
// options.band = [lowerName, upperName] fills between those two series.
export class TimePlot extends Canvas {
  constructor(canvas, { series, band = null, window = 10, max = 4000, ...rest }) {
    super(canvas, rest);
    this.series = series; // [{name, label, color, dash}]
    this.band = band;
    this.window = window; // [s] shown
    this.max = max;
    this.clear();
  }

  clear() {
    this.t = [];
    this.values = Object.fromEntries(this.series.map((s) => [s.name, []]));
    this.canvas.dataset.points = "0";
    this.request();
  }

  push(t, values) {
    this.t.push(t);
    for (const s of this.series) this.values[s.name].push(values[s.name] ?? null);
    if (this.t.length > this.max) {
      this.t.shift();
      for (const s of this.series) this.values[s.name].shift();
    }
    this.canvas.dataset.points = String(this.t.length);
    this.request();
  }

  // Replace all data at once (a recorded run): t array and {name: array}.
  set(t, values) {
    this.t = [...t];
    this.values = Object.fromEntries(this.series.map((s) => [s.name, values[s.name] ? [...values[s.name]] : t.map(() => null)]));
    this.canvas.dataset.points = String(this.t.length);
    this.request();
  }

  draw() {
    const { g, w, box } = this.frame();
    const t1 = this.t.length ? this.t.at(-1) : this.window;
    const t0 = this.window ? t1 - this.window : (this.t[0] ?? 0);
    const first = this.t.findIndex((t) => t >= t0);
    const from = first < 0 ? this.t.length : first;
    const xs = this.t.slice(from);
    const cols = Object.fromEntries(this.series.map((s) => [s.name, this.values[s.name].slice(from)]));
    const range = extent(Object.values(cols));
    const { sx, sy } = this.axes(g, box, [t0, Math.max(t1, t0 + 1e-3)], range, w);
    g.save();
    g.beginPath();
    g.rect(box.left, box.top, box.right - box.left, box.bottom - box.top);
    g.clip();
    if (this.band) {
      const [lo, hi] = this.band.map((n) => cols[n]);
      g.fillStyle = "rgba(46, 125, 196, 0.13)";
      g.beginPath();
      let started = false;
      for (let i = 0; i < xs.length; i++) if (hi[i] !== null) (started ? g.lineTo(sx(xs[i]), sy(hi[i])) : g.moveTo(sx(xs[i]), sy(hi[i])), (started = true));
      for (let i = xs.length - 1; i >= 0; i--) if (lo[i] !== null) g.lineTo(sx(xs[i]), sy(lo[i]));
      if (started) g.fill();
    }
    for (const s of this.series) line(g, xs, cols[s.name], sx, sy, s.color, s.dash || []);
    g.restore();
    this.legend(g, box, this.series);
    if (!xs.length) {
      g.fillStyle = AXIS;
      g.textAlign = "center";
      g.fillText(this.idle || "waiting for data", (box.left + box.right) / 2, (box.top + box.bottom) / 2);
    }
  }
}

// Whole curves at once (a predicted step response): set(x, {name: array}).
export class CurvePlot extends TimePlot {
  constructor(canvas, options) {
    super(canvas, { ...options, window: 0 });
  }
}

// Points in the complex plane: the current poles as crosses, earlier ones (a trajectory) as
// fading dots. plane "z" draws the unit circle (discrete time), plane "s" the imaginary axis
// with the view fitted to the poles (continuous time, 1/s).
export class PolePlot extends Canvas {
  constructor(canvas, { plane = "z", ...options } = {}) {
    super(canvas, { xunit: "Re", ...options });
    this.plane = plane;
    this.poles = [];
    this.trail = [];
    this.canvas.dataset.points = "0";
  }

  // poles: [[re, im], ...]; trail: earlier pole sets, oldest first.
  set(poles, trail = []) {
    this.poles = poles;
    this.trail = trail;
    this.canvas.dataset.points = String(poles.length);
    this.canvas.dataset.trail = String(trail.length);
    this.request();
  }

  range() {
    const all = [...this.poles, ...this.trail.flat()];
    if (this.plane === "z") return Math.max(1.1, ...all.map(([re, im]) => Math.hypot(re, im) * 1.1));
    return Math.max(1, ...all.map(([re, im]) => Math.max(Math.abs(re), Math.abs(im)) * 1.15));
  }

  draw() {
    const { g, w, box } = this.frame();
    const size = Math.min(box.right - box.left, box.bottom - box.top);
    if (size <= 0) return;
    const cx = (box.left + box.right) / 2;
    box.left = cx - size / 2;
    box.right = cx + size / 2;
    box.bottom = box.top + size;
    const r = this.range();
    const x0 = -r;
    const x1 = this.plane === "s" ? r * 0.15 : r;
    const half = (x1 - x0) / 2;
    const { sx, sy } = this.axes(g, box, [x0, x1], [-half, half], w);
    g.strokeStyle = "#9aa7b4";
    g.setLineDash([4, 3]);
    g.beginPath();
    if (this.plane === "z") g.ellipse(sx(0), sy(0), sx(1) - sx(0), sy(0) - sy(1), 0, 0, 2 * Math.PI);
    else (g.moveTo(sx(0), box.top), g.lineTo(sx(0), box.bottom));
    g.stroke();
    g.setLineDash([]);
    g.save();
    g.beginPath();
    g.rect(box.left, box.top, box.right - box.left, box.bottom - box.top);
    g.clip();
    this.trail.forEach((set, i) => {
      g.fillStyle = `rgba(31, 111, 178, ${0.08 + (0.5 * (i + 1)) / this.trail.length})`;
      for (const [re, im] of set) g.fillRect(sx(re) - 1.5, sy(im) - 1.5, 3, 3);
    });
    g.strokeStyle = "#c0392b";
    g.lineWidth = 2;
    for (const [re, im] of this.poles) {
      const x = sx(re);
      const y = sy(im);
      g.beginPath();
      g.moveTo(x - 4, y - 4);
      g.lineTo(x + 4, y + 4);
      g.moveTo(x + 4, y - 4);
      g.lineTo(x - 4, y + 4);
      g.stroke();
    }
    g.restore();
  }
}
