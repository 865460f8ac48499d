// libFuzzer target: game logs read back for the viewer (src/io/rcg_read.cc: ULG5, ULG6, JSON)
// and turned into the page's data, as `imbbop view` does. A bad log must throw ReplayError;
// anything else (a crash, a sanitizer report, another exception) is a bug. Seeds:
// tests/data/rcg.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "imbbop/io/rcg_read.h"
#include "imbbop/io/replay_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const imbbop::io::Replay r = imbbop::io::ReadReplay(text, "fuzz.rcg");
    (void)imbbop::io::ReplayToJson(r, nullptr, nullptr).dump();
  } catch (const imbbop::io::ReplayError&) {
  }
  return 0;
}
