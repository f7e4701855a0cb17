// Identification (IEKF: model error, covariance norm, poles) and controller synthesis (start,
// progress, delta, predicted step response, apply), fed by the stream's identification and
// synthesis topics. Where the server has no such endpoints the panels say so.

import { analysis, ApiError } from "./api.js";
import { $, fmt } from "./dom.js";
import { CurvePlot, PolePlot, TimePlot } from "./plots.js";

export class AnalysisPanels {
  constructor(features, message) {
    this.message = message;
    this.modelError = new TimePlot($("plot-model-error"), {
      title: "Model error", unit: "", window: 60,
      series: [{ name: "error", label: "error", color: "#c0392b" }, { name: "p", label: "‖P‖", color: "#1f6fb2" }],
    });
    this.poles = new PolePlot($("plot-poles"), { title: "Poles (z-plane)" });
    this.step = new CurvePlot($("plot-step"), {
      title: "Predicted step response", unit: "", xunit: "s",
      series: [{ name: "y", label: "closed loop", color: "#2e8b57" }, { name: "r", label: "reference", color: "#7f8c99", dash: [4, 3] }],
    });
    this.current = null;
    this.available("identification", features.identifications);
    this.available("synthesis", features.syntheses);
    $("ident-start").addEventListener("click", () => this.call(() => analysis.startIdentification({}), "identification"));
    $("synth-start").addEventListener("click", () => this.call(() => analysis.startSynthesis({}), "synthesis"));
    $("synth-apply").addEventListener("click", () => this.current && this.call(() => analysis.applySynthesis(this.current.id), "synthesis"));
  }

  available(which, yes) {
    const note = $(`${which}-note`);
    note.hidden = yes;
    note.textContent = `${which === "identification" ? "Identification" : "Synthesis"} is not available on this server (no /api/v1/${which === "identification" ? "identifications" : "syntheses"} endpoint); the panel shows the stream's ${which} topic when it carries data.`;
    $(which === "identification" ? "ident-start" : "synth-start").disabled = !yes;
  }

  async call(fn, which) {
    try {
      await fn();
    } catch (err) {
      if (err instanceof ApiError && err.status === 404) this.available(which, false);
      else this.message(String(err.message || err), "error");
    }
  }

  // A frame of the identification topic: {type: "identification", t, data: {model_error,
  // p_norm, poles: [[re, im], ...], converged}} (the names the panel looks for).
  identification(frame) {
    const id = frame.data || {};
    const error = id.model_error ?? id.error ?? null;
    const p = id.p_norm ?? id.covariance_norm ?? id.trace ?? null;
    this.modelError.push(frame.t, { error, p });
    const poles = id.poles ? (Array.isArray(id.poles[0]) ? id.poles : (id.poles.re || []).map((re, i) => [re, id.poles.im[i]])) : [];
    if (poles.length) this.poles.set(poles);
    $("ident-readout").textContent = `model error ${fmt(error, 4)}  ‖P‖ ${fmt(p, 4)}${id.converged ? "  converged" : ""}`;
  }

  // A frame of the synthesis topic: {type: "synthesis", data: {id, status, progress (0..1),
  // delta, step_response: {t: [...], y: [...], reference}}}.
  synthesis(frame) {
    const s = frame.data || {};
    this.current = s;
    const progress = s.progress ?? 0;
    $("synth-progress").value = progress;
    $("synth-readout").textContent = `${s.status || ""}  δ = ${fmt(s.delta, 4)}  ${Math.round(progress * 100)} %`;
    $("synth-apply").disabled = !(s.status === "succeeded" || s.status === "done");
    const step = s.step_response;
    if (step && step.t) this.step.set(step.t, { y: step.y, r: step.t.map(() => step.reference ?? 1) });
  }
}
