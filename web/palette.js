// The palette: structures and skills to add to the program, grouped and searchable. Items are
// dragged onto the tree or added with their + button (or Enter) next to the selection.

import { el } from "./dom.js";
import { COMPOSITE_LABEL } from "./program.js";

export const DRAG_TYPE = "application/x-taskbench-item";

// Structures built in the editor, and a ready-made "press for a while".
export const STRUCTURES = [
  { id: "sequence", label: COMPOSITE_LABEL.sequence, description: "Children one after the other; each must end." },
  { id: "concurrency", label: COMPOSITE_LABEL.concurrency, description: "Children together, ordered by priority (0 highest); ends on a monitor event." },
  { id: "state_graph", label: COMPOSITE_LABEL.state_graph, description: "States with transitions on events; ends in succeeded or failed." },
  { id: "push_and_hold", label: "Push and hold", description: "Press along an axis with a force, holding the rest of the pose, for a time." },
];

export class Palette {
  // onAdd(item): item is {structure: id} or {skill: name}.
  constructor(container, onAdd) {
    this.container = container;
    this.onAdd = onAdd;
    this.groups = [];
    this.search = el("input", { type: "search", placeholder: "Search skills…", class: "palette-search", "aria-label": "Search skills" });
    this.search.addEventListener("input", () => this.render());
    this.list = el("div", { class: "palette-list" });
    container.replaceChildren(this.search, this.list);
  }

  setGroups(groups) {
    this.groups = groups;
    this.render();
  }

  item(payload, label, kind, description) {
    const row = el("div", { class: "palette-item", draggable: true, title: description || "" });
    row.dataset.item = payload.skill || payload.structure;
    row.append(
      el("span", { class: `kind kind-${kind}` }, kindLabel(kind)),
      el("span", { class: "palette-name" }, label),
    );
    const add = el("button", { type: "button", class: "icon add", title: `Add ${label}`, "aria-label": `Add ${label}` }, "+");
    add.addEventListener("click", () => this.onAdd(payload));
    row.append(add);
    row.addEventListener("dragstart", (e) => {
      e.dataTransfer.setData(DRAG_TYPE, JSON.stringify(payload));
      e.dataTransfer.effectAllowed = "copy";
    });
    row.addEventListener("dblclick", () => this.onAdd(payload));
    return row;
  }

  render() {
    const term = this.search.value.trim().toLowerCase();
    const match = (...texts) => !term || texts.some((t) => (t || "").toLowerCase().includes(term));
    const sections = [];
    const structures = STRUCTURES.filter((s) => match(s.label, s.description, s.id));
    if (structures.length) {
      sections.push(this.section("Structure", structures.map((s) => this.item({ structure: s.id }, s.label, s.id === "push_and_hold" ? "concurrency" : s.id, s.description))));
    }
    for (const group of this.groups) {
      const items = group.items.filter((i) => match(i.name, i.description, i.kind));
      if (items.length) sections.push(this.section(group.title, items.map((i) => this.item({ skill: i.name }, i.name.replaceAll("_", " "), i.kind, i.description))));
    }
    if (!sections.length) sections.push(el("p", { class: "muted" }, `No skill matches “${term}”.`));
    this.list.replaceChildren(...sections);
  }

  section(title, items) {
    return el("section", { class: "palette-group" }, el("h3", {}, title), ...items);
  }
}

export function kindLabel(kind) {
  return (
    {
      sequence: "SEQ",
      concurrency: "CON",
      state_graph: "SG",
      move: "MV",
      move_rotational: "RT",
      move_to: "TO",
      move_to_rotational: "OR",
      push: "F",
      push_rotational: "M",
      hold_pose: "H",
      excite: "EX",
    }[kind] || "SK"
  );
}
