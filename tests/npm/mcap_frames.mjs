// Decodes every message of an MCAP file with the schemas the file itself
// carries (protobuf FileDescriptorSets through protobufjs, or JSON) after reading it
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
  // Each channel's decoder, from its schema: protobuf through the FileDescriptorSet, JSON with a JSON Schema.
  const decoders = new Map();
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    let decode;
    if (schema.encoding === "protobuf" && channel.messageEncoding === "protobuf") {
      const type = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data)).lookupType(schema.name);
      decode = (data) => type.toObject(type.decode(data), { longs: Number, bytes: Uint8Array, defaults: true });
    } else if (schema.encoding === "jsonschema" && channel.messageEncoding === "json") {
      JSON.parse(new TextDecoder().decode(schema.data));  // the schema itself must be JSON
      decode = (data) => JSON.parse(new TextDecoder().decode(data));
    } else {
      throw new Error(`${channel.topic}: schema ${schema.encoding}, messages ${channel.messageEncoding}`);
    }
    decoders.set(channel.id, { topic: channel.topic, schema: schema.name, decode });
  }
  const topics = {};
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const { topic, schema, decode } = decoders.get(message.channelId);
    const decoded = decode(message.data);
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
