// Reads an MCAP file with the official @mcap/core readers and prints what they
// found as JSON: the indexed reader (summary, chunk indexes, message indexes,
// footer CRC) and the stream reader (every record in order, chunk CRCs). Either
// one refusing the file is an error, printed on stderr with exit status 1.
// Usage: node mcap_check.mjs FILE

import { readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { checksum, decompressHandlers, readableOf } from "./mcap_support.mjs";

function describe(message) {
  return [message.channelId, message.sequence, message.logTime.toString(), message.publishTime.toString(),
    ...checksum(message.data)];
}

async function main() {
  const bytes = new Uint8Array(await readFile(process.argv[2]));
  const readable = readableOf(bytes);
  const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const indexedMessages = [];
  for await (const m of indexed.readMessages({ validateCrcs: true })) indexedMessages.push(describe(m));

  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const streamed = [];
  let record;
  let sawFooter = false;
  while ((record = stream.nextRecord())) {
    if (record.type === "Message") streamed.push(describe(record));
    if (record.type === "Footer") sawFooter = true;
  }
  if (!stream.done() || !sawFooter) throw new Error("the stream reader did not reach the footer and closing magic");

  const stats = indexed.statistics;
  console.log(JSON.stringify({
    profile: indexed.header.profile,
    library: indexed.header.library,
    schemas: [...indexed.schemasById.values()].map((s) => ({ id: s.id, name: s.name, encoding: s.encoding, size: s.data.length })),
    channels: [...indexed.channelsById.values()].map((c) => ({
      id: c.id, schemaId: c.schemaId, topic: c.topic, messageEncoding: c.messageEncoding,
      metadata: Object.fromEntries(c.metadata),
    })),
    statistics: {
      messageCount: stats.messageCount.toString(),
      chunkCount: stats.chunkCount,
      channelMessageCounts: Object.fromEntries([...stats.channelMessageCounts].map(([k, v]) => [k, v.toString()])),
      messageStartTime: stats.messageStartTime.toString(),
      messageEndTime: stats.messageEndTime.toString(),
    },
    chunkIndexes: indexed.chunkIndexes.length,
    summaryOffsets: [...indexed.summaryOffsetsByOpcode.keys()],
    indexedMessages,
    streamedMessages: streamed,
  }));
}

main().catch((error) => {
  console.error(`mcap_check: ${error.message}`);
  process.exit(1);
});
