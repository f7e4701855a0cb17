// The program being edited, as a tree of nodes, and its conversion to and from the program
// document the server runs (kind "program": a root skill use plus the program's own skills).
//
// A node is either a use of a skill ({type: "skill", skill, values, priority}) or a composite
// built in the editor ({type: "sequence" | "concurrency" | "state_graph", name, children,
// monitors, ends_on, fails_on, transitions}); composites become the program's own skill
// prototypes. Children of a state graph carry their state name in `state`.

export const COMPOSITES = ["sequence", "concurrency", "state_graph"];
export const COMPOSITE_LABEL = { sequence: "Sequence", concurrency: "Concurrency", state_graph: "State graph" };
const NAME = /^[a-z][a-z0-9_]*$/;

let counter = 0;
export const newId = () => `n${++counter}`;

export function skillNode(skill, values = {}) {
  return { id: newId(), type: "skill", skill, values: { ...values }, priority: 0 };
}

export function compositeNode(kind, children = []) {
  const node = { id: newId(), type: kind, name: "", priority: 0, children, monitors: [], ends_on: [], fails_on: [], transitions: [] };
  if (kind === "state_graph") children.forEach((c, i) => (c.state = c.state || `state_${i + 1}`));
  return node;
}

export const isComposite = (node) => COMPOSITES.includes(node.type);

export function walk(node, fn, parent = null) {
  fn(node, parent);
  if (isComposite(node)) node.children.forEach((c) => walk(c, fn, node));
}

export function find(root, id) {
  let found = null;
  walk(root, (n, parent) => {
    if (n.id === id) found = { node: n, parent };
  });
  return found;
}

export function clone(node) {
  const copy = JSON.parse(JSON.stringify(node));
  walk(copy, (n) => (n.id = newId()));
  if (isComposite(copy)) copy.name = "";
  return copy;
}

// A new state name for a state graph: state_1, state_2, ... not yet taken.
export function freeStateName(graph, base = "state") {
  const taken = new Set(graph.children.map((c) => c.state));
  for (let i = 1; ; i++) if (!taken.has(`${base}_${i}`)) return `${base}_${i}`;
}

function slug(text) {
  const s = String(text || "").toLowerCase().replace(/[^a-z0-9_]+/g, "_").replace(/^[^a-z]+/, "");
  return s.slice(0, 60) || "program";
}

// The program document of `root`, and where each node lands in it: `plannerPath` (the
// path the server's checks report, "root.children[1]") and `prototype` (the index of a
// composite's own skill in `skills`).
export function toDocument(root, meta, taken) {
  const skills = [];
  const index = {}; // node id -> {path, prototype}
  const used = new Set([...taken, ...(meta.localSkills || []).map((s) => s.name)]);
  const base = slug(meta.name);
  const nameFor = (node) => {
    let name = NAME.test(node.name || "") ? node.name : `${base}_${node.type}`;
    for (let i = 2; used.has(name); i++) name = `${NAME.test(node.name || "") ? node.name : base + "_" + node.type}_${i}`;
    used.add(name);
    return name;
  };
  const ref = (node, path) => {
    index[node.id] = { path };
    const out = { skill: node.type === "skill" ? node.skill : build(node, path) };
    if (node.priority) out.priority = node.priority;
    if (node.type === "skill" && Object.keys(node.values).length) out.values = { ...node.values };
    return out;
  };
  const build = (node, path) => {
    const name = nameFor(node);
    const slot = skills.length;
    skills.push(null); // keeps parents before children, in the order of the tree
    const proto = { name, kind: node.type };
    if (node.type === "state_graph") {
      proto.states = {};
      node.children.forEach((c) => (proto.states[c.state] = ref(c, `${path}.states.${c.state}`)));
      proto.initial = node.children.length ? node.children[0].state : "";
      proto.transitions = node.transitions.map((t) => ({ source: t.source, event: t.event, target: t.target }));
    } else {
      proto.children = node.children.map((c, i) => ref(c, `${path}.children[${i}]`));
    }
    if (node.monitors.length) proto.monitors = node.monitors.map(cleanMonitor);
    if (node.ends_on.length) proto.ends_on = [...node.ends_on];
    if (node.fails_on.length) proto.fails_on = [...node.fails_on];
    skills[slot] = proto;
    index[node.id].prototype = slot;
    return name;
  };
  const rootRef = ref(root, "root");
  const doc = { kind: "program", name: meta.name, root: rootRef, skills: [...skills, ...(meta.localSkills || [])] };
  if (meta.description) doc.description = meta.description;
  if (meta.timeout) doc.timeout = meta.timeout;
  return { doc, index };
}

function cleanMonitor(m) {
  const out = {};
  for (const [k, v] of Object.entries(m)) if (v !== "" && v !== null && v !== undefined) out[k] = v;
  return out;
}

// The editor tree of a program document. Composites the program defines once, without
// parameters of their own, become editable nodes; its other own skills are kept as they are
// (`localSkills`) and used like library skills.
export function fromDocument(doc) {
  if (!doc || doc.kind !== "program" || !doc.root) throw new Error("not a program document (kind: program with a root)");
  const own = new Map((doc.skills || []).map((s) => [s.name, s]));
  const uses = new Map();
  const count = (r) => uses.set(r.skill, (uses.get(r.skill) || 0) + 1);
  count(doc.root);
  for (const s of own.values()) {
    (s.children || []).forEach(count);
    Object.values(s.states || {}).forEach(count);
  }
  const expandable = (name) => {
    const s = own.get(name);
    return s && COMPOSITES.includes(s.kind) && !s.prototype && !Object.keys(s.parameters || {}).length && !Object.keys(s.values || {}).length && uses.get(name) === 1;
  };
  const expanded = new Set();
  const node = (r) => {
    if (!expandable(r.skill)) return { ...skillNode(r.skill, r.values || {}), priority: r.priority || 0 };
    const s = own.get(r.skill);
    expanded.add(s.name);
    let children;
    if (s.kind === "state_graph") {
      const states = Object.entries(s.states || {});
      states.sort(([a], [b]) => (a === s.initial ? -1 : b === s.initial ? 1 : 0));
      children = states.map(([state, child]) => ({ ...node(child), state }));
    } else {
      children = (s.children || []).map(node);
    }
    const n = compositeNode(s.kind, children);
    Object.assign(n, {
      name: s.name,
      priority: r.priority || 0,
      description: s.description || "",
      monitors: (s.monitors || []).map((m) => ({ ...m })),
      ends_on: [...(s.ends_on || [])],
      fails_on: [...(s.fails_on || [])],
      transitions: (s.transitions || []).map((t) => ({ ...t })),
    });
    return n;
  };
  const root = node(doc.root);
  const localSkills = (doc.skills || []).filter((s) => !expanded.has(s.name));
  return { root, meta: { name: doc.name, description: doc.description || "", timeout: doc.timeout, localSkills } };
}

// Where a server error points: {nodeId, field, msg} for an error location such as
// ["body", "program", "root", "children", 1, "values", "force"] (the server's checks) or
// ["body", "program", "program", "skills", 0, "children", 1, "priority"] (the schema's).
export function locate(loc, index) {
  let parts = [...loc];
  while (parts.length && ["body", "program", "move_to"].includes(parts[0])) parts.shift();
  if (!parts.length) return { nodeId: null, field: null };
  const byPath = new Map(Object.entries(index).map(([id, where]) => [where.path, id]));
  let nodeId;
  if (parts[0] === "root") {
    let path = "root";
    nodeId = byPath.get(path);
    parts.shift();
    while (parts.length >= 2 && (parts[0] === "children" || parts[0] === "states")) {
      const next = parts[0] === "children" ? `${path}.children[${parts[1]}]` : `${path}.states.${parts[1]}`;
      if (!byPath.has(next)) break; // inside a library composite: the error belongs to its use
      path = next;
      nodeId = byPath.get(path);
      parts = parts.slice(2);
    }
  } else if (parts[0] === "skills" && typeof parts[1] === "number") {
    const slot = parts[1];
    nodeId = Object.keys(index).find((id) => index[id].prototype === slot) ?? null;
    parts = parts.slice(2);
    if (nodeId && parts.length >= 2 && (parts[0] === "children" || parts[0] === "states")) {
      const base = index[nodeId].path;
      const next = parts[0] === "children" ? `${base}.children[${parts[1]}]` : `${base}.states.${parts[1]}`;
      if (byPath.has(next)) {
        nodeId = byPath.get(next);
        parts = parts.slice(2);
      }
    }
    if (!nodeId) return { nodeId: null, field: `skills.${slot}` };
  } else {
    return { nodeId: null, field: parts.join(".") }; // a field of the program itself: name, timeout
  }
  let field = null; // deeper inside a library composite: about the use as a whole
  if (parts[0] === "values" && parts.length >= 2) field = String(parts[1]);
  else if (parts.length && parts[0] !== "children" && parts[0] !== "states") field = String(parts[0]);
  return { nodeId: nodeId ?? null, field };
}
