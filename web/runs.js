// The runs page: the history with outcome and quality, and one run in detail (its events,
// its PPC safeguard activations plotted, the recording's curves and downloads).

import { runs } from "./api.js";
import { $, el, fmt } from "./dom.js";
import { TimePlot } from "./plots.js";

export class RunsPage {
  constructor(message) {
    this.message = message;
    this.safeguards = new TimePlot($("plot-run-safeguards"), {
      title: "PPC safeguards: error, bound", unit: "N", window: 0,
      series: [{ name: "bound", label: "bound", color: "#7fa8d1" }, { name: "error", label: "error", color: "#c0392b" }],
    });
    this.recording = new TimePlot($("plot-run-recording"), {
      title: "Recorded force", unit: "N", window: 0,
      series: [{ name: "a", label: "", color: "#1f6fb2" }, { name: "b", label: "", color: "#c0392b" }, { name: "c", label: "", color: "#2e8b57" }],
    });
    this.safeguards.idle = "no safeguard acted in this run";
    this.recording.idle = "select a run";
    $("runs-refresh").addEventListener("click", () => this.load());
  }

  async load() {
    try {
      const list = await runs.list();
      const rows = list.map((r) => el("tr", { "data-run": r.id, tabIndex: 0, onclick: () => this.show(r.id), onkeydown: (e) => e.key === "Enter" && this.show(r.id) },
        el("td", {}, new Date(r.created_at * 1000).toLocaleTimeString()),
        el("td", {}, r.program_name || r.program.name || r.program.kind || ""),
        el("td", {}, r.robot),
        el("td", {}, el("span", { class: "status", "data-status": r.status }, r.status)),
        el("td", { class: "num" }, r.duration != null ? `${r.duration.toFixed(2)} s` : "–"),
        el("td", { class: "reason" }, r.reason || "")));
      $("runs-table").replaceChildren(...(rows.length ? rows : [el("tr", {}, el("td", { colSpan: 6, class: "muted" }, "No runs yet."))]));
    } catch (err) {
      this.message(String(err.message || err), "error");
    }
  }

  async show(id) {
    for (const tr of $("runs-table").children) tr.classList.toggle("selected", tr.dataset.run === id);
    const run = await runs.get(id);
    const detail = $("run-detail");
    const quality = await runs.quality(id).catch(() => null);
    const facts = [
      ["status", run.status], ["reason", run.reason || "–"], ["robot", run.robot],
      ["duration", run.duration != null ? `${run.duration.toFixed(3)} s` : "–"],
      ["position error at the end", run.position_error != null ? `${(run.position_error * 1000).toFixed(2)} mm` : "–"],
      ["events", String(run.events.length)], ["PPC safeguard activations", String(run.force_events.length)],
    ];
    if (quality) {
      facts.push(["quality", quality.outcome], ["cycle time", quality.cycle_time != null ? `${fmt(quality.cycle_time, 3)} s` : "–"]);
      facts.push(["band compliance", quality.band_compliance != null ? `${fmt(quality.band_compliance * 100, 1)} %` : "no force band"]);
      facts.push(["peak contact force", quality.peak_force ? `${fmt(quality.peak_force.magnitude, 2)} N` : "–"]);
    }
    const links = ["csv", "mcap"].map((ext) => el("button", { type: "button", class: "small", "data-download": ext, onclick: () => this.download(id, ext) }, `Download recording (${ext.toUpperCase()})`));
    const parts = [
      el("h3", {}, `${run.program.name || "run"} · ${run.id}`),
      el("dl", { class: "facts" }, ...facts.flatMap(([k, v]) => [el("dt", {}, k), el("dd", {}, v)])),
      quality ? null : el("p", { class: "muted" }, "No quality record for this run."),
      el("div", { class: "downloads" }, ...links),
      el("h4", {}, "Events"),
      el("ol", { class: "event-log compact" }, ...run.events.map((e) => el("li", {}, el("span", { class: "ev-t" }, `${fmt(e.t, 2)} s`), el("span", { class: "ev-text" }, `${e.path.replace(/^program\./, "")}: ${e.event}`)))),
    ];
    detail.replaceChildren(...parts.filter(Boolean));
    const f = run.force_events;
    this.safeguards.set(f.map((e) => e.t), { error: f.map((e) => e.error), bound: f.map((e) => e.bound) });
    await this.plotRecording(id);
  }

  async download(id, ext) {
    try {
      const blob = await runs.recordingFile(id, ext);
      const link = el("a", { href: URL.createObjectURL(blob), download: `${id}.${ext}` });
      document.body.append(link);
      link.click();
      link.remove();
    } catch (err) {
      this.message(`No recording: ${err.message}`, "error");
    }
  }

  async plotRecording(id) {
    try {
      const text = await runs.recording(id);
      const [head, ...lines] = text.trim().split(/\r?\n/);
      const names = head.split(",");
      const cols = names.map((_, i) => lines.map((l) => Number(l.split(",")[i])));
      const ti = Math.max(0, names.indexOf("t"));
      const wanted = ["wrench_fz", "contact_fz", "wrench_fx", "wrench_fy"].map((n) => names.indexOf(n)).filter((i) => i >= 0 && i !== ti);
      const picks = (wanted.length ? wanted : names.map((_, i) => i).filter((i) => i !== ti)).slice(0, 3);
      this.recording.series.forEach((s, k) => (s.label = picks[k] !== undefined ? names[picks[k]] : ""));
      this.recording.set(cols[ti], Object.fromEntries(this.recording.series.map((s, k) => [s.name, picks[k] !== undefined ? cols[picks[k]] : []])));
    } catch (err) {
      this.recording.idle = `no recording: ${err.message}`;
      this.recording.clear();
    }
  }
}
