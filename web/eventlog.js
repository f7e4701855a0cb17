// The event log of a run: program events (a skill completed, a monitor fired, a state
// changed), PPC safeguard activations with their values, faults and the run's end.

import { RUN_FINAL } from "./api.js";
import { el, fmt } from "./dom.js";

const MAX_ROWS = 500;

export class EventLog {
  constructor(container, describe) {
    this.container = container;
    this.describe = describe; // planner path -> readable node name
    this.list = el("ol", { class: "event-log", "aria-live": "polite" });
    this.filter = el("select", { "aria-label": "filter events" },
      el("option", { value: "" }, "all events"),
      el("option", { value: "program" }, "program events"),
      el("option", { value: "ppc" }, "PPC safeguards"),
      el("option", { value: "fault" }, "faults"));
    this.filter.addEventListener("change", () => this.applyFilter());
    container.replaceChildren(el("div", { class: "log-head" }, el("h3", {}, "Event log"), this.filter), this.list);
    this.clear();
  }

  clear() {
    this.seen = new Set();
    this.list.replaceChildren();
    this.count = 0;
    this.container.dataset.events = "0";
  }

  add(key, t, kind, text) {
    if (this.seen.has(key)) return;
    this.seen.add(key);
    const item = el("li", { class: `ev ev-${kind}`, "data-kind": kind }, el("span", { class: "ev-t" }, t === null ? "" : `${fmt(t, 2)} s`), el("span", { class: "ev-kind" }, kind), el("span", { class: "ev-text" }, text));
    item.hidden = Boolean(this.filter.value) && this.filter.value !== kind && !(this.filter.value === "program" && kind === "run");
    this.list.append(item);
    while (this.list.childElementCount > MAX_ROWS) this.list.firstElementChild.remove();
    this.count += 1;
    this.container.dataset.events = String(this.count);
    item.scrollIntoView({ block: "nearest" });
  }

  applyFilter() {
    for (const item of this.list.children) {
      const kind = item.dataset.kind;
      item.hidden = Boolean(this.filter.value) && this.filter.value !== kind && !(this.filter.value === "program" && kind === "run");
    }
  }

  // Keys by content, so an event seen both on the stream and in the run record shows once.
  programEvent(e) {
    const what = e.event === "done" ? "completed" : `fired “${e.event}”`;
    this.add(`e:${e.t}:${e.path}:${e.event}`, e.t, "program", `${this.describe(e.path)} ${what}`);
  }

  forceEvent(f) {
    this.add(`f:${f.t}:${f.path}:${f.safeguard}`, f.t, "ppc", `${f.safeguard.replaceAll("_", " ")} at ${this.describe(f.path)}: error ${fmt(f.error, 2)} N, bound ${fmt(f.bound, 2)} N, a = ${fmt(f.a, 4)}`);
  }

  // What a run record holds: events [{t, path, event}], force_events [{t, path, safeguard,
  // error, bound, a}], the status and reason at the end.
  fromRecord(run) {
    (run.events || []).forEach((e) => this.programEvent(e));
    (run.force_events || []).forEach((f) => this.forceEvent(f));
    if (RUN_FINAL.includes(run.status)) {
      const kind = run.status === "failed" || run.status === "faulted" ? "fault" : "run";
      this.add(`end:${run.id}`, run.duration ?? null, kind, `run ${run.status}${run.reason ? `: ${run.reason}` : ""}`);
    }
  }

  // A frame of the stream's events topic: {type: "events", t, data: {kind, run, ...}} with
  // kind event (a program event), force (a PPC safeguard), status (of a run) or fault.
  fromStream(frame, runId) {
    const d = frame.data || {};
    if (d.run && runId && d.run !== runId) return;
    if (d.kind === "event") this.programEvent(d);
    else if (d.kind === "force") this.forceEvent(d);
    else if (d.kind === "fault") this.add(`x:${frame.seq}`, frame.t ?? null, "fault", `fault: ${d.reason || ""}`);
    else if (d.kind === "status" && !RUN_FINAL.includes(d.status)) this.add(`s:${d.run}:${d.status}`, frame.t ?? null, "run", `run ${d.status}`);
  }
}
