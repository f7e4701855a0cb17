// The identification panel: start an IEKF identification of the tool's velocity response on
// one axis while a watched skill runs, follow it on the stream's identification topic (model
// error over time, covariance norm ‖P‖_F, the model's poles and their trajectory), stop it.

import { identifications } from "./api.js";
import { $, el, fmt } from "./dom.js";
import { PolePlot, TimePlot } from "./plots.js";
import { errorText } from "./runpanel.js";

const TRAIL = 200; // pole sets kept for the trajectory

export class IdentificationPanel {
  constructor(message, onChange) {
    this.message = message;
    this.onChange = onChange; // called with the identification dict on every update
    this.current = null; // the identification followed: {id, state, ...}
    this.following = null; // the id being fetched
    this.lastT = null;
    this.trail = [];
    this.error = new TimePlot($("plot-model-error"), {
      title: "Model error (simulation)", unit: "m/s", window: 0,
      series: [{ name: "signal", label: "error", color: "#c0392b" }],
    });
    this.norm = new TimePlot($("plot-p-norm"), {
      title: "Parameter covariance ‖P‖_F", unit: "", window: 0,
      series: [{ name: "frobenius", label: "‖P‖_F", color: "#1f6fb2" }],
    });
    this.poles = new PolePlot($("plot-poles"), { title: "Model poles (s-plane)", xunit: "1/s", plane: "s" });
    this.error.idle = this.norm.idle = "start an identification, then run the watched skill";
    $("ident-start").addEventListener("click", () => this.start());
    $("ident-stop").addEventListener("click", () => this.stop());
    this.render();
  }

  // A running identification (started elsewhere, or before a reload) is picked up with its
  // readings so far.
  async load() {
    try {
      const list = await identifications.list();
      const running = list.find((i) => i.state === "running");
      if (running) await this.follow(running.id);
    } catch (err) {
      this.message(`Identifications: ${errorText(err)}`, "error");
    }
  }

  async follow(id) {
    if (this.following === id) return;
    this.following = id;
    const full = await identifications.get(id, true).finally(() => (this.following = null));
    this.current = full;
    this.lastT = null;
    this.trail = [];
    this.error.clear();
    this.norm.clear();
    for (const h of full.history || []) this.reading(h.t, h.signal, h.frobenius, h.poles);
    this.update(full);
  }

  async start() {
    const body = {
      model: $("ident-model").value.trim(),
      axis: $("ident-axis").value,
      watch: $("ident-watch").value.trim() || "*",
    };
    try {
      const started = await identifications.start(body);
      await this.follow(started.id);
      this.message(`Identification ${started.id} started: run a program with “${body.watch}”`, "ok");
    } catch (err) {
      this.message(`Identification not started: ${errorText(err)}`, "error");
    }
  }

  async stop() {
    if (!this.current) return;
    try {
      this.update(await identifications.stop(this.current.id));
    } catch (err) {
      this.message(errorText(err), "error");
    }
  }

  reading(t, signal, frobenius, poles) {
    if (t === null || t === undefined || t === this.lastT) return;
    this.lastT = t;
    if (signal !== null && signal !== undefined) this.error.push(t, { signal });
    this.norm.push(t, { frobenius });
    if (poles && poles.length) {
      this.trail.push(poles);
      if (this.trail.length > TRAIL) this.trail.shift();
    }
  }

  // A frame of the stream's identification topic: the identification dict without history.
  onFrame(frame) {
    const data = frame.data || {};
    if (!this.current || (data.id !== this.current.id && this.current.state !== "running")) {
      this.follow(data.id).catch((err) => this.message(errorText(err), "error"));
      return;
    }
    if (data.id !== this.current.id) return;
    const poles = data.model ? data.model.poles : [];
    this.reading(data.t, data.signal, data.frobenius, poles);
    this.update(data);
  }

  update(data) {
    this.current = data;
    const poles = data.model ? data.model.poles : [];
    this.poles.set(poles, this.trail.slice(0, -1));
    this.render();
    this.onChange(data);
  }

  render() {
    const d = this.current;
    const running = Boolean(d && d.state === "running");
    $("ident-stop").disabled = !running;
    $("ident-start").disabled = running;
    const panel = $("ident-facts");
    panel.dataset.state = d ? d.state : "none";
    if (!d) {
      panel.textContent = "No identification yet.";
      return;
    }
    const facts = [
      ["id", `${d.id} (${d.state})`], ["model", `${d.model_name} · axis ${d.axis}`],
      ["samples", `${d.samples}${d.informative === false ? " (not informative yet)" : ""}`],
      ["model error", d.signal == null ? "– (no simulation yet)" : `${fmt(d.signal, 5)} m/s`],
      ["best error", d.best_error == null ? "–" : `${fmt(d.best_error, 5)} m/s`],
      ["‖P‖_F", fmt(d.frobenius, 4)],
      ["DC gain", d.model ? fmt(d.model.dc_gain, 3) : "–"],
    ];
    if (d.resets || d.recoveries) facts.push(["resets / recoveries", `${d.resets} / ${d.recoveries}`]);
    panel.replaceChildren(...facts.flatMap(([k, v]) => [el("dt", {}, k), el("dd", {}, v)]));
  }
}
