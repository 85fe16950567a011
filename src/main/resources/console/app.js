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
// the reports' palette (report.Palette), in order: each UAV has the colour its maps give it
const colors = ["#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac",
  "#2f4b7c", "#a05195", "#d45087", "#665191", "#ffa600", "#003f5c", "#bcbd22", "#17becf", "#6b8e23", "#8b0000"];
// a task's state as the page draws it (GET /api/tasks: status)
const STATUS = { pending: "#9a9a9a", planned: "#4e79a7", flying: "#f28e2b", done: "#59a14f", late: "#c9a800", missed: "#e15759",
  dropped: "#333333", "left out": "#b07aa1" };
let world = null, draft = [], dragStart = null, drawing = false, settingHomeFor = null, fitted = false, tileList = null;
let taskList = [];
const fleetIndex = {}, tracks = {}, trackLines = {}, markers = {}, fleetItems = {};
const fieldsOf = {
  mapping: [["rez", 0.2]], search: [["rez", 0.2], ["start in s", 30]],
  measurement: [["spacing", 100], ["height", 50], ["duration", 8]],
  patrol: [["height", 100], ["period", 60]], tracking: [["vMin", 10], ["vMax", 15], ["deadline in s", 40]], zone: []
};
function api(path, opts) {
  return fetch(path, Object.assign({ headers: Object.assign({ "Content-Type": "application/json" }, auth) }, opts || {}))
    .then(r => { if (r.status === 401 || r.status === 403) askForToken(); return r; });
}

// ---- the map: Leaflet in the scenario's local metres (x east, y north), so that every place is where the plan has it
const map = L.map("map", { crs: L.CRS.Simple, minZoom: -8, maxZoom: 6, zoomSnap: 0.25, boxZoom: false, attributionControl: false });
const ll = (x, y) => L.latLng(y, x);
const layer = {};
for (const k of ["grid", "tiles", "world", "zones", "missions", "tasks", "paths", "tracks", "fleet", "draft"]) layer[k] = L.layerGroup().addTo(map);
L.control.scale({ metric: true, imperial: false, maxWidth: 150 }).addTo(map);
function box(position, id, className) {
  const c = L.control({ position: position });
  c.onAdd = () => { const d = L.DomUtil.create("div", className || "mapbox"); d.id = id; L.DomEvent.disableClickPropagation(d); return d; };
  return c.addTo(map);
}
box("bottomleft", "cursor");
box("topright", "legend");
box("bottomright", "attribution");
box("topleft", "tileNote", "mapbox");
const fit = L.control({ position: "topleft" });
fit.onAdd = () => {
  const b = L.DomUtil.create("button", "mapbox"); b.id = "fit"; b.textContent = "fit world"; b.title = "show the whole world";
  L.DomEvent.disableClickPropagation(b); b.addEventListener("click", fitWorld); return b;
};
fit.addTo(map);
document.getElementById("tileNote").hidden = true;
document.getElementById("legend").innerHTML = Object.entries(STATUS).map(([k, c]) => "<b style=\"background:" + c + "\"></b>" + k).join("<br>")
  + "<br><i style=\"border-top: 2px dashed #555\"></i>planned path<br><i style=\"background:#555\"></i>flown track"
  + "<br><i style=\"background:#c81e1e\"></i>no-fly zone";
function worldBounds() { return L.latLngBounds(ll(world.xMin, world.yMin), ll(world.xMax, world.yMax)); }
function fitWorld() { if (world) map.fitBounds(worldBounds(), { padding: [10, 10] }); }
// container pixels of a world point, and back: the page's own projection (the browser test clicks through it)
function sx(x) { return map.latLngToContainerPoint(ll(x, 0)).x; }
function sy(y) { return map.latLngToContainerPoint(ll(0, y)).y; }
function wx(px) { return map.containerPointToLatLng([px, 0]).lng; }
function wy(py) { return map.containerPointToLatLng([0, py]).lat; }
/** Longitude and latitude of a local point: the transverse Mercator at the frame's origin, inverted to second order (2.5 cm off at 7 km from it, against proj4j). */
function lonLat(x, y) {
  const a = 6378137, e2 = 0.00669437999014, f0 = world.frame.lat * Math.PI / 180, s = Math.sin(f0), t = Math.tan(f0);
  const m = a * (1 - e2) / Math.pow(1 - e2 * s * s, 1.5), n = a / Math.sqrt(1 - e2 * s * s);
  const lat = f0 + y / m - x * x * t / (2 * m * n);
  const lon = x / (n * Math.cos(f0)) * (1 + y * t / m);
  return [world.frame.lon + lon * 180 / Math.PI, lat * 180 / Math.PI];
}
map.on("mousemove", e => {
  if (!world) return;
  const x = e.latlng.lng, y = e.latlng.lat, g = lonLat(x, y);
  document.getElementById("cursor").textContent = "x " + x.toFixed(1) + " m, y " + y.toFixed(1) + " m · "
    + Math.abs(g[1]).toFixed(6) + (g[1] >= 0 ? " N, " : " S, ") + Math.abs(g[0]).toFixed(6) + (g[0] >= 0 ? " E" : " W")
    + (world.frame.given ? "" : " (default origin)");
  if (drawing && dragStart) { draft = rect(dragStart, [x, y]); drawDraft(); }
});
/** A grid of round steps over what is in view (about eight lines across), so distances read without tiles. */
function drawGrid() {
  layer.grid.clearLayers();
  if (!world) return;
  const b = map.getBounds(), w = b.getEast() - b.getWest();
  const raw = w / 8, p = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map(k => k * p).find(s => s >= raw);
  const x0 = Math.max(world.xMin, b.getWest()), x1 = Math.min(world.xMax, b.getEast());
  const y0 = Math.max(world.yMin, b.getSouth()), y1 = Math.min(world.yMax, b.getNorth());
  const style = { color: "#bbb", weight: 1, interactive: false };
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) L.polyline([ll(x, y0), ll(x, y1)], style).addTo(layer.grid);
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) L.polyline([ll(x0, y), ll(x1, y)], style).addTo(layer.grid);
}
map.on("moveend zoomend", drawGrid);
/** The map tiles under a scenario placed on the Earth (fetched by the browser); when they fail, the plain background and a note. */
async function drawTiles() {
  if (!world.tiles || tileList !== null) return;
  tileList = [];  // taken: a refresh while the list is on its way draws no second set
  const list = await (await api("/api/tiles")).json();
  tileList = list;
  let failed = 0;
  for (const t of tileList) {
    const o = L.imageOverlay(t.url, [ll(t.west, t.south), ll(t.east, t.north)], { opacity: 0.55, className: "uav-tile", interactive: false });
    o.on("error", () => {
      failed++;
      const note = document.getElementById("tileNote");
      note.hidden = false;
      note.textContent = failed + " of " + tileList.length + " map tiles could not be loaded from " + world.tiles.attribution.replace(/^map tiles: /, "")
        + ": a plain background with a grid instead";
    });
    o.addTo(layer.tiles);
    o.getElement().dataset.tile = t.z + "/" + t.x + "/" + t.y;
  }
  document.getElementById("attribution").textContent = world.tiles.attribution;
}
function label() { return { permanent: true, direction: "right", className: "label", offset: [6, 0] }; }
/** A tooltip's content as text: Leaflet writes a string as HTML, and ids come from files and requests. */
function text(s) { const d = document.createElement("span"); d.textContent = s; return d; }

// ---- drawing a mission or a zone
function areaKind() { return ["mapping", "search", "measurement", "zone"].includes(document.getElementById("kind").value); }
function showFields() {
  document.getElementById("shapeRow").style.display = areaKind() ? "" : "none";
  document.getElementById("missionOptions").style.display = document.getElementById("kind").value === "zone" ? "none" : "";
  const f = document.getElementById("fields"); f.innerHTML = "";
  for (const [name, v] of fieldsOf[document.getElementById("kind").value]) {
    const d = document.createElement("div");
    const l = document.createElement("label"); l.textContent = name;
    const i = document.createElement("input"); i.dataset.name = name; i.value = v;
    d.appendChild(l); d.appendChild(i); f.appendChild(d);
  }
  draft = []; drawDraft(); setDrawing(false);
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
  layer.draft.clearLayers();
  if (draft.length === 0) return;
  const kind = document.getElementById("kind").value;
  const style = { color: "#000", weight: 1.5, dashArray: "4 3", interactive: false };
  if (kind === "tracking") L.circleMarker(ll(draft[0][0], draft[0][1]), Object.assign({ radius: 7, fill: false }, style)).addTo(layer.draft);
  else if (kind === "patrol") L.polyline(draft.map(p => ll(p[0], p[1])), style).addTo(layer.draft);
  else L.polygon(draft.map(p => ll(p[0], p[1])), Object.assign({ fillOpacity: 0.08 }, style)).addTo(layer.draft);
}
function rect(a, b) { return [[a[0], a[1]], [b[0], a[1]], [b[0], b[1]], [a[0], b[1]]]; }
/** While drawing, a drag on the map draws the rectangle; otherwise it moves the map. */
function setDrawing(on) {
  drawing = on;
  document.getElementById("draw").textContent = on ? "drawing: drag on the map" : "draw";
  document.getElementById("map").classList.toggle("drawing", on);
  if (on) map.dragging.disable(); else map.dragging.enable();
}
document.getElementById("draw").addEventListener("click", () => setDrawing(!drawing));
map.on("mousedown", e => { if (drawing && document.getElementById("shape").value === "rect" && areaKind()) dragStart = [e.latlng.lng, e.latlng.lat]; });
map.on("mouseup", e => { if (dragStart) { draft = rect(dragStart, [e.latlng.lng, e.latlng.lat]); dragStart = null; drawDraft(); } });
map.on("click", e => {
  if (!world) return;
  const p = [e.latlng.lng, e.latlng.lat];
  if (settingHomeFor) { setHome(settingHomeFor, p); return; }
  const kind = document.getElementById("kind").value;
  if (kind === "patrol" || areaKind() && document.getElementById("shape").value === "poly") { draft.push(p); drawDraft(); }
  else if (kind === "tracking") { draft = [p]; drawDraft(); }
});
document.getElementById("kind").addEventListener("change", showFields);
document.getElementById("shape").addEventListener("change", () => { draft = []; drawDraft(); });
document.getElementById("clear").addEventListener("click", () => { draft = []; drawDraft(); });
document.getElementById("add").addEventListener("click", async () => {
  const kind = document.getElementById("kind").value;
  const r2 = v => Math.round(v * 100) / 100;
  const d = draft.map(p => [r2(p[0]), r2(p[1])]);
  notNumbers = [];
  if (kind === "zone") {
    const used = new Set(zoneIds);
    let k = 1; while (used.has("Z" + k)) k++;
    const res = await api("/api/zones", { method: "POST", body: JSON.stringify({ id: "Z" + k, area: d }) });
    return answered(res);
  }
  const m = { type: kind };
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
  answered(await api("/api/missions" + (q.toString() ? "?" + q : ""), { method: "POST", body: JSON.stringify(m) }));
});
async function answered(res) {
  const body = await res.json();
  document.getElementById("errors").textContent = res.ok ? "" : body.errors.join("\n");
  if (res.ok) { draft = []; drawDraft(); setDrawing(false); refresh(); }
}

// ---- vehicle commands and settings
async function setHome(id, p) {
  settingHomeFor = null; document.getElementById("homeHint").hidden = true;
  const res = await api("/api/vehicles/" + encodeURIComponent(id) + "/home", { method: "PUT",
    body: JSON.stringify({ position: [Math.round(p[0] * 10) / 10, Math.round(p[1] * 10) / 10] }) });
  const body = await res.json();
  document.getElementById("errors").textContent = res.ok ? "" : body.errors.join("\n");
  if (res.ok) log(id + " home set to (" + body.home.map(v => v.toFixed(1)).join(", ") + ")");
}
async function sendHome(id) {
  if (!confirm("Send " + id + " home to land? It takes no more tasks until it rejoins.")) return;
  const res = await api("/api/vehicles/" + encodeURIComponent(id) + "/home", { method: "POST" });
  if (!res.ok) document.getElementById("errors").textContent = (await res.json()).errors.join("\n");
}
async function loadSettings() {
  const s = await (await api("/api/settings")).json();
  document.getElementById("tRep").value = s.tRep; document.getElementById("budgetMs").value = s.budgetMs;
}
document.getElementById("applySettings").addEventListener("click", async () => {
  const body = {}, bad = [];
  for (const [k, lo, hi] of [["tRep", 0, 600], ["budgetMs", 10, 600000]]) {
    const v = document.getElementById(k).value.trim(), x = Number(v);
    if (v === "" || !Number.isFinite(x)) bad.push(k + ": not a number (" + JSON.stringify(v) + ")");
    else if (x < lo || x > hi) bad.push(k + ": " + x + " out of range [" + lo + ", " + hi + "]");
    else body[k] = x;
  }
  const note = document.getElementById("settingsNote");
  if (bad.length) { note.textContent = bad.join("; "); return; }
  const res = await api("/api/settings", { method: "PUT", body: JSON.stringify(body) });
  note.textContent = res.ok ? "applied from the next replanning" : (await res.json()).errors.join("; ");
});

async function loadWind() {
  const w = await (await api("/api/wind")).json();
  document.getElementById("windSpeed").value = w.speed; document.getElementById("windFrom").value = w.from;
  document.getElementById("windGust").value = w.gust;
}
document.getElementById("applyWind").addEventListener("click", async () => {
  const body = {}, bad = [];
  for (const [k, id] of [["speed", "windSpeed"], ["from", "windFrom"], ["gust", "windGust"]]) {
    const v = document.getElementById(id).value.trim(), x = Number(v);
    if (v === "" || !Number.isFinite(x)) bad.push(k + ": not a number (" + JSON.stringify(v) + ")");
    else body[k] = x;
  }
  const note = document.getElementById("windNote");
  if (bad.length) { note.textContent = bad.join("; "); return; }
  const res = await api("/api/wind", { method: "PUT", body: JSON.stringify(body) });
  note.textContent = res.ok ? "set: the plans are made again for it" : (await res.json()).errors.join("; ");
});

// ---- what the operation holds
let zoneIds = [];
async function refresh() {
  const w = await api("/api/world");
  if (!w.ok) { askForToken(); return; }
  world = await w.json();
  document.getElementById("title").textContent = world.scenario;
  const [missions, zones, plan, fleet, tasks, paths] = await Promise.all(["missions", "zones", "plan", "fleet", "tasks", "paths"]
    .map(async r => (await api("/api/" + r)).json()));
  taskList = tasks;
  if (!fitted) {
    fitted = true; fitWorld();
    // the flown tracks from the server: a reload keeps them
    const tr = await (await api("/api/tracks")).json();
    for (const v in tr) tracks[v] = tr[v];
  }
  layer.world.clearLayers();
  L.rectangle(worldBounds(), { color: "#888", weight: 1, fill: !world.tiles, fillColor: "#fff", fillOpacity: 0.6, interactive: false }).addTo(layer.world);
  drawGrid();
  drawTiles();
  fleet.forEach((v, i) => fleetIndex[v.id] = i);
  drawZones(zones);
  drawMissions(missions, tasks);
  drawTasks(tasks);
  layer.paths.clearLayers();
  for (const v in paths) {
    L.polyline(paths[v].map(p => ll(p[0], p[1])), { color: colors[(fleetIndex[v] || 0) % colors.length], weight: 1.5, dashArray: "6 4",
      opacity: 0.9, className: "uav-planned", interactive: false }).addTo(layer.paths);
  }
  drawTimeline(plan, fleet);
  drawFleet(fleet);
  const rp = await (await api("/api/replannings")).json();
  document.getElementById("replans").textContent = rp.slice(-12).reverse().map(r =>
    "#" + r.generation + " " + (r.at / 1000).toFixed(1) + " s " + r.backend + " " + r.variant + " " +
    (r.metric === null || isNaN(r.metric) ? "-" : Number(r.metric).toFixed(2)) + " " + r.planningMs + " ms" +
    (r.superseded ? " superseded" : r.applied ? "" : " not applied")).join("\n");
}
function drawZones(zones) {
  layer.zones.clearLayers();
  zoneIds = zones.map(z => z.id);
  const zl = document.getElementById("zoneList"); zl.innerHTML = "";
  for (const z of zones) {
    L.polygon(z.ring.map(p => ll(p[0], p[1])), { color: "#c81e1e", weight: 2, fillOpacity: z.active ? 0.25 : 0.06,
      dashArray: z.active ? null : "5 4", className: "uav-zone" }).bindTooltip(text(z.id + (z.active ? "" : " (not active)")), label()).addTo(layer.zones);
    const li = document.createElement("li"); li.textContent = z.id + (z.active ? " active" : " not active now");
    const b = document.createElement("button"); b.textContent = "remove";
    b.onclick = async () => {
      if (!confirm("Remove no-fly zone " + z.id + "? Plans may cross it again.")) return;
      await api("/api/zones/" + encodeURIComponent(z.id), { method: "DELETE" }); refresh();
    };
    li.appendChild(b); zl.appendChild(li);
  }
}
function drawMissions(missions, tasks) {
  layer.missions.clearLayers();
  const ml = document.getElementById("missionList"); ml.innerHTML = "";
  for (const m of missions) {
    const g = m.geometry.map(p => ll(p[0], p[1]));
    const name = m.id + " " + m.kind;
    const style = { color: "#557", weight: 1, fillColor: "#5a78a0", fillOpacity: 0.1, interactive: false };
    const shape = m.kind === "tracking" ? L.circleMarker(g[0], Object.assign({ radius: 9, fill: false }, style))
      : m.kind === "patrol" ? L.polyline(g.concat([g[0]]), style) : L.polygon(g, style);
    shape.bindTooltip(text(name), label()).addTo(layer.missions);
    const mine = tasks.filter(t => t.mission === m.id), count = s => mine.filter(t => t.status === s).length;
    const li = document.createElement("li");
    li.textContent = name + " " + (count("done") + count("late")) + " / " + m.tasks + " done"
      + (count("late") ? ", " + count("late") + " late" : "") + (count("missed") ? ", " + count("missed") + " missed" : "") + " ";
    const b = document.createElement("button"); b.textContent = "end";
    b.onclick = async () => {
      // ending drops the mission's open tasks: asked first
      if (!confirm("End mission " + m.id + "? Its open tasks are dropped; this cannot be undone.")) return;
      await api("/api/missions/" + encodeURIComponent(m.id), { method: "DELETE" }); refresh();
    };
    li.appendChild(b); ml.appendChild(li);
  }
}
/** Every task in the colour of its state: a flight as its line, a visit or a track as a point. */
function drawTasks(tasks) {
  layer.tasks.clearLayers();
  for (const t of tasks) {
    const c = STATUS[t.status] || "#999";
    const tip = t.id + ": " + t.status + (t.vehicle ? " (" + t.vehicle + ")" : "");
    const o = t.to ? L.polyline([ll(t.x, t.y), ll(t.to[0], t.to[1])], { color: c, weight: t.status === "flying" ? 4 : 2.5, opacity: 0.85,
      className: "uav-task" }) : L.circleMarker(ll(t.x, t.y), { radius: 4, color: c, weight: 1.5, fillOpacity: 0.8, className: "uav-task" });
    o.bindTooltip(text(tip)).addTo(layer.tasks);
    const node = o.getElement();
    if (node) { node.dataset.status = t.status; node.dataset.task = t.id; }
  }
}
function drawFleet(fleet) {
  const fl = document.getElementById("fleetList");
  fleet.forEach((v, i) => {
    const c = colors[i % colors.length], at = ll(v.x, v.y);
    const t = tracks[v.id] = tracks[v.id] || [];
    if (!v.out) { t.push([v.x, v.y]); if (t.length > 4000) t.shift(); }
    if (!trackLines[v.id]) trackLines[v.id] = L.polyline([], { color: c, weight: 1.6, opacity: 0.75, interactive: false }).addTo(layer.tracks);
    trackLines[v.id].setLatLngs(t.map(p => ll(p[0], p[1])));
    if (!markers[v.id]) {
      const dot = document.createElement("div"); dot.className = "uav"; dot.dataset.vehicle = v.id; dot.style.background = c;
      const icon = L.divIcon({ className: "", iconSize: [16, 16], html: dot });
      markers[v.id] = L.marker(at, { icon: icon, keyboard: false }).bindTooltip(text(v.id), label()).addTo(layer.fleet);
    }
    markers[v.id].setLatLng(at);
    const shown = markers[v.id].getElement() && markers[v.id].getElement().querySelector(".uav");
    if (shown) shown.classList.toggle("out", !!v.out);
    let item = fleetItems[v.id];
    if (!item) {
      const li = document.createElement("li"); li.dataset.vehicle = v.id;
      const name = document.createElement("span");
      const st = document.createElement("div"); st.className = "status";
      li.appendChild(name);
      const home = document.createElement("button"); home.textContent = "send home"; home.onclick = () => sendHome(v.id);
      const set = document.createElement("button"); set.textContent = "set home";
      set.onclick = () => { settingHomeFor = v.id; const h = document.getElementById("homeHint"); h.hidden = false; h.textContent = "click the map where " + v.id + "'s home is"; };
      li.appendChild(home); li.appendChild(set);
      // the way-points its last plan sent, as an autopilot mission (docs/autopilot.md)
      for (const f of ["plan", "waypoints"]) {
        const a = document.createElement("a");
        a.href = "/api/vehicles/" + encodeURIComponent(v.id) + "/mission?format=" + f + (token ? "&token=" + encodeURIComponent(token) : "");
        a.download = v.id + "." + f; a.textContent = "." + f; a.className = "mission"; a.style.marginLeft = "4px";
        li.appendChild(a);
      }
      li.appendChild(st); fl.appendChild(li);
      item = fleetItems[v.id] = { li: li, name: name, st: st, home: home };
    }
    item.li.dataset.state = v.state || "";
    item.name.textContent = v.id + " " + v.type + (v.tracking ? " tracking " + v.tracking : "") + (v.out ? " — " + v.out : "") + " ";
    item.home.disabled = !!v.out || v.state === "going home";
    item.st.textContent = (v.state || "") + (v.task ? ", " + v.task : "") + (v.speed != null ? ", " + v.speed.toFixed(1) + " m/s" : "")
      + (v.enduranceLeft != null ? ", " + v.enduranceLeft.toFixed(0) + " s left (reserve " + v.reserve.toFixed(0) + " s)" : "")
      + (v.heardAgo != null ? ", heard " + v.heardAgo.toFixed(1) + " s ago" : "");
  });
}
/** The plan being flown as bars per vehicle: tasks solid, moves light, waits left out; a line at now. */
const NS = "http://www.w3.org/2000/svg";
function el(tag, attrs, parent) { const e = document.createElementNS(NS, tag); for (const k in attrs) e.setAttribute(k, attrs[k]); if (parent) parent.appendChild(e); return e; }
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
    const lab = el("text", { x: 0, y: i * h + 11, "font-size": 10 }, t); lab.textContent = v;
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

// ---- the event log (filterable, newest first) and the alerts
const logLines = [];
function log(text) { logLines.unshift(text); if (logLines.length > 400) logLines.pop(); showLog(); }
function showLog() {
  const f = document.getElementById("logFilter").value.trim().toLowerCase();
  document.getElementById("log").textContent = logLines.filter(l => !f || l.toLowerCase().includes(f)).slice(0, 150).join("\n");
}
document.getElementById("logFilter").addEventListener("input", showLog);
/** An alert the operator dismisses: missed and late tasks, tasks left out, holds, incursions, losses, late plans. */
function alert(e) {
  const b = document.getElementById("alerts");
  const d = document.createElement("div"); d.dataset.type = e.type;
  const x = document.createElement("button"); x.textContent = "×"; x.title = "dismiss"; x.addEventListener("click", () => d.remove());
  d.appendChild(x); d.appendChild(document.createTextNode((e.at / 1000).toFixed(1) + " s " + e.alert));
  b.insertBefore(d, b.firstChild);
  while (b.children.length > 8) b.removeChild(b.lastChild);
}
showFields();
refresh();
loadSettings();
loadWind();
const es = new EventSource("/api/events" + (token ? "?token=" + encodeURIComponent(token) : ""));
es.addEventListener("positions", m => {
  if (!world) return;
  const p = JSON.parse(m.data);
  // the operation's clock: forms count "start in s" and "deadline in s" from it, not from the last refresh
  world.now = p.now;
  document.getElementById("clock").textContent = "t = " + (p.now / 1000).toFixed(1) + " s";
  drawFleet(p.fleet);
});
es.addEventListener("run", m => {
  const e = JSON.parse(m.data);
  log((e.at / 1000).toFixed(1) + " s " + (e.text || e.type));
  if (e.alert) alert(e);
  if (["PlanApplied", "MissionAdded", "MissionEnded", "ZoneAdded", "ZoneEnded", "TaskCompleted", "TasksMissed", "VehicleLost"].includes(e.type)) refresh();
});
