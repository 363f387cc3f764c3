// femservo's viewer page: one client of the viewer's Foxglove WebSocket
// server. window.femservoViewerState is its test hook (what the scene holds).
import { Connection } from "/connection.js";
import { Plots } from "/plots.js";
import { Scene } from "/scene.js";

const TOPICS = ["/femservo/mesh/topology", "/femservo/mesh/nodes", "/femservo/cloud", "/femservo/features",
                "/femservo/frames", "/femservo/truth", "/femservo/tf/X_BC", "/femservo/status", "/femservo/playback"];
const $ = (id) => document.getElementById(id);
const scene = new Scene($("scene"));
const plots = new Plots($("errorPlot"), $("linPlot"), $("angPlot"));
const state = {
  connected: false, channels: [], messages: 0, renders: 0,
  mesh: { vertices: 0, triangles: 0, updates: 0 },
  cloud: { points: 0, updates: 0 },
  features: { measured: 0, model: 0, targets: 0, errors: 0, updates: 0 },
  frames: { gripper_axes: 0, camera_lines: 0 },
  truth: { triangle_lists: 0 },
  status: null, playback: null,
};
window.femservoViewerState = state;

function onMessage(topic, msg) {
  ++state.messages;
  switch (topic) {
    case "/femservo/mesh/topology": scene.setTopology(msg); state.mesh.vertices = msg.n_nodes; state.mesh.triangles = msg.n_triangles; break;
    case "/femservo/mesh/nodes": if (scene.setNodes(msg)) ++state.mesh.updates; break;
    case "/femservo/cloud": scene.setCloud(msg); state.cloud.points = scene.cloudPoints; ++state.cloud.updates; break;
    case "/femservo/features": {
      scene.applySceneUpdate(msg);
      const n = (id, what) => (scene.counts(id) || {})[what] || 0;
      Object.assign(state.features, { measured: n("features/measured", "spheres"), model: n("features/model", "spheres"),
        targets: n("features/targets", "spheres"), errors: n("features/errors", "arrows") });
      ++state.features.updates;
      break;
    }
    case "/femservo/frames":
      scene.applySceneUpdate(msg);
      state.frames.gripper_axes = (scene.counts("frames/gripper") || {}).arrows || 0;
      state.frames.camera_lines = (scene.counts("frames/camera") || {}).lines || 0;
      break;
    case "/femservo/truth":
      scene.applySceneUpdate(msg);
      scene.entities.get("truth").visible = $("showTruth").checked;
      state.truth.triangle_lists = (scene.counts("truth") || {}).triangles || 0;
      break;
    case "/femservo/tf/X_BC": scene.setFrameTransform(msg); break;
    case "/femservo/status": state.status = msg; plots.add(msg); showStatus(msg); break;
    case "/femservo/playback": state.playback = msg; showPlayback(msg); break;
  }
}

function showStatus(s) {
  const fault = s.robot_fault ? `<span class="fault">robot fault: ${escape(s.robot_fault)}</span>\n` : "";
  const reason = s.reason ? `<span class="fault">why: ${escape(s.reason)}</span>\n` : "";
  $("status").innerHTML =
    `task ${s.task_id ?? "-"} step ${s.step ?? "-"}: ${escape(s.state)} (${escape(s.law ?? "")})\n` + reason +
    `|e| ${s.error_norm !== undefined ? (1e3 * s.error_norm).toFixed(2) + " mm" : "-"}   features ${JSON.stringify(s.feature_ids)}\n` +
    `model: ${s.model_status ?? "-"}${s.model_valid === false ? " (not valid)" : ""}, residual ` +
    `${s.tracking_residual !== undefined ? (1e3 * s.tracking_residual).toFixed(2) + " mm" : "-"}\n` +
    `robot: ${s.robot_mode ?? "-"}\n` + fault +
    `viewer: ${s.viewer_rejected} rejected, ${s.viewer_dropped} frames dropped; mesh colour 0..${((scene.colourMax || 0) * 1e3).toFixed(1)} mm`;
}

function escape(t) { return String(t).replace(/[&<>]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;" })[c]); }

let seeking = false;
function showPlayback(p) {
  $("timeline").style.display = "flex";
  $("play").textContent = p.playing ? "pause" : "play";
  if (!seeking) $("seek").value = String(Math.round(1000 * (p.t - p.start) / Math.max(p.end - p.start, 1e-6)));
  $("time").textContent = `${(p.t - p.start).toFixed(1)} / ${(p.end - p.start).toFixed(1)} s`;
}

const connection = new Connection(`ws://${location.host}/`, TOPICS, {
  onMessage,
  onState: (text, connected) => { state.connected = connected; $("conn").textContent = text; },
  onChannels: (topics) => { state.channels = topics; },
});

$("frame").onchange = (e) => scene.setFrame(e.target.value);
$("colour").onchange = (e) => { scene.colourBy = e.target.value; };
$("showCloud").onchange = (e) => { scene.cloud.visible = e.target.checked; };
$("showTruth").onchange = (e) => { const g = scene.entities.get("truth"); if (g) g.visible = e.target.checked; };
$("play").onclick = () => connection.send({ command: state.playback && state.playback.playing ? "pause" : "play" });
$("seek").oninput = () => { seeking = true; };
$("seek").onchange = (e) => {
  seeking = false;
  const p = state.playback;
  if (p) { connection.send({ command: "seek", t: p.start + (p.end - p.start) * Number(e.target.value) / 1000 }); plots.clear(); }
};
$("speed").onchange = (e) => connection.send({ command: "speed", speed: Number(e.target.value) });

let lastPlot = 0;
function frame(now) {
  scene.render();
  ++state.renders;
  if (now - lastPlot > 100) { plots.draw(); lastPlot = now; }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
