// Every HTTP and WebSocket call of the workbench, in one place: the page's contract with the
// server's public API (/api/v1, described by /openapi.json).

const BASE = "/api/v1";
const TOKEN_KEY = "taskbench.token";

export class ApiError extends Error {
  constructor(status, detail) {
    super(typeof detail === "string" ? detail : `HTTP ${status}`);
    this.status = status;
    this.detail = detail; // a string, or FastAPI's list of {loc, msg, type}
  }

  // Field errors as [{loc, msg}], also for a plain-string detail (loc empty).
  get fieldErrors() {
    if (Array.isArray(this.detail)) return this.detail.map((e) => ({ loc: e.loc || [], msg: e.msg }));
    return [{ loc: [], msg: this.message }];
  }
}

const listeners = { unauthorized: [] };

export const auth = {
  token: () => sessionStorage.getItem(TOKEN_KEY),
  // A ?token= in the address bar is taken once and removed from it (and from the history).
  adoptUrlToken() {
    const url = new URL(window.location.href);
    const token = url.searchParams.get("token");
    if (token) {
      sessionStorage.setItem(TOKEN_KEY, token);
      url.searchParams.delete("token");
      history.replaceState(null, "", url.pathname + url.search + url.hash);
    }
    return token;
  },
  set(token) {
    if (token) sessionStorage.setItem(TOKEN_KEY, token);
    else sessionStorage.removeItem(TOKEN_KEY);
  },
  onUnauthorized(fn) {
    listeners.unauthorized.push(fn);
  },
};

function authHeaders() {
  const token = auth.token();
  return token ? { Authorization: `Bearer ${token}` } : {};
}

async function request(method, path, body) {
  const headers = authHeaders();
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(BASE + path, {
    method,
    headers,
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await response.text();
  let data = null;
  try {
    data = text ? JSON.parse(text) : null;
  } catch {
    data = text;
  }
  if (!response.ok) {
    if (response.status === 401) listeners.unauthorized.forEach((fn) => fn());
    const detail = data && typeof data === "object" && "detail" in data ? data.detail : data;
    throw new ApiError(response.status, detail || response.statusText);
  }
  return data;
}

const get = (path) => request("GET", path);
const post = (path, body) => request("POST", path, body ?? {});
const put = (path, body) => request("PUT", path, body);
const q = encodeURIComponent;

// The statuses a run ends in (RunStatus of controlcore/runtime/run.py that are final).
export const RUN_FINAL = ["succeeded", "failed", "stopped", "faulted", "interrupted"];

export const system = {
  status: () => get("/status"),
  estop: () => post("/estop"),
  estopReset: () => post("/estop/reset"),
};

export const skills = {
  list: () => get("/skills"),
  createPrototype: (prototype) => post("/skills", prototype),
};

export const programs = {
  list: () => get("/programs"),
  get: (name) => get(`/programs/${q(name)}`),
  save: (name, document) => put(`/programs/${q(name)}`, document),
  validate: (runRequest) => post("/programs/validate", runRequest), // {valid, errors}
};

export const cell = {
  get: () => get("/cell"),
  put: (config) => put("/cell", config),
};

export const runs = {
  start: (program) => post("/runs", { program }),
  list: () => get("/runs"),
  get: (id) => get(`/runs/${q(id)}`),
  stop: (id) => post(`/runs/${q(id)}/stop`),
  quality: (id) => get(`/runs/${q(id)}/quality`),
  // The recording file (csv or mcap) as a Blob: fetched with the token header, since a plain
  // link cannot send it.
  recordingFile: (id, ext) => requestBody(`/runs/${q(id)}/recording.${ext}`, (r) => r.blob()),
  recording: (id) => requestBody(`/runs/${q(id)}/recording.csv`, (r) => r.text()),
};

async function requestBody(path, read) {
  const response = await fetch(BASE + path, { headers: authHeaders() });
  if (!response.ok) {
    if (response.status === 401) listeners.unauthorized.forEach((fn) => fn());
    throw new ApiError(response.status, response.statusText);
  }
  return read(response);
}

export const identifications = {
  list: () => get("/identifications"),
  get: (id, history = false) => get(`/identifications/${q(id)}${history ? "?history=true" : ""}`),
  start: (body) => post("/identifications", body), // {model, axis, watch, pairs, reals, ...}
  stop: (id) => post(`/identifications/${q(id)}/stop`),
};

export const syntheses = {
  get: (id) => get(`/syntheses/${q(id)}`), // with `result` once succeeded
  start: (body) => post("/syntheses", body), // {identification | model, u_max, x0_box, rho, theta_max}
  cancel: (id) => post(`/syntheses/${q(id)}/cancel`),
  apply: (id, name) => post(`/syntheses/${q(id)}/apply`, { name }),
};

export const sweeps = {
  list: () => get("/sweeps"), // progress of every sweep of the server, oldest first
  start: (spec) => post("/sweeps", spec), // a sweep document (kind: sweep)
  get: (id) => get(`/sweeps/${q(id)}`),
  cancel: (id) => post(`/sweeps/${q(id)}/cancel`),
  report: (id, metric) => get(`/sweeps/${q(id)}/report?metric=${q(metric)}`),
};

export const STREAM_TOPICS = [
  "joints", "tool", "wrench", "constraints", "band", "monitors", "identification", "synthesis",
  "sweep", "events",
];

// The live stream: calls onFrame(frame) per JSON frame, onState("open" | "closed") on changes,
// and reconnects after a drop. Returns a function that closes it for good.
export function openStream({ rate = 20, onFrame, onState }) {
  let socket = null;
  let closed = false;
  let retry = null;
  const connect = () => {
    const scheme = window.location.protocol === "https:" ? "wss" : "ws";
    const params = new URLSearchParams({ rate: String(rate), topics: STREAM_TOPICS.join(",") });
    const token = auth.token();
    if (token) params.set("token", token);
    socket = new WebSocket(`${scheme}://${window.location.host}${BASE}/stream?${params}`);
    socket.onopen = () => onState("open");
    socket.onmessage = (message) => onFrame(JSON.parse(message.data));
    socket.onclose = (event) => {
      onState("closed");
      if (event.code === 4401 || event.code === 1008) listeners.unauthorized.forEach((fn) => fn());
      if (!closed) retry = setTimeout(connect, 1000);
    };
  };
  connect();
  return () => {
    closed = true;
    clearTimeout(retry);
    if (socket) socket.close();
  };
}
