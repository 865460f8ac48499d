// libFuzzer target: player and trainer command text (src/io/protocol.cc). A malformed command
// must throw ProtocolError; anything else (a crash, a sanitizer report, another exception) is a
// bug. Seeds: fuzz/corpus/protocol (commands taken from tests/data/traces).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "imbbop/io/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)imbbop::io::ParsePlayerCommands(text);
  } catch (const imbbop::io::ProtocolError&) {
  }
  try {
    (void)imbbop::io::ParseTrainerCommand(text);
  } catch (const imbbop::io::ProtocolError&) {
  }
  return 0;
}
