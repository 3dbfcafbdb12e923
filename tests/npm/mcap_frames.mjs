// Decodes every message of an MCAP file with the schemas the file itself
// carries (protobuf FileDescriptorSets, through protobufjs) after reading it
// with the official @mcap/core indexed reader, and prints per message what a
// test compares with what was recorded. Usage: node mcap_frames.mjs FILE

import { readFile } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { checksum, decompressHandlers, readableOf } from "./mcap_support.mjs";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";

function summary(object) {
  const out = {};
  for (const [key, value] of Object.entries(object)) {
    if (value instanceof Uint8Array) out[key] = checksum(value);
    else if (key === "timestamp") out[key] = [Number(value.seconds ?? 0), value.nanos ?? 0];
    else out[key] = value;
  }
  return out;
}

async function main() {
  const bytes = new Uint8Array(await readFile(process.argv[2]));
  const readable = readableOf(bytes);
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const types = new Map();
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (schema.encoding !== "protobuf") throw new Error(`${channel.topic}: schema encoding ${schema.encoding}`);
    const set = descriptor.FileDescriptorSet.decode(schema.data);
    const root = protobuf.Root.fromDescriptor(set);
    types.set(channel.id, { topic: channel.topic, schema: schema.name, type: root.lookupType(schema.name) });
  }
  const topics = {};
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const { topic, schema, type } = types.get(message.channelId);
    const decoded = type.toObject(type.decode(message.data), { longs: Number, bytes: Uint8Array, defaults: true });
    (topics[topic] ??= { schema, messages: [] }).messages.push({
      sequence: message.sequence,
      logTime: message.logTime.toString(),
      publishTime: message.publishTime.toString(),
      ...summary(decoded),
    });
  }
  console.log(JSON.stringify(topics));
}

main().catch((error) => {
  console.error(`mcap_frames: ${error.message}`);
  process.exit(1);
});
