// The synthesis panel: certify an ARF position controller for the identified model (or a
// model given as JSON) by LMIs in a worker process; follow the bisection on delta on the
// stream's synthesis topic, show the predicted step response once it succeeded and publish
// the controller under a name that move-to skills use (controller: arf, arf: NAME).

import { syntheses } from "./api.js";
import { $, el, fmt } from "./dom.js";
import { CurvePlot } from "./plots.js";
import { errorText } from "./runpanel.js";

const FINAL = ["succeeded", "failed", "cancelled"];

export class SynthesisPanel {
  constructor(message) {
    this.message = message;
    this.current = null; // the synthesis followed (its dict, `result` once fetched)
    this.identification = null; // the identification a synthesis can start from
    this.step = new CurvePlot($("plot-step"), {
      title: "Predicted step response", unit: "m, m/s", xunit: "s",
      series: [
        { name: "position", label: "position", color: "#2e8b57" },
        { name: "command", label: "command", color: "#c27c0e" },
        { name: "target", label: "target", color: "#7f8c99", dash: [4, 3] },
      ],
    });
    this.step.idle = "no controller yet";
    $("synth-source").addEventListener("change", () => this.render());
    $("synth-start").addEventListener("click", () => this.start());
    $("synth-cancel").addEventListener("click", () => this.cancel());
    $("synth-apply").addEventListener("click", () => this.apply());
    $("synth-apply-name").addEventListener("input", () => this.render());
    this.render();
  }

  // The identification panel's latest state: its id becomes the source "identification".
  setIdentification(ident) {
    const changed = !this.identification || this.identification.id !== ident.id || this.identification.state !== ident.state;
    this.identification = ident;
    if (changed) this.render();
  }

  body() {
    const numbers = (id) => $(id).value.split(/[\s,]+/).filter(Boolean).map(Number);
    const body = {
      u_max: Number($("synth-u-max").value),
      x0_box: numbers("synth-x0-box"),
      rho: Number($("synth-rho").value),
      theta_max: Number($("synth-theta-max").value),
    };
    if ($("synth-source").value === "model") {
      try {
        body.model = JSON.parse($("synth-model").value);
      } catch (err) {
        throw new Error(`the model is not JSON: ${err.message}`);
      }
    } else if (this.identification) body.identification = this.identification.id;
    else throw new Error("start an identification first, or give a model");
    return body;
  }

  async start() {
    try {
      const started = await syntheses.start(this.body());
      this.current = started;
      this.step.clear();
      this.render();
      this.message(`Synthesis ${started.id} queued`, "ok");
    } catch (err) {
      this.message(`Synthesis not started: ${errorText(err)}`, "error");
    }
  }

  async cancel() {
    if (!this.current) return;
    try {
      this.update(await syntheses.cancel(this.current.id));
    } catch (err) {
      this.message(errorText(err), "error");
    }
  }

  async apply() {
    const name = $("synth-apply-name").value.trim();
    try {
      this.update(await syntheses.apply(this.current.id, name));
      this.message(`Controller published as “${name}”`, "ok");
    } catch (err) {
      this.message(`Not applied: ${errorText(err)}`, "error");
    }
  }

  // A frame of the stream's synthesis topic: the synthesis dict without `result`.
  onFrame(frame) {
    const data = frame.data || {};
    if (this.current && data.id === this.current.id) this.update(data);
  }

  update(data) {
    const previous = this.current;
    this.current = { ...data, result: data.result || (previous && previous.id === data.id ? previous.result : undefined) };
    if (data.state === "succeeded" && !this.current.result && !this.fetching) {
      this.fetching = true;
      syntheses.get(data.id)
        .then((full) => this.update(full))
        .catch((err) => this.message(errorText(err), "error"))
        .finally(() => (this.fetching = false));
    }
    const step = this.current.result && this.current.result.step_response;
    if (step && (!previous || !previous.result)) {
      this.step.set(step.t, { position: step.position, command: step.command, target: step.t.map(() => step.target) });
    }
    this.render();
  }

  render() {
    const s = this.current;
    const fromModel = $("synth-source").value === "model";
    $("synth-model-row").hidden = !fromModel;
    const ident = this.identification;
    $("synth-source-ident").textContent = ident ? `identification ${ident.id} (${ident.state})` : "identification (none yet)";
    const running = Boolean(s && !FINAL.includes(s.state));
    $("synth-start").disabled = running || (!fromModel && !ident);
    $("synth-cancel").disabled = !running;
    const progress = $("synth-progress");
    if (running) progress.removeAttribute("value");
    else progress.value = s ? 1 : 0;
    const state = $("synth-state");
    state.dataset.state = s ? s.state : "none";
    state.textContent = s ? `${s.state}${s.delta != null ? ` · δ = ${fmt(s.delta, 4)}` : ""}${s.error ? ` · ${s.error}` : ""}` : "no synthesis yet";
    $("synth-steps").replaceChildren(...(s ? s.steps : []).map((step) => el("li", { class: step.feasible ? "feasible" : "infeasible", title: `${step.solver} ${step.status}, ${fmt(step.solve_time, 2)} s` },
      `${step.step}: δ ${fmt(step.delta, 4)} ${step.feasible ? "✓" : "✗"}`)));
    const result = s && s.result;
    const step = result && result.step_response;
    $("synth-result").textContent = result
      ? `· settles in ${step.settle_s != null ? `${fmt(step.settle_s, 3)} s` : "–"} · overshoot ${step.overshoot != null ? `${fmt(step.overshoot * 100, 1)} %` : "–"} · ${result.acceptance.passed ? "acceptance passed" : "acceptance FAILED"}`
      : "";
    const name = $("synth-apply-name").value.trim();
    $("synth-apply").disabled = !(s && s.state === "succeeded" && /^[a-z][a-z0-9_]{0,63}$/.test(name));
    const applied = s && s.applied_as && s.applied_as.length ? s.applied_as.at(-1) : null;
    $("synth-usage").hidden = !applied;
    if (applied) $("synth-usage-name").textContent = applied;
  }
}
