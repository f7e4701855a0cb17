// The properties panel: a form for the selected node, generated from the skill's parameter
// specs (type, unit, default, range, visibility), and the editors of a composite's monitors
// and transitions. Server errors are shown at the field their location names.

import { el } from "./dom.js";
import { orderedParameters } from "./library.js";
import { COMPOSITE_LABEL, COMPOSITES, isComposite } from "./program.js";

const AXES = ["x", "-x", "y", "-y", "z", "-z"];
const ROTATION_AXES = ["rx", "-rx", "ry", "-ry", "rz", "-rz"];
const FRAMES = ["world", "plate", "din_rail", "door_lock", "entry"];

// The fields each monitor kind reads (the server's _monitor_fields in controlcore/skills/plan.py
// checks the same list).
export const MONITOR_FIELDS = {
  force_threshold: { axis: { type: "axis" }, threshold: { type: "number", unit: "N" }, frame: { type: "frame" } },
  torque_threshold: { axis: { type: "rotation_axis" }, threshold: { type: "number", unit: "N m" }, frame: { type: "frame" } },
  position_reached: { position: { type: "vector3", unit: "m" }, threshold: { type: "number", unit: "m" }, frame: { type: "frame" } },
  orientation_reached: { rpy: { type: "rpy", unit: "rad" }, threshold: { type: "number", unit: "rad" }, frame: { type: "frame" } },
  duration: { seconds: { type: "number", unit: "s" } },
  control_error: { constraint: { type: "text" }, threshold: { type: "number" } },
  model_error_below: { model: { type: "text" }, threshold: { type: "number" } }, // m/s or rad/s, as the model
  external: {},
  fault: { threshold: { type: "number", unit: "N" } },
};

function fieldId(...parts) {
  return `f-${parts.join("-")}`.replace(/[^a-zA-Z0-9_-]/g, "_");
}

// An input for one value of type spec.type; onChange(value | undefined) on every edit.
export function input(spec, value, onChange, id, placeholder = "") {
  const t = spec.type;
  if (t === "axis" || t === "rotation_axis" || (t === "text" && spec.choices)) {
    const options = spec.choices || (t === "axis" ? AXES : ROTATION_AXES);
    const select = el("select", { id }, el("option", { value: "" }, placeholder || "choose…"), ...options.map((o) => el("option", { value: o }, o)));
    select.value = value ?? "";
    select.addEventListener("change", () => onChange(select.value === "" ? undefined : select.value));
    return select;
  }
  if (t === "vector3" || t === "rpy") {
    const names = t === "rpy" ? ["roll", "pitch", "yaw"] : ["x", "y", "z"];
    const current = Array.isArray(value) ? [...value] : ["", "", ""];
    const boxes = names.map((n, i) => {
      const box = el("input", { type: "number", step: "any", id: i === 0 ? id : `${id}-${i}`, "aria-label": n, placeholder: n, value: current[i] ?? "" });
      box.addEventListener("input", () => {
        current[i] = box.value === "" ? "" : Number(box.value);
        onChange(current.every((v) => v === "") ? undefined : current.map((v) => (v === "" ? null : v)));
      });
      return box;
    });
    return el("span", { class: "vector" }, ...boxes);
  }
  if (t === "number") {
    const box = el("input", { type: "number", step: "any", id, placeholder, value: value ?? "" });
    if (spec.minimum != null) box.min = spec.minimum;
    if (spec.maximum != null) box.max = spec.maximum;
    box.addEventListener("input", () => onChange(box.value === "" ? undefined : Number(box.value)));
    return box;
  }
  const box = el("input", { type: "text", id, placeholder, value: value ?? "" });
  if (t === "frame") {
    box.setAttribute("list", "frame-names");
    if (!document.getElementById("frame-names")) document.body.append(el("datalist", { id: "frame-names" }, ...FRAMES.map((f) => el("option", { value: f }))));
  }
  box.addEventListener("input", () => onChange(box.value === "" ? undefined : box.value));
  return box;
}

function row(label, unit, control, { field, errors = [], hint = "", required = false } = {}) {
  const mine = errors.filter((e) => e.field === field);
  const wrap = el(
    "div",
    { class: `field${mine.length ? " invalid" : ""}`, "data-field": field },
    el("label", { for: control.id || control.querySelector("input,select")?.id }, label, required ? el("span", { class: "req", title: "required" }, " *") : null),
    el("div", { class: "control" }, control, unit ? el("span", { class: "unit" }, unit) : null),
  );
  if (hint) wrap.append(el("div", { class: "hint" }, hint));
  for (const e of mine) wrap.append(el("div", { class: "field-error", role: "alert" }, e.msg));
  if (mine.length) wrap.querySelectorAll("input,select").forEach((c) => c.setAttribute("aria-invalid", "true"));
  return wrap;
}

function range(spec) {
  if (spec.minimum != null && spec.maximum != null) return `${spec.minimum} … ${spec.maximum}`;
  if (spec.minimum != null) return `≥ ${spec.minimum}`;
  if (spec.maximum != null) return `≤ ${spec.maximum}`;
  return "";
}

export class PropertiesForm {
  constructor(container, editor, library) {
    this.container = container;
    this.editor = editor;
    this.library = library;
    this.expert = false;
  }

  render() {
    const found = this.editor.node(this.editor.selected);
    if (!found) return this.container.replaceChildren(el("p", { class: "muted" }, "Select a node of the program."));
    const { node, parent } = found;
    const errors = this.editor.errors.get(node.id) || [];
    const known = new Set(["priority", "state"]);
    const parts = [];
    if (isComposite(node)) parts.push(...this.composite(node, parent, errors));
    else parts.push(...this.skill(node, parent, errors, known));
    const general = errors.filter((e) => !e.field || (!isComposite(node) && !known.has(e.field)));
    if (general.length) parts.unshift(el("div", { class: "node-errors", role: "alert" }, ...general.map((e) => el("p", {}, e.msg))));
    this.container.replaceChildren(...parts);
  }

  placement(node, parent, errors) {
    const out = [];
    const e = this.editor;
    if (parent && parent.type === "concurrency") {
      const box = input({ type: "number", minimum: 0, maximum: 100 }, node.priority, (v) => {
        node.priority = v === undefined ? 0 : Math.round(v);
        e.changed("values");
      }, fieldId(node.id, "priority"));
      out.push(row("priority", "", box, { field: "priority", errors, hint: "0 is the highest; equal priorities share a level" }));
    }
    if (parent && parent.type === "state_graph") {
      const box = input({ type: "text" }, node.state, (v) => {
        const old = node.state;
        node.state = (v || "").trim();
        for (const t of parent.transitions) {
          if (t.source === old) t.source = node.state;
          if (t.target === old) t.target = node.state;
        }
        e.changed("values");
      }, fieldId(node.id, "state"));
      out.push(row("state name", "", box, { field: "state", errors, hint: parent.children[0] === node ? "the initial state (first in the list)" : "" }));
    }
    return out;
  }

  skill(node, parent, errors, known) {
    const skill = this.library.resolve(node.skill);
    const title = el("div", { class: "props-title" }, el("h3", {}, node.skill.replaceAll("_", " ")), el("span", { class: "muted" }, skill ? skill.kind.replaceAll("_", " ") : "unknown"));
    if (!skill) return [title, el("p", { class: "field-error" }, `No skill named “${node.skill}” in the library.`)];
    const out = [title, el("p", { class: "description" }, skill.description || "")];
    out.push(...this.placement(node, parent, errors));
    const params = orderedParameters(skill);
    const expertCount = params.filter(([, s]) => s.visibility === "expert").length;
    for (const [name, spec] of params) {
      known.add(name);
      const hasError = errors.some((e) => e.field === name);
      if (spec.visibility === "expert" && !this.expert && !hasError && !(name in node.values)) continue;
      const fallback = skill.values[name];
      const placeholder = fallback !== undefined && fallback !== null ? (Array.isArray(fallback) ? fallback.join(", ") : `default ${fallback}`) : spec.visibility === "required" ? "required" : "";
      const control = input(spec, node.values[name], (v) => {
        if (v === undefined) delete node.values[name];
        else node.values[name] = v;
        this.editor.changed("values");
      }, fieldId(node.id, name), placeholder);
      const hint = [spec.description, spec.type === "number" ? range(spec) : ""].filter(Boolean).join(" · ");
      out.push(row(name.replaceAll("_", " "), spec.unit, control, { field: name, errors, hint, required: spec.visibility === "required" }));
    }
    if (expertCount) {
      const toggle = el("label", { class: "toggle" }, el("input", { type: "checkbox", checked: this.expert, id: "expert-toggle" }), ` Show expert parameters (${expertCount})`);
      toggle.querySelector("input").addEventListener("change", (ev) => {
        this.expert = ev.target.checked;
        this.render();
      });
      out.push(toggle);
    }
    return out;
  }

  composite(node, parent, errors) {
    const e = this.editor;
    const kind = el("select", { id: fieldId(node.id, "kind") }, ...COMPOSITES.map((k) => el("option", { value: k }, COMPOSITE_LABEL[k])));
    kind.value = node.type;
    kind.addEventListener("change", () => e.setKind(node.id, kind.value));
    const name = input({ type: "text" }, node.name, (v) => {
      node.name = v || "";
      e.changed("values");
    }, fieldId(node.id, "name"), "named when saved");
    const out = [
      el("div", { class: "props-title" }, el("h3", {}, COMPOSITE_LABEL[node.type]), el("span", { class: "muted" }, `${node.children.length} ${node.type === "state_graph" ? "states" : "children"}`)),
      row("structure", "", kind, { field: "kind", errors }),
      row("skill name", "", name, { field: "name", errors, hint: "lower case, digits, _ (e.g. press_and_hold)" }),
      ...this.placement(node, parent, errors),
    ];
    if (node.type !== "sequence" || node.monitors.length) out.push(this.monitors(node, errors));
    if (node.type === "state_graph") out.push(this.transitions(node, errors));
    return out;
  }

  monitors(node, errors) {
    const e = this.editor;
    const section = el("fieldset", { class: "monitors", "data-field": "monitors" }, el("legend", {}, "Monitors (events)"));
    for (const err of errors.filter((x) => ["monitors", "ends_on", "fails_on"].includes(x.field))) section.append(el("div", { class: "field-error", role: "alert" }, err.msg));
    node.monitors.forEach((m, i) => {
      const box = el("div", { class: "monitor" });
      const kind = el("select", { "aria-label": "monitor kind" }, ...Object.keys(MONITOR_FIELDS).map((k) => el("option", { value: k }, k.replaceAll("_", " "))));
      kind.value = m.kind;
      kind.addEventListener("change", () => {
        node.monitors[i] = { kind: kind.value, event: m.event };
        e.changed();
      });
      const event = input({ type: "text" }, m.event, (v) => {
        const old = m.event;
        m.event = v || "";
        node.ends_on = node.ends_on.map((x) => (x === old ? m.event : x));
        node.fails_on = node.fails_on.map((x) => (x === old ? m.event : x));
        e.changed("values");
      }, fieldId(node.id, "monitor", i, "event"), "event name");
      const effect = el("select", { "aria-label": "effect" }, el("option", { value: "" }, "only reports"), el("option", { value: "ends" }, "ends the skill"), el("option", { value: "fails" }, "fails the skill"));
      effect.value = node.ends_on.includes(m.event) ? "ends" : node.fails_on.includes(m.event) ? "fails" : "";
      effect.addEventListener("change", () => {
        node.ends_on = node.ends_on.filter((x) => x !== m.event);
        node.fails_on = node.fails_on.filter((x) => x !== m.event);
        if (effect.value === "ends") node.ends_on.push(m.event);
        if (effect.value === "fails") node.fails_on.push(m.event);
        e.changed("values");
      });
      const remove = el("button", { type: "button", class: "icon", title: "Remove monitor", "aria-label": "Remove monitor", onclick: () => {
        node.monitors.splice(i, 1);
        node.ends_on = node.ends_on.filter((x) => x !== m.event);
        node.fails_on = node.fails_on.filter((x) => x !== m.event);
        e.changed();
      } }, "✕");
      box.append(el("div", { class: "monitor-head" }, kind, event, remove, effect));
      for (const [f, spec] of Object.entries(MONITOR_FIELDS[m.kind] || {})) {
        const control = input(spec, m[f], (v) => {
          if (v === undefined) delete m[f];
          else m[f] = v;
          e.changed("values");
        }, fieldId(node.id, "monitor", i, f), f === "frame" ? "world" : "");
        box.append(row(f, spec.unit, control, { field: `monitors.${i}.${f}`, errors }));
      }
      section.append(box);
    });
    section.append(el("button", { type: "button", class: "small", onclick: () => {
      node.monitors.push({ kind: "duration", event: `event_${node.monitors.length + 1}`, seconds: 2.0 });
      if (node.type === "concurrency" && !node.ends_on.length) node.ends_on.push(node.monitors.at(-1).event);
      e.changed();
    } }, "+ Monitor"));
    return section;
  }

  transitions(node, errors) {
    const e = this.editor;
    const states = node.children.map((c) => c.state);
    const section = el("fieldset", { class: "transitions-editor", "data-field": "transitions" }, el("legend", {}, "Transitions"));
    for (const err of errors.filter((x) => x.field === "transitions" || x.field === "initial" || x.field === "states")) section.append(el("div", { class: "field-error", role: "alert" }, err.msg));
    const select = (options, value, onChange, label) => {
      const s = el("select", { "aria-label": label }, ...options.map((o) => el("option", { value: o }, o)));
      s.value = value;
      s.addEventListener("change", () => onChange(s.value));
      return s;
    };
    node.transitions.forEach((t, i) => {
      const event = input({ type: "text" }, t.event, (v) => {
        t.event = v || "";
        e.changed("values");
      }, fieldId(node.id, "transition", i), "event, e.g. done");
      section.append(el("div", { class: "transition-row" },
        select(states, t.source, (v) => ((t.source = v), e.changed()), "from state"),
        event,
        select([...states, "succeeded", "failed"], t.target, (v) => ((t.target = v), e.changed()), "to"),
        el("button", { type: "button", class: "icon", title: "Remove transition", "aria-label": "Remove transition", onclick: () => (node.transitions.splice(i, 1), e.changed()) }, "✕"),
      ));
    });
    section.append(el("button", { type: "button", class: "small", disabled: !states.length, onclick: () => {
      // from the first state without a way out, to the state after it (or the end)
      const source = states.find((st) => !node.transitions.some((t) => t.source === st)) || states[0];
      node.transitions.push({ source, event: "done", target: states[states.indexOf(source) + 1] || "succeeded" });
      e.changed();
    } }, "+ Transition"));
    return section;
  }
}
