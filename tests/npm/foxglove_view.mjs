// Connects to a Foxglove WebSocket server with the official client
// (@foxglove/ws-protocol over ws), subscribes to every advertised channel,
// decodes each message with the schema the server advertised (protobuf
// FileDescriptorSets through protobufjs, or JSON), and prints what a test
// compares with the plans: serverInfo, the channels, and per topic a summary
// of each message. Usage: node foxglove_view.mjs ws://HOST:PORT COUNT [SECONDS]
// Stops when every topic but the depth has COUNT messages, or after SECONDS (default 30).

import wsProtocol from "@foxglove/ws-protocol";
import WebSocket from "ws";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";
import { checksum } from "./mcap_support.mjs";

const { FoxgloveClient } = wsProtocol;  // a CommonJS package
const [url, countText, secondsText] = process.argv.slice(2);
const wanted = Number(countText);

function decoderOf(channel) {
  if (channel.encoding === "json" && channel.schemaEncoding === "jsonschema") {
    JSON.parse(channel.schema);  // the schema itself must be JSON
    return (bytes) => JSON.parse(new TextDecoder().decode(bytes));
  }
  if (channel.encoding !== "protobuf" || channel.schemaEncoding !== "protobuf") {
    throw new Error(`${channel.topic}: encoding ${channel.encoding}, schema ${channel.schemaEncoding}`);
  }
  const set = descriptor.FileDescriptorSet.decode(Buffer.from(channel.schema, "base64"));
  const type = protobuf.Root.fromDescriptor(set).lookupType(channel.schemaName);
  return (bytes) => type.toObject(type.decode(bytes), { longs: Number, bytes: Uint8Array, defaults: true });
}

// Bytes as [length, checksum]; a point cloud's points decoded from its own field table.
function summary(decoded) {
  const out = {};
  for (const [key, value] of Object.entries(decoded)) {
    if (value instanceof Uint8Array) out[key] = checksum(value);
    else if (key === "timestamp") out[key] = [Number(value.seconds ?? 0), value.nanos ?? 0];
    else out[key] = value;
  }
  if (decoded.fields && decoded.point_stride) {
    const view = new DataView(decoded.data.buffer, decoded.data.byteOffset, decoded.data.byteLength);
    const offset = (name) => decoded.fields.find((f) => f.name === name).offset;
    out.points = [];
    for (let at = 0; at + decoded.point_stride <= decoded.data.length; at += decoded.point_stride) {
      out.points.push([view.getFloat32(at + offset("x"), true), view.getFloat32(at + offset("y"), true),
                       view.getFloat32(at + offset("z"), true)]);
    }
  }
  return out;
}

const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const result = { serverInfo: null, channels: [], statuses: [], topics: {} };
const bySubscription = new Map();

let finished = false;
function finish(code) {
  if (finished) return;
  finished = true;
  client.close();
  // Exit once the pipe has taken all of it: the summary runs to megabytes.
  process.stdout.write(`${JSON.stringify(result)}\n`, () => process.exit(code));
}

client.on("serverInfo", (info) => { result.serverInfo = info; });
client.on("status", (status) => { result.statuses.push(status); });
client.on("error", (error) => { console.error(`foxglove_view: ${error.message ?? error}`); });
client.on("close", () => finish(1));
client.on("advertise", (channels) => {
  for (const channel of channels) {
    result.channels.push(channel);
    result.topics[channel.topic] = { schema: channel.schemaName, messages: [] };
    bySubscription.set(client.subscribe(channel.id), { topic: channel.topic, decode: decoderOf(channel) });
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const { topic, decode } = bySubscription.get(subscriptionId);
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  result.topics[topic].messages.push({ receiveTime: timestamp.toString(), ...summary(decode(bytes)) });
  const done = Object.entries(result.topics).every(([t, m]) => t === "/camera/depth/image" || m.messages.length >= wanted);
  if (done) finish(0);
});
setTimeout(() => finish(2), Number(secondsText ?? 30) * 1000);
