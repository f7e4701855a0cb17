// The sweeps view: start a transferability sweep from YAML, follow its cells on the stream's
// sweep topic, and read the report: one table per variant (robots down, plate stiffness
// across) with mean and std per row and column, outliers and failed cells marked, and a cell's
// details on click. The list holds the server's sweeps (GET /sweeps, loaded when the tab opens)
// and those started or opened by id in this page.

import { sweeps } from "./api.js";
import { $, el, fmt } from "./dom.js";
import { errorText } from "./runpanel.js";
import { load } from "./vendor/js-yaml.mjs";

const FINAL = ["finished", "cancelled", "failed"];
const HAS_REPORT = ["finished", "cancelled"];
const QUIET_MS = 3000;

export const EXAMPLE = `# Press 10 N on two plates with two robots, PPC against the impedance baseline.
kind: sweep
name: press on two plates
program:
  name: press_on_plate
  overrides:
    press_and_hold: {seconds: 1.0}
grid:
  robots: [ur5, panda]
  stiffness: [10800, 25584]  # plate spring [N/m]
  variants:
    ppc: {push: {controller: ppc}}
    impedance: {push: {controller: impedance, compliance: 2.0e-5}}
repetitions: 1
seed: 0
max_time: 15.0  # simulated seconds per cell
`;

export class SweepsView {
  constructor(message) {
    this.message = message;
    this.sweeps = new Map(); // id -> progress {id, name, state, done, total, last_cell, error}
    this.selected = null;
    this.report = null;
    this.timers = new Map(); // id -> timeout of the fallback poll
    $("sweep-spec").value = EXAMPLE;
    $("sweep-start").addEventListener("click", () => this.start());
    $("sweep-open").addEventListener("submit", (e) => {
      e.preventDefault();
      this.open($("sweep-open-id").value.trim());
    });
    $("sweep-cancel").addEventListener("click", () => this.cancel());
    $("sweep-metric").addEventListener("change", () => this.loadReport());
    this.renderList();
    this.renderReport();
  }

  // The server's sweeps, also those stored before a restart.
  async load() {
    try {
      for (const p of await sweeps.list()) this.track(p);
    } catch (err) {
      this.message(`Sweeps: ${errorText(err)}`, "error");
    }
  }

  async start() {
    let spec;
    try {
      spec = load($("sweep-spec").value);
    } catch (err) {
      this.message(`The sweep is not valid YAML: ${err.message}`, "error");
      return;
    }
    try {
      const started = await sweeps.start(spec);
      this.track(started);
      this.select(started.id);
      this.message(`Sweep ${started.id} started: ${started.total} cell${started.total === 1 ? "" : "s"}`, "ok");
    } catch (err) {
      this.message(`Sweep not started: ${errorText(err)}`, "error");
    }
  }

  async open(id) {
    if (!id) return;
    try {
      this.track(await sweeps.get(id));
      this.select(id);
    } catch (err) {
      this.message(`Sweep ${id}: ${errorText(err)}`, "error");
    }
  }

  async cancel() {
    if (!this.selected) return;
    try {
      this.track(await sweeps.cancel(this.selected));
    } catch (err) {
      this.message(errorText(err), "error");
    }
  }

  // A frame of the stream's sweep topic: a sweep's progress.
  onFrame(frame) {
    const p = frame.data || {};
    if (this.sweeps.has(p.id)) this.track(p);
  }

  track(progress) {
    const before = this.sweeps.get(progress.id);
    this.sweeps.set(progress.id, progress);
    this.renderList();
    this.watch(progress.id);
    const ended = FINAL.includes(progress.state) && !(before && FINAL.includes(before.state) && this.report && this.report.sweep_id === progress.id);
    if (progress.id === this.selected && ended) this.loadReport();
  }

  // The stream carries a sweep's progress when a cell ends; a sweep whose frames came before
  // the page knew its id (or that the socket missed) is asked for again after a quiet while.
  watch(id) {
    clearTimeout(this.timers.get(id));
    if (FINAL.includes(this.sweeps.get(id).state)) return;
    this.timers.set(id, setTimeout(() => sweeps.get(id).then((p) => this.track(p)).catch(() => this.watch(id)), QUIET_MS));
  }

  select(id) {
    this.selected = id;
    this.report = null;
    this.detail(null);
    this.renderList();
    const p = this.sweeps.get(id);
    if (p && FINAL.includes(p.state)) this.loadReport();
    else this.renderReport();
  }

  async loadReport() {
    const p = this.sweeps.get(this.selected);
    if (!p || !HAS_REPORT.includes(p.state)) return this.renderReport();
    try {
      this.report = await sweeps.report(p.id, $("sweep-metric").value);
    } catch (err) {
      this.report = null;
      this.message(`Report: ${errorText(err)}`, "error");
    }
    this.detail(null);
    this.renderReport();
  }

  renderList() {
    const rows = [...this.sweeps.values()].reverse().map((p) => el("li", {
      class: p.id === this.selected ? "selected" : "", "data-sweep": p.id, "data-state": p.state, tabIndex: 0,
      onclick: () => this.select(p.id), onkeydown: (e) => e.key === "Enter" && this.select(p.id),
    },
    el("div", { class: "sweep-title" }, el("span", {}, p.name), el("span", { class: "status", "data-status": p.state }, p.state)),
    el("progress", { max: String(p.total || 1), value: String(p.done) }),
    el("div", { class: "muted" }, `${p.done} / ${p.total} cells${p.last_cell ? ` · last: ${p.last_cell}` : ""}${p.error ? ` · ${p.error}` : ""}`)));
    $("sweep-list").replaceChildren(...(rows.length ? rows : [el("li", { class: "muted" }, "No sweep yet.")]));
    const p = this.sweeps.get(this.selected);
    $("sweep-cancel").disabled = !p || FINAL.includes(p.state);
  }

  renderReport() {
    const box = $("sweep-tables");
    const p = this.sweeps.get(this.selected);
    const r = this.report;
    $("sweep-heading").textContent = p ? `${p.name} · ${p.id}` : "Report";
    if (!p) return box.replaceChildren(el("p", { class: "muted" }, "Start a sweep, or open one by id."));
    if (!r) return box.replaceChildren(el("p", { class: "muted" }, HAS_REPORT.includes(p.state) ? "Loading the report…" : p.state === "failed" ? `The sweep failed: ${p.error}` : `Running: ${p.done} of ${p.total} cells done.`));
    const unit = r.unit ? ` [${r.unit}]` : "";
    const value = (v) => (v === null || v === undefined ? "–" : fmt(v, r.decimals));
    const stats = (s) => (s.n ? `${value(s.mean)} ± ${value(s.std)}` : "–");
    const summary = el("p", { class: "muted" }, `${r.total} cells · ${r.failed} failed · ${r.cancelled} cancelled${r.sweep_cancelled ? " · the sweep was cancelled" : ""} · ${r.metric}${unit} · marked: * outlier, ! failed, – no value, c cancelled`);
    const tables = r.tables.map((t, ti) => {
      const extra = [t.latency_cycles ? `latency +${t.latency_cycles} cycles` : "", t.noise_force != null ? `force noise ${t.noise_force} N` : ""].filter(Boolean).join(", ");
      const head = el("tr", {}, el("th", {}, "robot \\ plate [N/m]"), ...t.stiffness.map((k) => el("th", { class: "num" }, k.toLocaleString("en"))), el("th", { class: "num stat" }, "mean ± std"));
      const body = t.robots.map((robot, i) => el("tr", {}, el("th", {}, robot),
        ...t.cells[i].map((c, j) => el("td", {
          class: `num cell${c.flag ? ` flag-${c.flag.replace(" ", "-")}` : ""}`, "data-flag": c.flag, "data-robot": robot, "data-stiffness": String(t.stiffness[j]), tabIndex: 0,
          onclick: (e) => this.detail({ table: t, i, j, cell: c }, e.currentTarget), onkeydown: (e) => e.key === "Enter" && this.detail({ table: t, i, j, cell: c }, e.currentTarget),
        }, `${value(c.value)}${MARK[c.flag] || ""}`)),
        el("td", { class: "num stat" }, stats(t.rows[i]))));
      const foot = el("tr", { class: "stat" }, el("th", {}, "mean ± std"), ...t.columns.map((s) => el("td", { class: "num stat" }, stats(s))), el("td", {}));
      return el("section", { class: "sweep-table", "data-variant": t.variant, "data-table": String(ti) },
        el("h3", {}, `${t.variant}${extra ? ` · ${extra}` : ""}`),
        el("table", { class: "report" }, el("thead", {}, head), el("tbody", {}, ...body, foot)));
    });
    box.replaceChildren(summary, ...tables);
  }

  // A cell's details: its value and spread over the repetitions, its flag, and the reasons of
  // its failed repetitions (from the report's failures list).
  detail(at, td = null) {
    for (const c of document.querySelectorAll("#sweep-tables td.cell.selected")) c.classList.remove("selected");
    const box = $("sweep-detail");
    if (!at) return box.replaceChildren(el("p", { class: "muted" }, "Click a cell for its details."));
    if (td) td.classList.add("selected");
    const { table: t, i, j, cell: c } = at;
    const r = this.report;
    const robot = t.robots[i];
    const stiffness = t.stiffness[j];
    const key = ` ${robot} ${t.variant} ${formatG(stiffness)} N/m, latency +${t.latency_cycles}${t.noise_force != null ? `, noise ${formatG(t.noise_force)} N` : ""},`;
    const reasons = r.failures.filter(([cell]) => cell.includes(key) && (t.noise_force != null || !cell.includes(", noise ")));
    const unit = r.unit ? ` ${r.unit}` : "";
    const facts = [
      ["cell", `${robot} · ${t.variant} · plate ${stiffness.toLocaleString("en")} N/m`],
      [r.metric, c.value == null ? "no value" : `${fmt(c.value, r.decimals)}${unit}`],
      ["over repetitions", c.spread.n ? `${fmt(c.spread.mean, r.decimals)} ± ${fmt(c.spread.std, r.decimals)}${unit} (n = ${c.spread.n})` : "n = 0"],
      ["flag", c.flag || "none"],
      ["failed / cancelled", `${c.failed} / ${c.cancelled}`],
    ];
    box.replaceChildren(
      el("h3", {}, "Cell"),
      el("dl", { class: "facts" }, ...facts.flatMap(([k, v]) => [el("dt", {}, k), el("dd", {}, v)])),
      ...(reasons.length ? [el("h3", {}, "Failures"), el("ul", { class: "failures" }, ...reasons.map(([cell, why]) => el("li", {}, el("span", { class: "muted" }, cell), " ", why)))] : []),
      el("p", { class: "muted" }, "Sweep cells run headless in worker processes: they have no recording and do not appear under Runs. Run the program on this robot and plate from the workbench to record one."));
  }
}

const MARK = { outlier: "*", failed: "!", "no value": "", cancelled: "c" };

// Python's format(x, "g") for the numbers of a cell's description (10800 -> "10800").
function formatG(x) {
  return String(Number(x.toPrecision(6)));
}
