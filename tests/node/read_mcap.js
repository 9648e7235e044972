// Reads an MCAP file with Foxglove's own libraries and prints what they found as JSON,
// for tests/apps/mcap_export_test.cc: the header, schemas, channels, statistics and
// metadata from the indexed reader (which checks the summary CRC and every chunk's CRC),
// the message count per topic from reading every message back, and the first message of
// every channel decoded against its OMG IDL schema.
//   node read_mcap.js FILE.mcap
"use strict";
const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const fzstd = require("fzstd");

// JSON of decoded values: BigInt as a string, typed arrays as arrays, maps as objects.
function plain(value) {
  if (typeof value === "bigint") return value.toString();
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value instanceof Map) {
    const out = {};
    for (const [k, v] of value) out[String(k)] = plain(v);
    return out;
  }
  if (value !== null && typeof value === "object") {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = plain(v);
    return out;
  }
  return value;
}

async function main() {
  const bytes = fs.readFileSync(process.argv[2]);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) },
  });
  const result = {
    header: reader.header,
    schemas: [],
    channels: [],
    statistics: plain(reader.statistics),
    chunks: reader.chunkIndexes.length,
    metadata: [],
    counts: {},
    first: {},
  };
  const decoders = new Map();
  for (const schema of reader.schemasById.values()) {
    const text = new TextDecoder().decode(schema.data);
    result.schemas.push({ id: schema.id, name: schema.name, encoding: schema.encoding });
    decoders.set(schema.id, new MessageReader(schema.name, parseIDL(text)));
  }
  for (const channel of reader.channelsById.values()) {
    result.channels.push({
      id: channel.id, topic: channel.topic, schemaId: channel.schemaId,
      messageEncoding: channel.messageEncoding,
    });
  }
  for await (const m of reader.readMetadata()) result.metadata.push(plain(m));
  let last = -1n;
  result.log_time_ordered = true;
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    result.counts[channel.topic] = (result.counts[channel.topic] ?? 0) + 1;
    if (message.logTime < last) result.log_time_ordered = false;
    last = message.logTime;
    if (!(channel.topic in result.first)) {
      result.first[channel.topic] = plain(decoders.get(channel.schemaId).readMessage(message.data));
    }
  }
  process.stdout.write(JSON.stringify(result, null, 1) + "\n");
}

main().catch((error) => {
  process.stderr.write(`read_mcap: ${error.stack ?? error}\n`);
  process.exit(1);
});
