"use strict";
// the token: from the address the server printed (which also sets it as a same-site cookie), or given here
const token = new URLSearchParams(location.search).get("token") || sessionStorage.getItem("uavta-token");
if (token) sessionStorage.setItem("uavta-token", token);
const auth = token ? { "Authorization": "Bearer " + token } : {};
function askForToken() { document.getElementById("auth").hidden = false; }
document.getElementById("tokenUse").addEventListener("click", () => {
  sessionStorage.setItem("uavta-token", document.getElementById("tokenInput").value.trim());
  location.search = "?token=" + encodeURIComponent(document.getElementById("tokenInput").value.trim());
});
const colors = ["#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"];
const svg = document.getElementById("map");
const NS = "http://www.w3.org/2000/svg";
let world = null, fleetIndex = {}, draft = [], dragStart = null;
const tracks = {};
const fieldsOf = {
  mapping: [["rez", 0.2]], search: [["rez", 0.2], ["start in s", 30]],
  measurement: [["spacing", 100], ["height", 50], ["duration", 8]],
  patrol: [["height", 100], ["period", 60]], tracking: [["vMin", 10], ["vMax", 15], ["deadline in s", 40]]
};
function api(path, opts) {
  return fetch(path, Object.assign({ headers: Object.assign({ "Content-Type": "application/json" }, auth) }, opts || {}))
    .then(r => { if (r.status === 401 || r.status === 403) askForToken(); return r; });
}
function el(tag, attrs, parent) { const e = document.createElementNS(NS, tag); for (const k in attrs) e.setAttribute(k, attrs[k]); if (parent) parent.appendChild(e); return e; }
function sx(x) { return (x - world.xMin) / (world.xMax - world.xMin) * svg.clientWidth; }
function sy(y) { const s = svg.clientWidth / (world.xMax - world.xMin); return (world.yMax - y) * s; }
function wx(px) { return world.xMin + px / svg.clientWidth * (world.xMax - world.xMin); }
function wy(py) { const s = svg.clientWidth / (world.xMax - world.xMin); return world.yMax - py / s; }
function pts(list) { return list.map(p => sx(p[0]) + "," + sy(p[1])).join(" "); }
function showFields() {
  document.getElementById("shapeRow").style.display = areaKind() ? "" : "none";
  const f = document.getElementById("fields"); f.innerHTML = "";
  for (const [name, v] of fieldsOf[document.getElementById("kind").value]) {
    const d = document.createElement("div");
    d.innerHTML = "<label>" + name + "</label><input data-name='" + name + "' value='" + v + "'>";
    f.appendChild(d);
  }
  draft = []; drawDraft();
}
// a field that is not a number is named before anything is sent ("rez: not a number"), not sent as null
let notNumbers = [];
function num(name, optional) {
  const v = document.querySelector("#fields input[data-name='" + name + "']").value.trim();
  if (optional && v === "") return 0;
  const x = Number(v);
  if (v === "" || !Number.isFinite(x)) notNumbers.push(name + ": not a number (" + JSON.stringify(v) + ")");
  return x;
}
function drawDraft() {
  const g = document.getElementById("draft"); g.innerHTML = "";
  if (draft.length === 0) return;
  const kind = document.getElementById("kind").value;
  if (kind === "tracking") el("circle", { cx: sx(draft[0][0]), cy: sy(draft[0][1]), r: 6, fill: "none", stroke: "#000" }, g);
  else el("polyline", { points: pts(kind === "patrol" ? draft : draft.concat([draft[0]])), fill: kind === "patrol" ? "none" : "rgba(0,0,0,0.08)", stroke: "#000", "stroke-dasharray": "4 3" }, g);
}
function rect(a, b) { return [[a[0], a[1]], [b[0], a[1]], [b[0], b[1]], [a[0], b[1]]]; }
function areaKind() { return ["mapping", "search", "measurement"].includes(document.getElementById("kind").value); }
svg.addEventListener("mousedown", ev => {
  if (!world) return;
  const p = [wx(ev.offsetX), wy(ev.offsetY)];
  const kind = document.getElementById("kind").value;
  if (kind === "patrol" || areaKind() && document.getElementById("shape").value === "poly") { draft.push(p); drawDraft(); }
  else if (kind === "tracking") { draft = [p]; drawDraft(); }
  else { dragStart = p; }
});
svg.addEventListener("mousemove", ev => { if (dragStart) { draft = rect(dragStart, [wx(ev.offsetX), wy(ev.offsetY)]); drawDraft(); } });
svg.addEventListener("mouseup", ev => { if (dragStart) { draft = rect(dragStart, [wx(ev.offsetX), wy(ev.offsetY)]); dragStart = null; drawDraft(); } });
document.getElementById("kind").addEventListener("change", showFields);
document.getElementById("shape").addEventListener("change", () => { draft = []; drawDraft(); });
document.getElementById("clear").addEventListener("click", () => { draft = []; drawDraft(); });
document.getElementById("add").addEventListener("click", async () => {
  const kind = document.getElementById("kind").value;
  const m = { type: kind };
  notNumbers = [];
  const r2 = v => Math.round(v * 100) / 100;
  const d = draft.map(p => [r2(p[0]), r2(p[1])]);
  if (kind === "mapping" || kind === "search" || kind === "measurement") m.area = d;
  if (kind === "mapping" || kind === "search") m.rez = num("rez");
  if (kind === "search") m.start = (world.now + num("start in s") * 1000);
  if (kind === "measurement") { m.spacing = num("spacing"); m.height = num("height"); m.duration = num("duration"); }
  if (kind === "patrol") { m.route = d; m.height = num("height"); m.period = num("period"); }
  if (kind === "tracking") {
    m.target = d[0]; m.vMin = num("vMin"); m.vMax = num("vMax");
    // reached within this many seconds from now (0 or empty: no deadline)
    if (num("deadline in s", true) > 0) m.deadline = Math.round(world.now + num("deadline in s", true) * 1000);
  }
  if (notNumbers.length) { document.getElementById("errors").textContent = notNumbers.join("\n"); return; }
  // optional: the mission's priority and its own stability weight (empty: the defaults)
  const q = new URLSearchParams();
  for (const k of ["priority", "stability"]) {
    const v = document.getElementById(k).value.trim();
    if (v !== "") q.set(k, v);
  }
  const res = await api("/api/missions" + (q.toString() ? "?" + q : ""), { method: "POST", body: JSON.stringify(m) });
  const body = await res.json();
  document.getElementById("errors").textContent = res.ok ? "" : body.errors.join("\n");
  if (res.ok) { draft = []; drawDraft(); refresh(); }
});
async function refresh() {
  const w = await api("/api/world");
  if (!w.ok) { askForToken(); return; }
  world = await w.json();
  document.getElementById("title").textContent = world.scenario;
  const [missions, zones, plan, fleet] = await Promise.all(["missions", "zones", "plan", "fleet"].map(async r => (await api("/api/" + r)).json()));
  const gw = document.getElementById("world"); gw.innerHTML = "";
  el("rect", { x: 0, y: 0, width: sx(world.xMax), height: sy(world.yMin), fill: "#fff", stroke: "#888" }, gw);
  const clip = document.getElementById("worldClipRect"); clip.setAttribute("width", sx(world.xMax)); clip.setAttribute("height", sy(world.yMin));
  drawTiles();
  const gz = document.getElementById("zones"); gz.innerHTML = "";
  for (const z of zones) {
    el("polygon", { points: pts(z.ring), fill: "url(#hatch)", stroke: "#c81e1e", "stroke-width": 2, opacity: z.active ? 1 : 0.3 }, gz);
  }
  const gm = document.getElementById("missions"); gm.innerHTML = "";
  const ml = document.getElementById("missionList"); ml.innerHTML = "";
  for (const m of missions) {
    const g = m.geometry;
    if (m.kind === "tracking") el("circle", { cx: sx(g[0][0]), cy: sy(g[0][1]), r: 7, fill: "none", stroke: "#555" }, gm);
    else el("polyline", { points: pts(m.kind === "patrol" ? g : g.concat([g[0]])), fill: m.kind === "patrol" ? "none" : "rgba(90,120,160,0.12)", stroke: "#557" }, gm);
    const li = document.createElement("li");
    li.textContent = m.id + " " + m.kind + " " + m.done + " / " + m.tasks;
    const b = document.createElement("button"); b.textContent = "end";
    b.onclick = async () => {
      // ending drops the mission's open tasks: asked first
      if (!confirm("End mission " + m.id + "? Its open tasks are dropped; this cannot be undone.")) return;
      await api("/api/missions/" + encodeURIComponent(m.id), { method: "DELETE" }); refresh();
    };
    li.appendChild(b); ml.appendChild(li);
  }
  fleet.forEach((v, i) => fleetIndex[v.id] = i);
  const gp = document.getElementById("plan"); gp.innerHTML = "";
  if (plan && plan.routes) {
    for (const v in plan.routes) {
      for (const e of plan.routes[v]) {
        if (e.type === "wait") continue;
        el("line", { x1: sx(e.from[0]), y1: sy(e.from[1]), x2: sx(e.to[0]), y2: sy(e.to[1]), stroke: colors[(fleetIndex[v] || 0) % colors.length], "stroke-dasharray": e.type === "move" ? "6 4" : "", "stroke-width": e.type === "task" ? 2.5 : 1.2, opacity: 0.8 }, gp);
      }
    }
  }
  drawTimeline(plan, fleet);
  drawFleet(fleet);
  const rp = await (await api("/api/replannings")).json();
  document.getElementById("replans").textContent = rp.slice(-12).reverse().map(r =>
    "#" + r.generation + " " + (r.at / 1000).toFixed(1) + " s " + r.backend + " " + r.variant + " " +
    (r.metric === null || isNaN(r.metric) ? "-" : Number(r.metric).toFixed(2)) + " " + r.planningMs + " ms" +
    (r.superseded ? " superseded" : r.applied ? "" : " not applied")).join("\n");
}
/** A scenario placed on the Earth shows its map under the world: tiles the browser fetches (nothing offline), drawn again when the map's width changes. */
let tileList = null, tilesWidth = -1;
async function drawTiles() {
  if (!world.tiles || tilesWidth === svg.clientWidth) return;
  tilesWidth = svg.clientWidth;
  if (tileList === null) tileList = await (await api("/api/tiles")).json();
  const g = document.getElementById("tiles"); g.innerHTML = "";
  for (const t of tileList) {
    el("image", { href: t.url, x: sx(t.west), y: sy(t.north), width: sx(t.east) - sx(t.west), height: sy(t.south) - sy(t.north),
      preserveAspectRatio: "none", opacity: 0.55, "data-tile": t.z + "/" + t.x + "/" + t.y }, g);
  }
  const a = document.getElementById("attribution");
  a.textContent = world.tiles.attribution; a.setAttribute("y", sy(world.yMin) - 6);
}
function drawFleet(fleet) {
  const gt = document.getElementById("tracks"); gt.innerHTML = "";
  fleet.forEach((v, i) => {
    const t = tracks[v.id] = tracks[v.id] || [];
    if (!v.out) { t.push([v.x, v.y]); if (t.length > 3000) t.shift(); }
    if (t.length > 1) el("polyline", { points: pts(t), fill: "none", stroke: colors[i % colors.length], "stroke-width": 1.4, opacity: 0.7 }, gt);
  });
  const gf = document.getElementById("fleet"); gf.innerHTML = "";
  const fl = document.getElementById("fleetList"); fl.innerHTML = "";
  fleet.forEach((v, i) => {
    const c = colors[i % colors.length];
    el("circle", { cx: sx(v.x), cy: sy(v.y), r: 6, fill: v.out ? "#999" : c, "data-vehicle": v.id }, gf);
    const t = el("text", { x: sx(v.x) + 8, y: sy(v.y) + 4, "font-size": 11 }, gf); t.textContent = v.id;
    const li = document.createElement("li");
    li.textContent = v.id + " " + v.type + (v.tracking ? " tracking " + v.tracking : "") + (v.out ? " — " + v.out : "") + " ";
    li.dataset.vehicle = v.id; li.dataset.state = v.state || "";
    const st = document.createElement("div"); st.className = "status";
    st.textContent = (v.state || "") + (v.task ? ", " + v.task : "") + (v.speed != null ? ", " + v.speed.toFixed(1) + " m/s" : "")
      + (v.enduranceLeft != null ? ", " + v.enduranceLeft.toFixed(0) + " s left (reserve " + v.reserve.toFixed(0) + " s)" : "")
      + (v.heardAgo != null ? ", heard " + v.heardAgo.toFixed(1) + " s ago" : "");
    // the way-points its last plan sent, as an autopilot mission (docs/autopilot.md)
    for (const f of ["plan", "waypoints"]) {
      const a = document.createElement("a");
      a.href = "/api/vehicles/" + encodeURIComponent(v.id) + "/mission?format=" + f + (token ? "&token=" + encodeURIComponent(token) : "");
      a.download = v.id + "." + f; a.textContent = "." + f; a.className = "mission"; a.style.marginLeft = "4px";
      li.appendChild(a);
    }
    li.appendChild(st);
    fl.appendChild(li);
  });
}
/** The plan being flown as bars per vehicle: tasks solid, moves light, waits left out; a line at now. */
function drawTimeline(plan, fleet) {
  const t = document.getElementById("timeline"); t.innerHTML = "";
  if (!plan || !plan.routes) return;
  const rows = fleet.map(v => v.id);
  const h = 14, w = 250, left = 60;
  t.setAttribute("height", rows.length * h + 16);
  let end = 1;
  for (const v in plan.routes) for (const e of plan.routes[v]) end = Math.max(end, e.start + e.duration);
  const x = s => left + s / end * w;
  rows.forEach((v, i) => {
    const label = el("text", { x: 0, y: i * h + 11, "font-size": 10 }, t); label.textContent = v;
    for (const e of plan.routes[v] || []) {
      if (e.type === "wait") continue;
      const r = el("rect", { x: x(e.start), y: i * h + 2, width: Math.max(1, x(e.start + e.duration) - x(e.start)), height: h - 4,
        fill: colors[i % colors.length], opacity: e.type === "task" ? 0.9 : 0.3 }, t);
      if (e.type === "task") { const ti = el("title", {}, r); ti.textContent = e.task; }
    }
  });
  const now = (world.now - plan.offsetMs) / 1000;
  if (now >= 0 && now <= end) el("line", { x1: x(now), y1: 0, x2: x(now), y2: rows.length * h, stroke: "#000" }, t);
  const lab = el("text", { x: left, y: rows.length * h + 12, "font-size": 10 }, t);
  lab.textContent = "plan from " + (plan.offsetMs / 1000).toFixed(1) + " s, " + end.toFixed(0) + " s long";
}
function log(text) { const d = document.getElementById("log"); d.textContent = text + "\n" + d.textContent.slice(0, 6000); }
showFields();
refresh();
const es = new EventSource("/api/events" + (token ? "?token=" + encodeURIComponent(token) : ""));
es.addEventListener("positions", m => {
  if (!world) return;
  const p = JSON.parse(m.data);
  // the operation's clock: forms count "start in s" and "deadline in s" from it, not from the last refresh
  world.now = p.now;
  document.getElementById("clock").textContent = "t = " + (p.now / 1000).toFixed(1) + " s";
  drawFleet(p.fleet);
});
/** An alert the operator dismisses: missed and late tasks, tasks left out, holds, incursions, losses, late plans. */
function alert(e) {
  const box = document.getElementById("alerts");
  const d = document.createElement("div"); d.dataset.type = e.type;
  const x = document.createElement("button"); x.textContent = "×"; x.title = "dismiss"; x.addEventListener("click", () => d.remove());
  d.appendChild(x); d.appendChild(document.createTextNode((e.at / 1000).toFixed(1) + " s " + e.alert));
  box.insertBefore(d, box.firstChild);
  while (box.children.length > 8) box.removeChild(box.lastChild);
}
es.addEventListener("run", m => {
  const e = JSON.parse(m.data);
  log((e.at / 1000).toFixed(1) + " s " + (e.text || e.type));
  if (e.alert) alert(e);
  if (["PlanApplied", "MissionAdded", "MissionEnded", "ZoneAdded", "ZoneEnded", "TaskCompleted", "VehicleLost"].includes(e.type)) refresh();
});
