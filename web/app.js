// The workbench page: it talks only to the public REST and WebSocket API.
"use strict";
const api = (path) => `/api/v1${path}`;
const $ = (id) => document.getElementById(id);
let currentRun = null;

// The login address (http://host:port/?token=...) hands the page its API token; it is kept
// in this browser's local storage and removed from the address bar.
const TOKEN_KEY = "taskbench-token";
(() => {
  const url = new URL(window.location.href);
  const given = url.searchParams.get("token");
  if (given) {
    localStorage.setItem(TOKEN_KEY, given);
    url.searchParams.delete("token");
    history.replaceState(null, "", url.toString());
  }
})();
const token = () => localStorage.getItem(TOKEN_KEY) || "";

async function fetchApi(path, options = {}) {
  const headers = { ...(options.headers || {}), Authorization: `Bearer ${token()}` };
  const response = await fetch(api(path), { ...options, headers });
  if (response.status === 401) {
    $("form-error").textContent = "not logged in: open the login address taskbench serve printed";
  }
  return response;
}

async function loadStatus() {
  const status = await (await fetchApi("/status")).json();
  $("robot").textContent = `${status.robot_name} · ${status.control_rate_hz} Hz`;
  if (status.viewer_url) {
    const url = new URL(status.viewer_url);
    url.hostname = window.location.hostname;
    $("viewer").src = url.toString();
  } else {
    $("viewer").hidden = true;
    $("viewer-off").hidden = false;
  }
}

function fieldInput(loc) {
  // Maps an error location (body.program.target.position) to the inputs that set it.
  const path = loc.slice(1).join(".");
  const map = {
    "program.target.position": ["x", "y", "z"],
    "program.target.rpy": ["roll", "pitch", "yaw"],
    "program.max_speed": ["max_speed"],
  };
  const key = Object.keys(map).find((k) => path.startsWith(k));
  return key ? map[key] : [];
}

$("move").addEventListener("submit", async (event) => {
  event.preventDefault();
  const form = new FormData(event.target);
  const num = (k) => Number(form.get(k));
  const rad = (k) => (num(k) * Math.PI) / 180;
  document.querySelectorAll("input.invalid").forEach((el) => el.classList.remove("invalid"));
  $("form-error").textContent = "";
  const body = {
    program: {
      kind: "move_to",
      target: { position: [num("x"), num("y"), num("z")], rpy: [rad("roll"), rad("pitch"), rad("yaw")] },
      max_speed: num("max_speed"),
    },
  };
  const response = await fetchApi("/runs", {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body),
  });
  const data = await response.json();
  if (!response.ok) {
    const errors = Array.isArray(data.detail) ? data.detail : [{ loc: [], msg: String(data.detail) }];
    $("form-error").textContent = errors.map((e) => `${e.loc.slice(1).join(".")}: ${e.msg}`).join("; ");
    errors.forEach((e) => fieldInput(e.loc).forEach((name) => event.target.elements[name].classList.add("invalid")));
    return;
  }
  currentRun = data.id;
  $("run-id").textContent = data.id;
  $("run-status").textContent = data.status;
});

async function pollRun() {
  if (currentRun) {
    const run = await (await fetchApi(`/runs/${currentRun}`)).json();
    $("run-status").textContent = run.reason ? `${run.status}: ${run.reason}` : run.status;
    if (["succeeded", "failed", "stopped"].includes(run.status)) currentRun = null;
  }
  setTimeout(pollRun, 250);
}

function connect() {
  const scheme = window.location.protocol === "https:" ? "wss" : "ws";
  const url = `${scheme}://${window.location.host}${api("/stream")}?rate=20&topics=tool,wrench`;
  const ws = new WebSocket(url, ["bearer", token()]);
  const fmt = (v) => v.map((x) => x.toFixed(3)).join("  ");
  ws.onmessage = (msg) => {
    const f = JSON.parse(msg.data);
    if (f.type !== "sample") return;
    $("clock").textContent = `t = ${f.t.toFixed(2)} s`;
    $("tcp").textContent = fmt(f.tcp.position);
    $("force").textContent = fmt(f.wrench.slice(0, 3));
    $("torque").textContent = fmt(f.wrench.slice(3));
  };
  ws.onclose = () => setTimeout(connect, 1000);
}

loadStatus();
pollRun();
connect();
