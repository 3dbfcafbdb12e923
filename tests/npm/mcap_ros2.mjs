// Reads an MCAP file of the ROS 2 profile as a ROS 2 tool would, knowing no message of its own: the official
// @mcap/core reader (indexed, CRCs checked), and every message decoded by @foxglove/rosmsg2-serialization from
// the ros2msg text in the file's schema, parsed by @foxglove/rosmsg. Prints, per topic, its schema and each
// message (byte fields as [length, checksum]) and the QoS its channel says it was offered with; exits 1, on stderr,
// at the first thing a ROS 2 reader would refuse: another profile, a channel that is not CDR or lacks the profile's
// required offered_qos_profiles, a schema that is not ros2msg or does not parse, a message that does not decode or
// leaves bytes unread.
// Usage: node mcap_ros2.mjs FILE

import { readFile } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompressHandlers, plain, readableOf } from "./mcap_support.mjs";

async function main() {
  const bytes = new Uint8Array(await readFile(process.argv[2]));
  const reader = await McapIndexedReader.Initialize({ readable: readableOf(bytes), decompressHandlers });
  if (reader.header.profile !== "ros2") throw new Error(`profile '${reader.header.profile}', not ros2`);
  const readers = new Map();
  const topics = {};
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (channel.messageEncoding !== "cdr") throw new Error(`${channel.topic}: message encoding ${channel.messageEncoding}`);
    if (!schema || schema.encoding !== "ros2msg") throw new Error(`${channel.topic}: no ros2msg schema`);
    const qos = channel.metadata.get("offered_qos_profiles");
    if (!qos) throw new Error(`${channel.topic}: no offered_qos_profiles (required by the ros2 profile)`);
    const text = new TextDecoder().decode(schema.data);
    readers.set(channel.id, new MessageReader(parse(text, { ros2: true })));
    topics[channel.topic] = { schema: schema.name, qos, messages: [] };
  }
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(m.channelId);
    const decoder = readers.get(m.channelId);
    const message = decoder.readMessage(m.data);
    const unread = m.data.length - decoder.lastReadByteLength();
    if (unread !== 0) throw new Error(`${channel.topic}: ${unread} bytes the definition does not account for`);
    topics[channel.topic].messages.push({
      sequence: m.sequence, log_time: m.logTime.toString(), publish_time: m.publishTime.toString(), message: plain(message),
    });
  }
  console.log(JSON.stringify({ profile: reader.header.profile, topics }));
}

main().catch((error) => {
  console.error(`mcap_ros2: ${error.message}`);
  process.exit(1);
});
