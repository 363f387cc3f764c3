// Opens the viewer's page in headless Chromium (Debian `chromium`), driven
// over the DevTools protocol (npm `ws`): waits until the page's test hook
// window.femservoViewerState has seen MIN_UPDATES mesh and cloud updates,
// takes a screenshot (PNG), decodes it and counts the pixels that differ from
// the background. Prints one JSON line: {state, pixels: {width, height,
// non_background, colours}, screenshot}.
// Usage: node browser_check.js PAGE_URL MIN_UPDATES SCREENSHOT.png [TIMEOUT_S]
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const os = require("os");
const path = require("path");
const zlib = require("zlib");
const WebSocket = require(path.join(__dirname, "../../third_party/npm/node_modules/ws"));

const [pageUrl, minUpdates, shotPath, timeoutS] = [process.argv[2], Number(process.argv[3] || 5), process.argv[4],
                                                    Number(process.argv[5] || 60)];
const profile = fs.mkdtempSync(path.join(os.tmpdir(), "femservo-chromium-"));
const chromium = spawn("chromium", ["--headless=new", "--no-sandbox", "--disable-gpu-sandbox", "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader", "--no-first-run", "--window-size=1200,700", `--user-data-dir=${profile}`,
  "--remote-debugging-port=0", "about:blank"], { stdio: ["ignore", "ignore", "pipe"] });
let devtools = null;
chromium.stderr.on("data", (d) => {
  const m = /DevTools listening on (ws:\/\/\S+)/.exec(String(d));
  if (m && !devtools) { devtools = m[1]; run().catch(fail); }
});
const deadline = setTimeout(() => fail(new Error(`timeout after ${timeoutS} s`)), 1000 * timeoutS);
let lastState = null;

function fail(err) {
  console.log(JSON.stringify({ error: String(err.message || err), state: lastState }));
  cleanup(1);
}
function cleanup(code) {
  clearTimeout(deadline);
  chromium.on("exit", () => {
    try { fs.rmSync(profile, { recursive: true, force: true }); } catch (e) { /* chromium's leftovers: tmp */ }
    process.exit(code);
  });
  chromium.kill("SIGKILL");
}

// One DevTools session: send(method, params) -> result.
function session(url) {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, { perMessageDeflate: false });
    let id = 0;
    const pending = new Map();
    ws.on("message", (data) => {
      const msg = JSON.parse(data);
      if (msg.id && pending.has(msg.id)) {
        const { ok, ko } = pending.get(msg.id);
        pending.delete(msg.id);
        if (msg.error) ko(new Error(JSON.stringify(msg.error))); else ok(msg.result);
      }
    });
    ws.on("open", () => resolve({
      send: (method, params = {}, sessionId) => new Promise((ok, ko) => {
        pending.set(++id, { ok, ko });
        ws.send(JSON.stringify({ id, method, params, ...(sessionId ? { sessionId } : {}) }));
      }),
    }));
    ws.on("error", reject);
  });
}

async function run() {
  const cdp = await session(devtools);
  const { targetId } = await cdp.send("Target.createTarget", { url: "about:blank" });
  const { sessionId } = await cdp.send("Target.attachToTarget", { targetId, flatten: true });
  const send = (m, p) => cdp.send(m, p, sessionId);
  await send("Emulation.setDeviceMetricsOverride", { width: 1200, height: 700, deviceScaleFactor: 1, mobile: false });
  await send("Page.navigate", { url: pageUrl });
  for (;;) {
    await new Promise((r) => setTimeout(r, 250));
    const r = await send("Runtime.evaluate", { expression: "JSON.stringify(window.femservoViewerState || null)", returnByValue: true });
    lastState = JSON.parse(r.result.value || "null");
    if (lastState && lastState.mesh.updates >= minUpdates && lastState.cloud.updates >= minUpdates &&
        lastState.features.updates >= minUpdates && lastState.renders > 10) break;
  }
  await new Promise((r) => setTimeout(r, 500));  // a few more frames drawn
  const r = await send("Runtime.evaluate", { expression: "JSON.stringify(window.femservoViewerState)", returnByValue: true });
  lastState = JSON.parse(r.result.value);
  const shot = await send("Page.captureScreenshot", { format: "png" });
  const png = Buffer.from(shot.data, "base64");
  if (shotPath) fs.writeFileSync(shotPath, png);
  console.log(JSON.stringify({ state: lastState, pixels: countPixels(decodePng(png)), screenshot: shotPath }));
  cleanup(0);
}

// A minimal PNG decoder (8-bit RGB or RGBA, no interlace: what Chromium writes).
function decodePng(buf) {
  let off = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off), type = buf.toString("ascii", off + 4, off + 8), data = buf.subarray(off + 8, off + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error("PNG: not 8-bit non-interlaced");
      channels = { 2: 3, 6: 4 }[data[9]];
      if (!channels) throw new Error(`PNG: colour type ${data[9]}`);
    } else if (type === "IDAT") idat.push(data);
    off += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat)), stride = width * channels, out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0, b = y ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y ? out[(y - 1) * stride + x - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][f];
      out[y * stride + x] = (line[x] + pred) & 255;
    }
  }
  return { width, height, channels, data: out };
}

// Pixels of the 3D view (left of the side panel, below the bar) that are not its background (#1d1f24).
function countPixels(img) {
  let nonBackground = 0, total = 0;
  const colours = new Set();
  for (let y = 40; y < img.height - 45; ++y) {
    for (let x = 0; x < img.width - 430; ++x) {
      const i = (y * img.width + x) * img.channels, r = img.data[i], g = img.data[i + 1], b = img.data[i + 2];
      ++total;
      if (Math.abs(r - 0x1d) + Math.abs(g - 0x1f) + Math.abs(b - 0x24) > 30) { ++nonBackground; colours.add((r >> 4) << 8 | (g >> 4) << 4 | (b >> 4)); }
    }
  }
  return { width: img.width, height: img.height, scene_pixels: total, non_background: nonBackground, colours: colours.size };
}
