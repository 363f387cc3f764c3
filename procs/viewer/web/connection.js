// The page's side of the Foxglove WebSocket protocol, with the npm
// @foxglove/ws-protocol client: subscribes to every advertised channel it
// knows, decodes the JSON messages, reconnects when the server goes away.
import FoxgloveClient from "/vendor/@foxglove/ws-protocol/dist/esm/src/FoxgloveClient.js";

const decoder = new TextDecoder();
const encoder = new TextEncoder();

export class Connection {
  // onMessage(topic, msg), onState(text, connected), onChannels(list of topics)
  constructor(url, topics, { onMessage, onState, onChannels }) {
    this.url = url;
    this.topics = new Set(topics);
    this.onMessage = onMessage;
    this.onState = onState;
    this.onChannels = onChannels;
    this.controlChannel = null;
    this.connect();
  }

  connect() {
    const ws = new WebSocket(this.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    const client = new FoxgloveClient({ ws });
    this.client = client;
    this.controlChannel = null;
    const bySubscription = new Map();
    let capabilities = [];
    client.on("open", () => this.onState("connected", true));
    client.on("serverInfo", (info) => { capabilities = info.capabilities || []; });
    client.on("advertise", (channels) => {
      for (const ch of channels) {
        if (this.topics.has(ch.topic)) bySubscription.set(client.subscribe(ch.id), ch.topic);
      }
      this.onChannels([...bySubscription.values()]);
      if (capabilities.includes("clientPublish") && this.controlChannel === null) {
        this.controlChannel = client.advertise({ topic: "/femservo/playback/control", encoding: "json",
                                                 schemaName: "femservo.PlaybackCommand" });
      }
    });
    client.on("message", ({ subscriptionId, data }) => {
      const topic = bySubscription.get(subscriptionId);
      if (topic === undefined) return;
      let msg;
      try { msg = JSON.parse(decoder.decode(data)); } catch (e) { return; }
      this.onMessage(topic, msg);
    });
    client.on("close", () => {
      this.onState("disconnected, retrying", false);
      setTimeout(() => this.connect(), 1000);
    });
    client.on("error", () => {});
  }

  // A timeline command to a server playing a log.
  send(command) {
    if (this.controlChannel === null) return;
    this.client.sendMessage(this.controlChannel, encoder.encode(JSON.stringify(command)));
  }
}

// Standard base64 to bytes.
export function bytesOf(base64) {
  const s = atob(base64);
  const b = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) b[i] = s.charCodeAt(i);
  return b;
}
