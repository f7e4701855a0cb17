// Editing operations on the program tree: add, remove, move, nest, duplicate. The editor owns
// the tree, the selection and the server's error messages per node; views subscribe.

import { clone, compositeNode, find, freeStateName, isComposite, skillNode, walk } from "./program.js";

export class Editor {
  constructor() {
    this.listeners = [];
    this.reset(compositeNode("sequence"), { name: "new program", description: "", localSkills: [] });
  }

  reset(root, meta) {
    this.root = root;
    this.meta = meta;
    this.selected = root.id;
    this.errors = new Map(); // node id (or "program") -> [{field, msg}]
    this.changed();
  }

  subscribe(fn) {
    this.listeners.push(fn);
  }

  changed(what = "tree") {
    this.listeners.forEach((fn) => fn(what));
  }

  select(id) {
    this.selected = id;
    this.changed("selection");
  }

  node(id) {
    return find(this.root, id);
  }

  // A node for a palette item: {skill: name} or {structure: kind | "push_and_hold"}.
  make(payload) {
    if (payload.skill) return skillNode(payload.skill);
    if (payload.structure === "push_and_hold") {
      const push = skillNode("push", { axis: "-z" });
      const hold = { ...skillNode("hold_pose"), priority: 1 };
      const node = compositeNode("concurrency", [push, hold]);
      node.monitors = [{ kind: "duration", event: "held", seconds: 2.0 }];
      node.ends_on = ["held"];
      return node;
    }
    return compositeNode(payload.structure);
  }

  // Insert `node` next to the selection: into a selected composite (at the end), else after
  // the selected skill; returns the new node.
  add(payload, targetId = this.selected, where = "auto") {
    const node = payload.id ? payload : this.make(payload);
    const target = this.node(targetId) || { node: this.root, parent: null };
    if (where === "into" || (where === "auto" && isComposite(target.node))) {
      this.insert(target.node, target.node.children.length, node);
    } else {
      const parent = target.parent || this.root;
      const index = parent.children.indexOf(target.node);
      this.insert(parent, where === "before" ? index : index + 1, node);
    }
    this.selected = node.id;
    this.changed();
    return node;
  }

  insert(parent, index, node) {
    if (parent.type === "state_graph" && !node.state) node.state = freeStateName(parent);
    if (parent.type !== "state_graph") delete node.state;
    if (parent.type !== "concurrency") node.priority = 0;
    parent.children.splice(index, 0, node);
  }

  detach(id) {
    const found = this.node(id);
    if (!found || !found.parent) return null;
    const siblings = found.parent.children;
    siblings.splice(siblings.indexOf(found.node), 1);
    return found;
  }

  remove(id) {
    const found = this.detach(id);
    if (!found) return;
    if (found.parent.type === "state_graph") {
      const gone = found.node.state;
      found.parent.transitions = found.parent.transitions.filter((t) => t.source !== gone && t.target !== gone);
    }
    this.errors.delete(id);
    this.selected = found.parent.id;
    this.changed();
  }

  duplicate(id) {
    const found = this.node(id);
    if (!found || !found.parent) return;
    const copy = clone(found.node);
    delete copy.state;
    const siblings = found.parent.children;
    this.insert(found.parent, siblings.indexOf(found.node) + 1, copy);
    this.selected = copy.id;
    this.changed();
  }

  shift(id, delta) {
    const found = this.node(id);
    if (!found || !found.parent) return;
    const siblings = found.parent.children;
    const i = siblings.indexOf(found.node);
    const j = i + delta;
    if (j < 0 || j >= siblings.length) return;
    [siblings[i], siblings[j]] = [siblings[j], siblings[i]];
    this.changed();
  }

  // Nest into the composite just above (indent) or move out after the parent (outdent).
  indent(id) {
    const found = this.node(id);
    if (!found || !found.parent) return;
    const siblings = found.parent.children;
    const above = siblings[siblings.indexOf(found.node) - 1];
    if (!above || !isComposite(above)) return;
    this.detach(id);
    this.insert(above, above.children.length, found.node);
    this.changed();
  }

  outdent(id) {
    const found = this.node(id);
    if (!found || !found.parent) return;
    const grand = this.node(found.parent.id).parent;
    if (!grand) return;
    this.detach(id);
    this.insert(grand, grand.children.indexOf(found.parent) + 1, found.node);
    this.changed();
  }

  // Move an existing node (drag in the tree) next to or into another one.
  move(id, targetId, where) {
    if (id === targetId) return;
    let inside = false;
    walk(this.node(id).node, (n) => (inside = inside || n.id === targetId));
    if (inside) return; // not into itself
    const found = this.detach(id);
    if (!found) return;
    this.add(found.node, targetId, where);
  }

  // Change what kind of composite a node is (sequence <-> concurrency <-> state graph).
  setKind(id, kind) {
    const { node } = this.node(id);
    node.type = kind;
    for (const c of node.children) {
      if (kind === "state_graph") c.state = c.state || freeStateName(node);
      else delete c.state;
      if (kind !== "concurrency") c.priority = 0;
    }
    if (kind !== "state_graph") node.transitions = [];
    this.changed();
  }

  setErrors(errors) {
    this.errors = errors;
    this.changed("errors");
  }
}
