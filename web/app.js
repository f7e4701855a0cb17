// The workbench page: builds the views and wires them to the server's public REST and
// WebSocket API (all calls are in api.js).

import { ApiError, auth, openStream, skills, system } from "./api.js";
import { $, fmt } from "./dom.js";
import { Editor } from "./editor.js";
import { PropertiesForm } from "./forms.js";
import { Library } from "./library.js";
import { forceTarget, LivePlots } from "./live.js";
import { IdentificationPanel } from "./identification.js";
import { Palette } from "./palette.js";
import { RunPanel } from "./runpanel.js";
import { RunsPage } from "./runs.js";
import { Storage } from "./storage.js";
import { SweepsView } from "./sweeps.js";
import { SynthesisPanel } from "./synthesis.js";
import { TreeView } from "./tree.js";

let messageTimer = null;
function message(text, kind = "info") {
  const box = $("message");
  box.textContent = text;
  box.dataset.kind = kind;
  clearTimeout(messageTimer);
  if (kind !== "error") messageTimer = setTimeout(() => (box.textContent = ""), 6000);
}

// The login dialog: shown when the server refuses the token (401), resolved on submit.
function askToken(reason) {
  const dialog = $("login");
  $("login-message").textContent = reason;
  return new Promise((resolve) => {
    $("login-form").onsubmit = () => {
      auth.set($("login-token").value.trim());
      $("login-token").value = "";
      resolve();
    };
    if (!dialog.open) dialog.showModal();
  });
}

async function authorizedStatus() {
  for (;;) {
    try {
      return await system.status();
    } catch (err) {
      if (!(err instanceof ApiError) || err.status !== 401) throw err;
      const had = auth.token();
      auth.set(null);
      await askToken(had ? "The token was not accepted (wrong, revoked or expired). Paste a valid token, or open the login address taskbench serve printed." : "This server needs an access token. Open the login address that taskbench serve printed, or paste the token here.");
    }
  }
}

function showViewer(status) {
  if (status.viewer_url) {
    const url = new URL(status.viewer_url);
    url.hostname = window.location.hostname;
    $("viewer").src = url.toString();
  } else {
    $("viewer").hidden = true;
    $("viewer-off").hidden = false;
  }
}

function tabs(selector, attribute, onShow = () => {}) {
  const buttons = [...document.querySelectorAll(selector)];
  for (const b of buttons) {
    b.addEventListener("click", () => {
      for (const other of buttons) other.setAttribute("aria-selected", String(other === b));
      onShow(b.dataset[attribute]);
    });
  }
}

async function main() {
  auth.adoptUrlToken();
  const status = await authorizedStatus();
  $("robot").textContent = `${status.robot_name} · ${status.control_rate_hz} Hz`;
  $("logout").hidden = !auth.token();
  $("logout").addEventListener("click", () => {
    auth.set(null);
    window.location.reload();
  });
  auth.onUnauthorized(() => askToken("The server refused the token; log in again.").then(() => window.location.reload()));
  showViewer(status);

  const resolved = await skills.list();
  const library = new Library(resolved, new Set(resolved.filter((s) => s.builtin !== false).map((s) => s.name)));
  const editor = new Editor();
  const palette = new Palette($("palette"), (payload) => editor.add(payload));
  const tree = new TreeView($("tree"), editor, library);
  const form = new PropertiesForm($("properties"), editor, library);
  const refreshPalette = () => palette.setGroups(library.groups());
  const reloadLibrary = async () => {
    const fresh = await skills.list();
    library.skills = new Map(fresh.map((s) => [s.name, s]));
    refreshPalette();
  };

  const live = new LivePlots((path) => {
    const id = runPanel.nodeAt(path);
    return id ? forceTarget(editor.node(id).node, library) : null;
  });
  const runPanel = new RunPanel({
    editor, library, tree, onMessage: message,
    onRunStarted: () => live.clear(),
  });
  const storage = new Storage({ editor, library, runPanel, message, reloadLibrary });
  const synthesis = new SynthesisPanel(message);
  const identification = new IdentificationPanel(message, (ident) => synthesis.setIdentification(ident));
  const sweepsView = new SweepsView(message);
  const runsPage = new RunsPage(message);

  const name = $("program-name");
  const timeout = $("program-timeout");
  name.addEventListener("input", () => (editor.meta.name = name.value));
  timeout.addEventListener("input", () => (editor.meta.timeout = timeout.value === "" ? undefined : Number(timeout.value)));
  editor.subscribe((what) => {
    if (what === "tree") {
      name.value = editor.meta.name;
      timeout.value = editor.meta.timeout ?? "";
      library.setLocal(editor.meta.localSkills);
      refreshPalette();
    }
    tree.render();
    if (what !== "values") form.render();
    const general = editor.errors.get("program") || [];
    $("program-errors").hidden = !general.length;
    $("program-errors").textContent = general.map((e) => e.msg).join("; ");
  });
  editor.changed();
  editor.select(editor.root.id);

  tabs(".tabs [role=tab]", "view", (view) => {
    document.body.dataset.view = view;
    $("view-workbench").hidden = view !== "workbench";
    $("view-runs").hidden = view !== "runs";
    $("view-sweeps").hidden = view !== "sweeps";
    if (view === "runs") runsPage.load();
    if (view === "sweeps") sweepsView.load();
  });
  tabs(".subtabs [role=tab]", "panel", (panel) => {
    for (const p of document.querySelectorAll(".monitor .panel")) p.hidden = p.dataset.panel !== panel;
  });

  await runPanel.loadCell();
  await storage.refreshList();
  await identification.load();
  let opened = false;
  openStream({
    rate: 30,
    onState: (state) => {
      $("connection").dataset.state = state;
      $("connection").textContent = state === "open" ? "live" : "stream offline";
      if (state === "open") opened = true;
      else if (!opened) system.status().catch(() => {}); // a refused socket: let a 401 show the login
    },
    onFrame: (frame) => {
      const type = frame.type || "sample";
      if (type === "sample") {
        $("clock").textContent = `t = ${fmt(frame.t, 2)} s`;
        live.onFrame(frame);
        runPanel.onFrame(frame);
      } else if (type === "events") runPanel.onEvent(frame);
      else if (type === "identification") identification.onFrame(frame);
      else if (type === "synthesis") synthesis.onFrame(frame);
      else if (type === "sweep") sweepsView.onFrame(frame);
    },
  });
  document.body.dataset.ready = "true";
}

main().catch((err) => {
  message(`The workbench could not start: ${err.message || err}`, "error");
  console.error(err);
});
