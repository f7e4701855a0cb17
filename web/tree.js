// The program tree view: one row per node with its kind, a summary of its values, priority
// (concurrency) or state name (state graph), markers for server errors and for the skill the
// running program is in; drag and drop plus buttons for every edit.

import { el } from "./dom.js";
import { DRAG_TYPE, kindLabel } from "./palette.js";
import { COMPOSITE_LABEL, isComposite } from "./program.js";

const MOVE_TYPE = "application/x-taskbench-node";

// A short description of a skill use: "push  -z · 20 N".
export function summary(node, library) {
  if (node.type === "concurrency" && node.children.length) {
    const levels = new Map(); // priority -> names; equal priorities share a level
    for (const c of node.children) levels.set(c.priority || 0, [...(levels.get(c.priority || 0) || []), (c.type === "skill" ? c.skill : c.type).replaceAll("_", " ")]);
    const order = [...levels.keys()].sort((a, b) => a - b).map((p) => levels.get(p).join(" = "));
    return `${node.name ? `${node.name.replaceAll("_", " ")} · ` : ""}priority: ${order.join(" > ")}`;
  }
  if (isComposite(node)) return node.name ? node.name.replaceAll("_", " ") : "";
  const skill = library.resolve(node.skill);
  if (!skill) return "unknown skill";
  const values = { ...skill.values, ...node.values };
  const parts = [];
  for (const [name, spec] of Object.entries(skill.parameters)) {
    const v = values[name];
    if (v === undefined || v === null || v === "" || spec.visibility === "expert") continue;
    if (spec.type === "axis" || spec.type === "rotation_axis") parts.push(String(v));
    else if (spec.type === "number" && (spec.visibility === "required" || name in node.values)) parts.push(`${v} ${spec.unit}`.trim());
    else if (spec.type === "vector3" || spec.type === "rpy") parts.push(`[${v.join(", ")}] ${spec.unit}`.trim());
  }
  return parts.join(" · ");
}

function copyIcon() {
  const svg = document.createElementNS("http://www.w3.org/2000/svg", "svg");
  svg.setAttribute("viewBox", "0 0 12 12");
  svg.innerHTML = '<rect x="0.5" y="3.5" width="8" height="8" fill="none" stroke="currentColor"/><path d="M3.5 3.5v-3h8v8h-3" fill="none" stroke="currentColor"/>';
  return svg;
}

export class TreeView {
  constructor(container, editor, library) {
    this.container = container;
    this.editor = editor;
    this.library = library;
    this.active = new Set(); // node ids the running program is in
    this.current = null; // the innermost of them
    container.addEventListener("dragover", (e) => this.dragOver(e, null));
    container.addEventListener("drop", (e) => this.drop(e, null));
    container.addEventListener("keydown", (e) => this.key(e));
  }

  setActive(ids, current) {
    this.active = ids;
    this.current = current;
    for (const row of this.container.querySelectorAll(".tree-row")) {
      row.classList.toggle("active", ids.has(row.dataset.id));
      row.classList.toggle("current", row.dataset.id === current);
    }
  }

  render() {
    const root = this.editor.root;
    const list = el("ul", { class: "tree", role: "tree", "aria-label": "Program" }, this.item(root, null, 0));
    this.container.replaceChildren(list);
    const selected = this.container.querySelector(".tree-row.selected");
    if (selected && document.activeElement && this.container.contains(document.activeElement)) selected.focus();
  }

  item(node, parent, depth) {
    const e = this.editor;
    const errors = e.errors.get(node.id) || [];
    const row = el("div", {
      class: ["tree-row", node.id === e.selected && "selected", errors.length && "invalid", this.active.has(node.id) && "active", this.current === node.id && "current"].filter(Boolean).join(" "),
      tabIndex: node.id === e.selected ? 0 : -1,
      draggable: parent !== null,
      role: "treeitem",
      "aria-selected": String(node.id === e.selected),
      "data-id": node.id,
      "data-skill": node.type === "skill" ? node.skill : node.type,
      title: errors.map((x) => x.msg).join("\n"),
    });
    row.style.paddingLeft = `${8 + depth * 18}px`;
    if (parent && parent.type === "concurrency") row.append(el("span", { class: "badge priority", title: "priority (0 is the highest)" }, `P${node.priority || 0}`));
    if (parent && parent.type === "state_graph") {
      const initial = parent.children[0] === node;
      row.append(el("span", { class: `badge state${initial ? " initial" : ""}`, title: initial ? "initial state" : "state" }, node.state));
    }
    const kind = node.type === "skill" ? (this.library.resolve(node.skill) || { kind: "?" }).kind : node.type;
    row.append(
      el("span", { class: `kind kind-${kind}` }, kindLabel(kind)),
      el("span", { class: "tree-name" }, node.type === "skill" ? node.skill.replaceAll("_", " ") : COMPOSITE_LABEL[node.type]),
      el("span", { class: "tree-summary" }, summary(node, this.library)),
    );
    if (errors.length) row.append(el("span", { class: "marker error", title: errors.map((x) => x.msg).join("\n"), "aria-label": "has errors" }, "!"));
    if (parent) row.append(this.actions(node));
    row.addEventListener("click", (ev) => {
      if (!ev.target.closest("button")) e.select(node.id);
    });
    row.addEventListener("dragstart", (ev) => {
      ev.dataTransfer.setData(MOVE_TYPE, node.id);
      ev.dataTransfer.effectAllowed = "move";
      ev.stopPropagation();
    });
    row.addEventListener("dragover", (ev) => this.dragOver(ev, node));
    row.addEventListener("dragleave", () => row.classList.remove("drop-into", "drop-before", "drop-after"));
    row.addEventListener("drop", (ev) => this.drop(ev, node));
    const li = el("li", { role: "none" }, row);
    if (isComposite(node)) {
      const children = node.children.map((c) => this.item(c, node, depth + 1));
      if (!children.length) {
        const hint = el("li", { class: "tree-empty", role: "none" }, `Empty ${COMPOSITE_LABEL[node.type].toLowerCase()}: drag skills here or use + in the palette`);
        hint.style.paddingLeft = `${26 + depth * 18}px`;
        children.push(hint);
      }
      li.append(el("ul", { role: "group" }, ...children));
      if (node.type === "state_graph" && node.transitions.length) {
        const lines = node.transitions.map((t) => el("li", { class: "transition" }, `${t.source} —${t.event}→ ${t.target}`));
        const ul = el("ul", { class: "transitions", "aria-label": "transitions" }, ...lines);
        ul.style.paddingLeft = `${26 + depth * 18}px`;
        li.append(ul);
      }
    }
    return li;
  }

  actions(node) {
    const e = this.editor;
    const button = (label, title, fn) => el("button", { type: "button", class: "icon", title, "aria-label": title, onclick: fn }, label);
    return el(
      "span",
      { class: "tree-actions" },
      button("↑", "Move up", () => e.shift(node.id, -1)),
      button("↓", "Move down", () => e.shift(node.id, 1)),
      button("→", "Nest into the structure above", () => e.indent(node.id)),
      button("←", "Move out of this structure", () => e.outdent(node.id)),
      button(copyIcon(), "Duplicate", () => e.duplicate(node.id)),
      button("✕", "Remove", () => e.remove(node.id)),
    );
  }

  where(ev, node) {
    if (!node) return "into";
    const box = ev.currentTarget.getBoundingClientRect();
    const y = (ev.clientY - box.top) / box.height;
    if (isComposite(node) && (y > 0.25 || !this.editor.node(node.id).parent)) return "into";
    return y < 0.5 ? "before" : "after";
  }

  dragOver(ev, node) {
    const types = ev.dataTransfer.types;
    if (!types.includes(DRAG_TYPE) && !types.includes(MOVE_TYPE)) return;
    ev.preventDefault();
    ev.stopPropagation();
    if (node) {
      const row = ev.currentTarget;
      row.classList.remove("drop-into", "drop-before", "drop-after");
      row.classList.add(`drop-${this.where(ev, node)}`);
    }
  }

  drop(ev, node) {
    ev.preventDefault();
    ev.stopPropagation();
    const where = this.where(ev, node);
    const targetId = node ? node.id : this.editor.root.id;
    const moved = ev.dataTransfer.getData(MOVE_TYPE);
    if (moved) this.editor.move(moved, targetId, where);
    else {
      const payload = ev.dataTransfer.getData(DRAG_TYPE);
      if (payload) this.editor.add(JSON.parse(payload), targetId, where);
    }
  }

  // Keyboard: arrows select, Alt+arrows move, Delete removes, Ctrl+D duplicates.
  key(ev) {
    const e = this.editor;
    const rows = [...this.container.querySelectorAll(".tree-row")];
    const i = rows.findIndex((r) => r.dataset.id === e.selected);
    const id = e.selected;
    const handled = () => {
      ev.preventDefault();
      const row = this.container.querySelector(".tree-row.selected");
      if (row) row.focus();
    };
    if (ev.altKey && ev.key === "ArrowUp") (e.shift(id, -1), handled());
    else if (ev.altKey && ev.key === "ArrowDown") (e.shift(id, 1), handled());
    else if (ev.altKey && ev.key === "ArrowRight") (e.indent(id), handled());
    else if (ev.altKey && ev.key === "ArrowLeft") (e.outdent(id), handled());
    else if (ev.key === "ArrowDown" && i + 1 < rows.length) (e.select(rows[i + 1].dataset.id), handled());
    else if (ev.key === "ArrowUp" && i > 0) (e.select(rows[i - 1].dataset.id), handled());
    else if (ev.key === "Delete" && id !== e.root.id) (e.remove(id), handled());
    else if (ev.key === "d" && (ev.ctrlKey || ev.metaKey)) (e.duplicate(id), handled());
  }
}
