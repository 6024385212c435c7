// The libFuzzer entry point over the coshell servant, shared with its corpus replay test.
//
// An input is a sequence of calls, each an operation byte then its arguments:
//
//   call      := op [stretch] argument...
//   op        := a byte: op % 8 is a ServantOperation; 0xf8 and above stretch its text or vector
//   stretch   := a byte s, present when op stretches: the argument is repeated up to (s + 1) × 4096
//                bytes (text) or (s + 1) × 1024 values (vector), past the servant's limits
//   text      := u16 length, little-endian, capped at the bytes left; then that many bytes
//   rank      := an int8, or 0x80 then an int32, little-endian
//   vector    := u16 count, capped at the bytes left / 8; then count raw IEEE doubles
//
// Bytes missing at the end read as zeros.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sot::fuzz {

enum class ServantOperation : std::uint8_t {
  Run,                       // text
  RunAndRead,                // text
  ReadVector,                // text
  CreateOutputVectorSignal,  // text
  CreateInputVectorSignal,   // text
  ReadInputVectorSignal,     // rank
  WriteOutputVectorSignal,   // rank, vector
  Tick,                      // nothing: one engine tick (copies readVector's probes)
};
constexpr std::uint8_t kServantOperations = 8;
constexpr std::uint8_t kFirstStretched = 0xf8;  // rare: a stretched call takes milliseconds

}  // namespace sot::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
