// What both MCAP checks need: zstd for the chunks, a file as @mcap/core's
// readable, and the checksum the C++ tests compute the same way.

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
