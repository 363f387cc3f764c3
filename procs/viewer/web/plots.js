// Live plots like the paper's Figs. 5-6, on 2D canvases: the feature error
// per axis (thin) and its norm (thick) against time, the gripper twist.
const AXIS_COLOURS = ["#e8554e", "#4ec46a", "#4e8fe8"];
const WINDOW = 30;  // s shown

export class Plots {
  constructor(errorCanvas, linCanvas, angCanvas) {
    this.canvases = [errorCanvas, linCanvas, angCanvas];
    this.samples = [];  // {t, error: [...], norm, V}
  }

  clear() { this.samples = []; }

  add(status) {
    if (!status.error || !status.V_G_C || status.V_G_C.length !== 6) return;
    const last = this.samples[this.samples.length - 1];
    if (last && status.t < last.t) this.samples = [];  // time went back: a new session or a seek
    if (last && status.t === last.t) return;
    this.samples.push({ t: status.t, error: status.error, norm: status.error_norm, V: status.V_G_C });
    const t0 = status.t - WINDOW;
    while (this.samples.length && this.samples[0].t < t0) this.samples.shift();
  }

  draw() {
    const s = this.samples;
    const F = s.length ? s[s.length - 1].error.length / 3 : 0;
    const err = [];
    for (let f = 0; f < F; ++f) {
      for (let k = 0; k < 3; ++k) err.push({ colour: AXIS_COLOURS[k], width: 1, y: (p) => 1e3 * (p.error[3 * f + k] ?? 0) });
      err.push({ colour: "#f0f0f0", width: 2.5, y: (p) => 1e3 * Math.hypot(p.error[3 * f], p.error[3 * f + 1], p.error[3 * f + 2]) });
    }
    plot(this.canvases[0], s, err);
    plot(this.canvases[1], s, [0, 1, 2].map((k) => ({ colour: AXIS_COLOURS[k], width: 1.5, y: (p) => 1e3 * p.V[k] })));
    plot(this.canvases[2], s, [3, 4, 5].map((k) => ({ colour: AXIS_COLOURS[k - 3], width: 1.5, y: (p) => 1e3 * p.V[k] })));
  }
}

function plot(canvas, samples, series) {
  const g = canvas.getContext("2d"), W = canvas.width, H = canvas.height, L = 70, B = 30;
  g.fillStyle = "#15171b"; g.fillRect(0, 0, W, H);
  if (samples.length < 2 || series.length === 0) return;
  const t1 = samples[samples.length - 1].t, t0 = Math.max(samples[0].t, t1 - WINDOW);
  let lo = Infinity, hi = -Infinity;
  for (const p of samples) for (const sr of series) { const v = sr.y(p); lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (hi - lo < 1e-9) { hi += 1; lo -= 1; }
  const pad = 0.08 * (hi - lo); lo -= pad; hi += pad;
  const X = (t) => L + (W - L - 10) * (t - t0) / Math.max(t1 - t0, 1e-6), Y = (v) => (H - B) * (hi - v) / (hi - lo);
  g.strokeStyle = "#444"; g.fillStyle = "#aaa"; g.font = "20px sans-serif"; g.lineWidth = 1;
  for (let i = 0; i <= 4; ++i) {
    const v = lo + (hi - lo) * i / 4;
    g.beginPath(); g.moveTo(L, Y(v)); g.lineTo(W, Y(v)); g.stroke();
    g.fillText(v.toPrecision(3), 2, Y(v) + 6);
  }
  g.fillText(`t (s): ${(t0 % 1000).toFixed(1)} .. ${(t1 % 1000).toFixed(1)}`, L, H - 6);
  for (const sr of series) {
    g.strokeStyle = sr.colour; g.lineWidth = sr.width; g.beginPath();
    samples.forEach((p, i) => { const x = X(p.t), y = Y(sr.y(p)); if (i) g.lineTo(x, y); else g.moveTo(x, y); });
    g.stroke();
  }
}
