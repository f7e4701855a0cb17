// Keeping programs: save on the server (as a stored program or as a new skill prototype),
// open a stored one, import and export YAML files.

import { ApiError, programs, skills } from "./api.js";
import { $, el } from "./dom.js";
import { fromDocument, isComposite, toDocument } from "./program.js";
import { dump, load } from "./vendor/js-yaml.mjs";

export class Storage {
  constructor({ editor, library, runPanel, message, reloadLibrary }) {
    Object.assign(this, { editor, library, runPanel, message, reloadLibrary });
    $("program-save").addEventListener("click", () => this.save());
    $("program-prototype").addEventListener("click", () => this.saveAsPrototype());
    $("program-export").addEventListener("click", () => this.exportYaml());
    $("program-import").addEventListener("change", (e) => this.importYaml(e.target));
    $("program-new").addEventListener("click", () => this.editor.reset(...this.blank()));
    $("program-open").addEventListener("change", (e) => this.open(e.target.value));
  }

  blank() {
    const { root, meta } = fromDocument({ kind: "program", name: "new program", root: { skill: "new_program_sequence" }, skills: [{ name: "new_program_sequence", kind: "sequence", children: [] }] });
    root.name = "";
    return [root, meta];
  }

  async refreshList() {
    try {
      const list = await programs.list();
      const option = (p) => el("option", { value: p.name }, p.builtin ? `${p.name} (example)` : p.name);
      $("program-open").replaceChildren(el("option", { value: "" }, "Open stored program…"), ...list.map(option));
    } catch (err) {
      this.message(`Stored programs: ${err.message}`, "error");
    }
  }

  async open(name) {
    if (!name) return;
    try {
      const stored = await programs.get(name);
      this.load(stored.program);
    } catch (err) {
      this.message(`Cannot open ${name}: ${err.message}`, "error");
    }
    $("program-open").value = "";
  }

  load(doc) {
    const { root, meta } = fromDocument(doc);
    this.library.setLocal(meta.localSkills);
    this.editor.reset(root, meta);
    this.message(`Loaded “${meta.name}”`, "ok");
  }

  async save() {
    const name = this.editor.meta.name.trim();
    if (!name) return this.message("Give the program a name before saving", "error");
    const { doc, index } = toDocument(this.editor.root, this.editor.meta, this.library.names());
    try {
      await programs.save(name, doc);
      this.editor.setErrors(new Map());
      this.message(`Saved “${name}”`, "ok");
      document.body.dataset.saved = name;
      await this.refreshList();
    } catch (err) {
      if (err instanceof ApiError && err.status === 422) this.runPanel.showErrors(err, index);
      else this.message(`Not saved: ${err.message}`, "error");
    }
  }

  // The selected node as a new library skill: a skill use becomes a clone with its values,
  // a structure becomes a composite (its nested structures stored first, under derived names).
  async saveAsPrototype() {
    const found = this.editor.node(this.editor.selected);
    const name = (prompt("Name of the new skill (lower case, digits, _):", found.node.name || "") || "").trim();
    if (!name) return;
    let prototypes;
    if (isComposite(found.node)) {
      const { doc } = toDocument({ ...found.node, name }, { name, localSkills: [] }, this.library.names());
      prototypes = [...doc.skills].reverse(); // children before the composites using them
    } else {
      prototypes = [{ name, prototype: found.node.skill, values: { ...found.node.values } }];
    }
    try {
      for (const p of prototypes) await skills.createPrototype(p);
      await this.reloadLibrary();
      this.message(`Skill “${name}” added to the library`, "ok");
    } catch (err) {
      this.message(`Not stored: ${err instanceof ApiError ? err.fieldErrors.map((e) => `${e.loc.slice(1).join(".")}: ${e.msg}`).join("; ") : err.message}`, "error");
    }
  }

  exportYaml() {
    const { doc } = toDocument(this.editor.root, this.editor.meta, this.library.names());
    const text = `# ${doc.name}\n${dump(doc, { lineWidth: 100 })}`;
    const link = el("a", { href: URL.createObjectURL(new Blob([text], { type: "application/yaml" })), download: `${doc.name.replace(/[^a-zA-Z0-9_-]+/g, "_")}.yaml` });
    document.body.append(link);
    link.click();
    link.remove();
    this.message(`Exported “${doc.name}”`, "ok");
  }

  async importYaml(inputEl) {
    const file = inputEl.files[0];
    if (!file) return;
    try {
      this.load(load(await file.text()));
    } catch (err) {
      this.message(`Cannot import ${file.name}: ${err.message}`, "error");
    }
    inputEl.value = "";
  }
}
