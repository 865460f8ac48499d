// libFuzzer target: conformance traces (src/io/trace.cc), read and replayed through the
// simulator as `imbbop conformance` does. A bad trace must throw TraceError; anything else (a
// crash, a sanitizer report, another exception) is a bug. Seeds: tests/data/traces.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "imbbop/io/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const imbbop::io::Trace trace = imbbop::io::ParseTrace(text, "fuzz.jsonl");
    (void)imbbop::io::ReplayTrace(trace);
  } catch (const imbbop::io::TraceError&) {
  }
  return 0;
}
