// The page: pick or drop a clip (BVH, GLB or glTF, of any rig) and a style, set the factors, run
// /transfer, then watch input and output side by side with their contacts and hip velocity, and
// the quality figures of POST /metrics. Everything goes through the public API of the server
// that serves the page.
import { parseBvh } from "./bvh.js";
import { fromBase64, loadGltf, restyledAnimation, toBase64 } from "./gltf.js";
import { Player } from "./player.js";
import { drawTimeline } from "./timeline.js";

const $ = (id) => document.getElementById(id);
// content and style: the request's motion objects ({bvh} or {gltf}); shown: the content as drawn.
const state = { content: null, contentName: "", shown: null, style: null, result: null, tracks: {} };
const player = new Player($("scene"));

// An answer's JSON, or an Error with the server's own message ("422 unusable_motion: ...").
async function api(path, options = {}) {
  const headers = { ...(options.headers || {}) };
  const key = $("api-key").value.trim();
  if (key) headers["X-API-Key"] = key;
  const response = await fetch(path, { ...options, headers });
  const text = await response.text();
  let body = null;
  try { body = JSON.parse(text); } catch { body = null; }
  if (!response.ok) {
    const e = body && body.error;
    const id = response.headers.get("X-Request-Id");
    throw new Error(e ? `${response.status} ${e.code}: ${e.message}${e.field ? ` (${e.field})` : ""} [request ${id}]`
                      : `${response.status}: ${text.slice(0, 200)}`);
  }
  return body;
}

function post(path, body) {
  return api(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
}

function showError(e) {
  $("error").textContent = e ? e.message : "";
  if (e) $("status").textContent = "";
}

function track(clip, metrics) {
  return { contacts: metrics.contacts, hip: metrics.hip_velocity, seconds: clip.frames.length * clip.frameTime };
}

function redrawTimeline(frame) {
  const input = state.tracks.input, output = state.tracks.output;
  const seconds = Math.max(input ? input.seconds : 0, output ? output.seconds : 0);
  drawTimeline($("timeline"), state.tracks, seconds, frame * player.frameTime);
}

player.onFrame = (frame) => {
  $("scrub").max = Math.max(0, player.frameCount - 1);
  $("scrub").value = frame;
  $("frame").textContent = `frame ${frame + 1} / ${player.frameCount}`;
  redrawTimeline(frame);
};

const isGltf = (name) => /\.(glb|gltf)$/i.test(name);

// A dropped or picked file as the API's motion object: BVH text, or a glTF file in base64.
async function motionOf(file) {
  return isGltf(file.name) ? { gltf: toBase64(await file.arrayBuffer()) } : { bvh: await file.text() };
}

// The motion as the player draws it: a parsed BVH, or a loaded glTF (its `animation`: the index shown).
function drawable(motion, animation = -1) {
  return motion.gltf ? loadGltf(fromBase64(motion.gltf), animation) : parseBvh(motion.bvh);
}

async function setContent(motion, name) {
  showError(null);
  document.body.dataset.content = "loading";
  const clip = await drawable(motion);
  state.content = motion;
  state.contentName = name;
  state.shown = clip;
  state.result = null;
  $("download").disabled = true;
  const mesh = clip.gltf ? (clip.meshLeftOut ? ", its mesh not decoded (bones shown)" : "") : "";
  $("content-name").textContent = `${name}: ${clip.frames.length} frames at ${Math.round(1 / clip.frameTime)} fps${mesh}`;
  state.tracks = {};
  player.setClips(clip, null);
  document.body.dataset.content = "shown";
  try {
    state.tracks.input = track(clip, await post("/metrics", { motion }));
    redrawTimeline(player.frame);
  } catch (e) {
    showError(e);
  }
}

function factors() {
  return { style: Number($("style-weight").value), contact: Number($("contact-weight").value),
           trajectory: Number($("trajectory-weight").value) };
}

// The style asked for: the chosen name or dropped clip, or, with "mix with" set, a mix of it
// and a second named style at the slider's weight (the first takes the rest).
function styleRequest() {
  const first = state.style ? { ...state.style } : { name: $("style-name").value };
  const second = $("mix-name").value;
  if (!second) return first;
  const weight = Number($("mix-weight").value);
  return { mix: [{ ...first, weight: Number((1 - weight).toFixed(2)) }, { name: second, weight }] };
}

// The request the Run button sends (also what a test sends to compare the download with).
export function transferRequest() {
  return {
    content: state.content,
    style: styleRequest(),
    factors: factors(),
    speed_scale: Number($("speed-scale").value),
  };
}

async function run() {
  if (!state.content) return showError(new Error("pick or drop a content clip first"));
  showError(null);
  $("run").disabled = true;
  $("status").textContent = "running...";
  try {
    const started = performance.now();
    const answer = await post("/transfer", transferRequest());
    let output = await drawable(answer.motion);
    let input = state.shown;
    if (output.gltf) {
      // Both show the animation the server restyled (the file's others are as they were).
      const restyled = restyledAnimation(input, output);
      if (restyled !== output.animation) output = await drawable(answer.motion, restyled);
      if (restyled !== input.animation) input = await drawable(state.content, restyled);
      state.shown = input;
    }
    state.result = answer.motion;
    player.setClips(input, output);
    player.playing = true;
    $("play").textContent = "Pause";
    $("download").disabled = false;
    $("status").textContent = `done in ${Math.round(performance.now() - started)} ms: ${answer.frames} frames`;
    const sameLength = output.frames.length === input.frames.length;
    const metrics = await post("/metrics", {
      motion: answer.motion,
      ...(sameLength ? { reference: state.content } : {}),
      ...(!state.style && !$("mix-name").value ? { style: $("style-name").value } : {}),
    });
    state.tracks.output = track(output, metrics);
    showFigures(metrics);
    redrawTimeline(player.frame);
    document.body.dataset.result = "ready";
  } catch (e) {
    showError(e);
    document.body.dataset.result = "error";
  } finally {
    $("run").disabled = false;
  }
}

function showFigures(m) {
  const rows = [
    ["contact precision / recall", `${m.contact_precision.toFixed(2)} / ${m.contact_recall.toFixed(2)} (against the ${m.contacts_against.replace("_", " ")})`],
    ["foot skating", m.foot_skating.toFixed(3)],
    ...(m.trajectory_xz_cm !== undefined ? [["path error", `${m.trajectory_xz_cm.toFixed(1)} cm, ${m.trajectory_angle.toFixed(3)} rad`]] : []),
    ["style (classifier)", `${m.style.predicted}${m.style.matches === undefined ? "" : m.style.matches ? " (matches)" : " (does not match)"}`],
  ];
  const table = $("figures");
  table.replaceChildren(...rows.map(([k, v]) => {
    const tr = document.createElement("tr");
    const th = document.createElement("th");
    const td = document.createElement("td");
    th.textContent = k;
    td.textContent = v;
    tr.append(th, td);
    return tr;
  }));
}

function download() {
  if (!state.result) return;
  const a = document.createElement("a");
  const stem = state.contentName.replace(/\.(bvh|glb|gltf)$/i, "");
  const ending = (state.contentName.match(/\.(glb|gltf)$/i) || [".bvh"])[0].toLowerCase();
  const data = state.result.gltf ? fromBase64(state.result.gltf) : state.result.bvh;
  const type = ending === ".glb" ? "model/gltf-binary" : ending === ".gltf" ? "model/gltf+json" : "text/plain";
  a.href = URL.createObjectURL(new Blob([data], { type }));
  a.download = `${stem}_styled${ending}`;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

function readDropped(zone, input, onFile) {
  const take = async (file) => { if (file) onFile(await motionOf(file), file.name); };
  input.addEventListener("change", () => take(input.files[0]));
  zone.addEventListener("dragover", (e) => { e.preventDefault(); zone.classList.add("over"); });
  zone.addEventListener("dragleave", () => zone.classList.remove("over"));
  zone.addEventListener("drop", (e) => {
    e.preventDefault();
    zone.classList.remove("over");
    take(e.dataTransfer.files[0]);
  });
}

async function start() {
  for (const id of ["style-weight", "contact-weight", "trajectory-weight", "speed-scale", "mix-weight"]) {
    const out = document.querySelector(`output[for=${id}]`);
    const show = () => (out.textContent = Number($(id).value).toFixed(2));
    $(id).addEventListener("input", show);
    show();
  }
  $("run").addEventListener("click", run);
  $("download").addEventListener("click", download);
  $("play").addEventListener("click", () => {
    player.playing = !player.playing;
    $("play").textContent = player.playing ? "Pause" : "Play";
  });
  $("loop").addEventListener("change", () => (player.loop = $("loop").checked));
  $("scrub").addEventListener("input", () => {
    player.playing = false;
    $("play").textContent = "Play";
    player.seek(Number($("scrub").value));
  });
  readDropped($("content-drop"), $("content-file"), (motion, name) => setContent(motion, name).catch((e) => {
    showError(e);
    document.body.dataset.content = "error";
  }));
  readDropped($("style-drop"), $("style-file"), (motion, name) => {
    state.style = motion;
    $("style-clip-name").textContent = `style from ${name} (choose a name to go back)`;
  });
  $("mix-name").addEventListener("change", () => ($("mix-weight").disabled = !$("mix-name").value));
  $("mix-weight").disabled = true;
  $("style-name").addEventListener("change", () => {
    state.style = null;
    $("style-clip-name").textContent = "";
  });
  $("sample").addEventListener("change", async () => {
    const name = $("sample").value;
    const text = await (await fetch(`samples/${name}.bvh`)).text();
    await setContent({ bvh: text }, `${name}.bvh`);
  });
  $("api-key").addEventListener("change", () => loadStyles().catch(showError));
  try {
    const version = await api("/version");
    $("version").textContent = `v${version.version} (${version.git_revision})`;
    const samples = await (await fetch("samples/index.json")).json();
    $("sample").replaceChildren(...samples.map((s) => new Option(s, s)));
    if (samples.includes("dataset-2_walk_normal_001")) $("sample").value = "dataset-2_walk_normal_001";
    await loadStyles();
    $("sample").dispatchEvent(new Event("change"));
  } catch (e) {
    showError(e);
  }
  document.body.dataset.loaded = "yes";
}

// The named styles (GET /styles needs the API key where the server has keys). A style by
// example (not learnt by the networks) is marked: its answers take longer, being fitted.
async function loadStyles() {
  const styles = await api("/styles");
  const options = () => styles.styles.map((s) => new Option(s.learnt === false ? `${s.name} (by example)` : s.name, s.name));
  $("style-name").replaceChildren(...options());
  $("style-name").value = "elderly";
  const mixWith = $("mix-name").value;
  $("mix-name").replaceChildren(new Option("(no mix)", ""), ...options());
  $("mix-name").value = mixWith;
  showError(null);
}

window.motionstyle = { transferRequest, player };
start();
