// The run panel: the cell (robot profile, environment), run / stop / e-stop, the run's status,
// its event log and which skill of the tree is active while it runs.

import { ApiError, cell, programs, RUN_FINAL, runs, system } from "./api.js";
import { $, el } from "./dom.js";
import { EventLog } from "./eventlog.js";
import { locate, toDocument } from "./program.js";

const ROBOTS = { ur5: "UR5", panda: "Franka Panda", xarm7: "xArm7" }; // the profiles taskbench ships
const PLATES = [260, 10800, 18200, 25584, 54600]; // plate stiffness [N/m] of the reference experiments

export class RunPanel {
  constructor({ editor, library, tree, onRunStarted, onMessage }) {
    this.editor = editor;
    this.library = library;
    this.tree = tree;
    this.onRunStarted = onRunStarted;
    this.message = onMessage;
    this.run = null; // the run record being followed
    this.index = {}; // node id -> planner path of the program the run was started with
    this.log = new EventLog($("event-log"), (path) => this.describe(path));
    $("run-start").addEventListener("click", () => this.start());
    $("run-stop").addEventListener("click", () => this.stop());
    $("estop").addEventListener("click", () => this.estop());
    $("estop-reset").addEventListener("click", () => this.estopReset());
    $("check").addEventListener("click", () => this.check());
  }

  // The cell as GET /cell reports it ({config: {robot, environment, overrides}, robot_name,
  // control_rate_hz}); PUT /cell takes the config back with another robot or plate.
  async loadCell() {
    const robot = $("cell-robot");
    const plate = $("cell-environment");
    try {
      let current = await cell.get();
      const show = (out) => {
        current = out;
        const c = out.config;
        const names = { ...ROBOTS, [c.robot]: out.robot_name };
        fillSelect(robot, Object.entries(names).map(([name, display_name]) => ({ name, display_name })), c.robot);
        const stiffness = c.environment.plate.stiffness;
        fillSelect(plate, [...new Set([stiffness, ...PLATES])].sort((a, b) => a - b).map((k) => ({ name: String(k), display_name: `plate ${k.toLocaleString("en")} N/m` })), String(stiffness));
        $("robot").textContent = `${out.robot_name} · ${out.control_rate_hz} Hz`;
      };
      show(current);
      const update = async () => {
        const c = current.config;
        const config = { ...c, robot: robot.value, environment: { ...c.environment, plate: { ...c.environment.plate, stiffness: Number(plate.value) } } };
        this.message("Rebuilding the cell…");
        for (const s of [robot, plate]) s.disabled = true;
        try {
          show(await cell.put(config));
          this.message(`Cell: ${current.robot_name}, plate ${plate.value} N/m`, "ok");
        } catch (err) {
          show(current);
          this.message(`Cell not changed: ${errorText(err)}`, "error");
        }
      };
      robot.onchange = update;
      plate.onchange = update;
    } catch (err) {
      this.message(`Cell settings: ${errorText(err)}`, "error");
    }
  }

  document() {
    const { doc, index } = toDocument(this.editor.root, this.editor.meta, this.library.names());
    return { doc, index };
  }

  // Server errors at the nodes and fields they name; returns how many.
  showErrors(err, index) {
    const errors = new Map();
    const general = [];
    for (const e of err.fieldErrors) {
      const at = locate(e.loc, index);
      if (at.nodeId) {
        if (!errors.has(at.nodeId)) errors.set(at.nodeId, []);
        errors.get(at.nodeId).push({ field: at.field, msg: e.msg });
      } else general.push(`${at.field ? `${at.field}: ` : ""}${e.msg}`);
    }
    errors.set("program", general.map((msg) => ({ field: null, msg })));
    this.editor.setErrors(errors);
    const first = [...errors.keys()].find((k) => k !== "program");
    if (first) this.editor.select(first);
    const count = err.fieldErrors.length;
    this.message(`${count} problem${count === 1 ? "" : "s"} in the program${general.length ? `: ${general.join("; ")}` : " — see the marked fields"}`, "error");
    return count;
  }

  async check() {
    const { doc, index } = this.document();
    try {
      const result = await programs.validate({ program: doc }); // {valid, errors: [{loc, msg}]}
      if (result.valid) {
        this.editor.setErrors(new Map());
        this.message("The program is valid.", "ok");
      } else this.showErrors(new ApiError(422, result.errors), index);
    } catch (err) {
      if (err instanceof ApiError && err.status === 422) this.showErrors(err, index);
      else this.message(errorText(err), "error");
    }
  }

  async start() {
    const { doc, index } = this.document();
    try {
      const run = await runs.start(doc);
      this.editor.setErrors(new Map());
      this.follow(run, index);
      this.message(`Run ${run.id} started`, "ok");
      this.onRunStarted(run);
    } catch (err) {
      if (err instanceof ApiError && err.status === 422) this.showErrors(err, index);
      else this.message(errorText(err), "error");
    }
  }

  follow(run, index) {
    this.run = run;
    this.index = index;
    this.log.clear();
    this.render();
    this.poll();
  }

  async poll() {
    const id = this.run && this.run.id;
    if (!id) return;
    try {
      const run = await runs.get(id);
      if (!this.run || this.run.id !== id) return;
      this.run = run;
      this.log.fromRecord(run);
      this.render();
      if (RUN_FINAL.includes(run.status)) {
        this.tree.setActive(new Set(), null);
        $("active-skill").textContent = "–";
        return;
      }
    } catch (err) {
      this.message(errorText(err), "error");
    }
    setTimeout(() => this.poll(), 300);
  }

  // A command to the server; its error (409: already ended) in the status line.
  async command(call, done = null, kind = "ok") {
    try {
      await call();
      if (done) this.message(done, kind);
    } catch (err) {
      this.message(errorText(err), "error");
    }
  }

  stop() {
    if (this.run) this.command(() => runs.stop(this.run.id));
  }

  estop() {
    this.command(() => system.estop(), "E-stop engaged: the robot is halted", "error");
  }

  estopReset() {
    this.command(() => system.estopReset(), "E-stop released");
  }

  render() {
    const run = this.run;
    const status = run ? run.status : "idle";
    const badge = $("run-status");
    badge.textContent = status;
    badge.dataset.status = status;
    badge.dataset.run = run ? run.id : "";
    $("run-info").textContent = run ? `${run.id} · ${run.program.name || ""}${run.duration != null ? ` · ${run.duration.toFixed(2)} s` : ""}${run.reason ? ` · ${run.reason}` : ""}` : "No run yet";
    const running = run && !RUN_FINAL.includes(run.status);
    $("run-stop").disabled = !running;
    $("run-start").disabled = Boolean(running);
    document.body.dataset.run = status;
  }

  // A frame of the stream's events topic (servers that have one).
  onEvent(frame) {
    this.log.fromStream(frame, this.run && this.run.id);
  }

  // A sample frame: which skills are active. run.active lists the active nodes' planner
  // paths, root first ("program.root.children[1]"); nodes inside a skill's own structure map
  // to the tree node of that skill.
  onFrame(frame) {
    if (!this.run || !frame.run || frame.run.id !== this.run.id) return;
    const paths = (frame.run.active || []).map((p) => p.replace(/^program\./, ""));
    const byPath = Object.entries(this.index).map(([id, where]) => [where.path, id]);
    const active = new Set();
    let current = null;
    let depth = -1;
    for (const p of paths) {
      for (const [path, id] of byPath) {
        if (p === path || p.startsWith(`${path}.`)) {
          active.add(id);
          const d = path.split(".").length;
          if (d > depth) ((depth = d), (current = id));
        }
      }
    }
    this.tree.setActive(active, current);
    $("active-skill").textContent = current ? this.describe(this.index[current].path) : "–";
  }

  // The tree node a planner path belongs to: the deepest node whose path is a prefix of it.
  nodeAt(path) {
    const p = String(path).replace(/^program\./, "");
    let best = null;
    for (const [id, where] of Object.entries(this.index)) {
      if ((p === where.path || p.startsWith(`${where.path}.`)) && (!best || where.path.length > this.index[best].path.length)) best = id;
    }
    return best;
  }

  // A planner path as the name of its tree node ("push", "move into contact (children[0])").
  describe(path) {
    const p = String(path).replace(/^program\./, "");
    const id = this.nodeAt(p);
    const found = id && this.editor.node(id);
    if (!found) return p;
    const n = found.node;
    const name = (n.type === "skill" ? n.skill : n.name || n.type).replaceAll("_", " ");
    const base = this.index[id].path;
    return base === p ? name : `${name} (${p.slice(base.length + 1)})`;
  }
}

function fillSelect(select, options, value) {
  select.replaceChildren(...options.filter(Boolean).map((o) => (typeof o === "string" ? el("option", { value: o }, o) : el("option", { value: o.name }, o.display_name || o.name))));
  select.value = value;
  select.disabled = false;
}

export function errorText(err) {
  if (err instanceof ApiError) return `${err.status}: ${err.fieldErrors.map((e) => e.msg).join("; ")}`;
  return String(err.message || err);
}
