// A Foxglove WebSocket client (the npm @foxglove/ws-protocol one, over the npm
// `ws` socket) against femservo_viewer: connects, subscribes to every
// advertised channel, decodes each message (JSON) and checks it against the
// JSON Schema its channel advertised. Prints one JSON line:
//   {channels: {topic: {schemaName, messages, invalid, first_error, rate_hz}}, ...}
// Usage: node foxglove_client_check.js ws://127.0.0.1:PORT/ SECONDS [MODULES_DIR]
"use strict";
const path = require("path");
const modules = process.argv[4] || path.join(__dirname, "../../third_party/npm/node_modules");
const { FoxgloveClient } = require(path.join(modules, "@foxglove/ws-protocol"));
const WebSocket = require(path.join(modules, "ws"));

// The subset of JSON Schema the viewer's schemas use: type, properties, required, items.
function validate(schema, value, where) {
  const t = schema.type;
  const ok = t === undefined ||
    (t === "object" && value !== null && typeof value === "object" && !Array.isArray(value)) ||
    (t === "array" && Array.isArray(value)) || (t === "string" && typeof value === "string") ||
    (t === "number" && typeof value === "number") || (t === "integer" && Number.isInteger(value)) ||
    (t === "boolean" && typeof value === "boolean");
  if (!ok) return `${where}: expected ${t}, got ${JSON.stringify(value)?.slice(0, 40)}`;
  if (t === "object") {
    for (const r of schema.required || []) if (!(r in value)) return `${where}: no ${r}`;
    for (const [k, s] of Object.entries(schema.properties || {})) {
      if (k in value) { const e = validate(s, value[k], `${where}.${k}`); if (e) return e; }
    }
  }
  if (t === "array" && schema.items) {
    for (let i = 0; i < value.length; ++i) { const e = validate(schema.items, value[i], `${where}[${i}]`); if (e) return e; }
  }
  if (schema.contentEncoding === "base64" && !/^[A-Za-z0-9+/]*={0,2}$/.test(value)) return `${where}: not base64`;
  return null;
}

const url = process.argv[2], seconds = Number(process.argv[3] || 5);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const channels = {}, bySub = new Map();
const result = { serverInfo: null, channels, errors: [] };
let t0 = null;
client.on("serverInfo", (info) => { result.serverInfo = info; });
client.on("advertise", (list) => {
  for (const ch of list) {
    const entry = { schemaName: ch.schemaName, encoding: ch.encoding, messages: 0, invalid: 0, first_error: null,
                    bytes: 0, first: null, last: null, schema: JSON.parse(ch.schema) };
    channels[ch.topic] = entry;
    bySub.set(client.subscribe(ch.id), entry);
  }
  t0 = Date.now();
  setTimeout(finish, 1000 * seconds);
});
client.on("message", ({ subscriptionId, data }) => {
  const e = bySub.get(subscriptionId);
  if (!e) return;
  const now = Date.now();
  e.messages++; e.bytes += data.byteLength; e.first ??= now; e.last = now;
  let msg = null;
  try { msg = JSON.parse(Buffer.from(data.buffer, data.byteOffset, data.byteLength).toString("utf8")); } catch (err) {}
  const why = msg === null ? "not JSON" : validate(e.schema, msg, e.schemaName);
  if (why) { e.invalid++; e.first_error ??= why; }
  if (e.schemaName === "foxglove.PointCloud" && msg && !why) {
    const bytes = Buffer.from(msg.data, "base64").length;
    if (bytes % msg.point_stride !== 0) { e.invalid++; e.first_error ??= "data not a whole number of points"; }
    e.points = bytes / msg.point_stride;
  }
});
client.on("error", (err) => result.errors.push(String(err && err.message || err)));
function finish() {
  for (const e of Object.values(channels)) {
    e.rate_hz = e.messages > 1 ? (e.messages - 1) / ((e.last - e.first) / 1000) : 0;
    delete e.schema; delete e.first; delete e.last;
  }
  result.seconds = (Date.now() - t0) / 1000;
  console.log(JSON.stringify(result));
  client.close();
  process.exit(0);
}
setTimeout(() => { result.errors.push("no advertise within 10 s"); console.log(JSON.stringify(result)); process.exit(1); }, 10000 + 1000 * seconds);
