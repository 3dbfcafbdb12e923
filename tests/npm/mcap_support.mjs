// What the MCAP and CDR checks share: zstd for the chunks, a file as @mcap/core's
// readable, the checksum the C++ tests compute the same way, and decoded
// messages as plain JSON.

import { decompress } from "fzstd";

export const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };

export function readableOf(bytes) {
  return {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
}

// [length, byte sum mod 65521]
export function checksum(bytes) {
  let sum = 0;
  for (const byte of bytes) sum = (sum + byte) % 65521;
  return [bytes.length, sum];
}

// A decoded message as JSON: byte fields as checksums, other typed arrays as arrays, 64-bit integers as strings.
export function plain(value) {
  if (value instanceof Uint8Array) return checksum(value);
  if (ArrayBuffer.isView(value)) return Array.from(value);
  if (typeof value === "bigint") return value.toString();
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === "object") return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  return value;
}
