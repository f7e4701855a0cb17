// The skills a program can use: the server's library (elementary, composites, user
// prototypes) and the program's own skills, with their parameter specs resolved.

import { COMPOSITES } from "./program.js";

export const VISIBILITY_ORDER = { required: 0, basic: 1, expert: 2 };

export class Library {
  constructor(resolved, builtIn) {
    this.skills = new Map(resolved.map((s) => [s.name, s]));
    this.builtIn = builtIn; // names shipped with the server's library (the rest: user prototypes)
    this.local = new Map();
  }

  setLocal(prototypes) {
    this.local = new Map((prototypes || []).map((p) => [p.name, p]));
  }

  names() {
    return [...this.skills.keys(), ...this.local.keys()];
  }

  // {name, kind, description, parameters, values, chain} of a library or program skill, or
  // null for an unknown name.
  resolve(name, depth = 0) {
    if (this.skills.has(name)) return this.skills.get(name);
    const own = this.local.get(name);
    if (!own || depth > 32) return null;
    const base = own.prototype ? this.resolve(own.prototype, depth + 1) : null;
    const parameters = { ...(base ? base.parameters : {}), ...(own.parameters || {}) };
    const values = { ...(base ? base.values : {}) };
    for (const [k, spec] of Object.entries(own.parameters || {})) if (spec.default != null) values[k] = spec.default;
    Object.assign(values, own.values || {});
    return {
      name,
      kind: own.kind || (base ? base.kind : "?"),
      description: own.description || (base ? base.description : ""),
      parameters,
      values,
      chain: [name, ...(base ? base.chain : [])],
      monitors: own.monitors || (base ? base.monitors : []),
    };
  }

  // Palette groups in display order: [{title, items: [{name, kind, description}]}].
  groups() {
    const elementary = [];
    const composite = [];
    const user = [];
    for (const s of this.skills.values()) {
      const item = { name: s.name, kind: s.kind, description: s.description };
      if (!this.builtIn.has(s.name)) user.push(item);
      else if (COMPOSITES.includes(s.kind)) composite.push(item);
      else elementary.push(item);
    }
    const local = [...this.local.keys()].map((name) => {
      const s = this.resolve(name);
      return { name, kind: s.kind, description: s.description };
    });
    return [
      { title: "Elementary skills", items: elementary },
      { title: "Composite skills", items: composite },
      { title: "My prototypes", items: user },
      { title: "This program's skills", items: local },
    ].filter((g) => g.items.length);
  }
}

// Parameter specs of a skill in form order: required, basic, expert; then by name.
export function orderedParameters(skill) {
  return Object.entries(skill.parameters || {}).sort(
    ([a, sa], [b, sb]) => VISIBILITY_ORDER[sa.visibility || "basic"] - VISIBILITY_ORDER[sb.visibility || "basic"] || a.localeCompare(b),
  );
}
