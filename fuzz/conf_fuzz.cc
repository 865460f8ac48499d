// libFuzzer target: server.conf / player.conf text (src/io/server_conf.cc). A bad file must
// throw ConfError and leave the parameters unchanged; a good one must give parameters that
// format (FormatServerConf) without error. Seeds: tests/data/conf.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/io/server_conf.h"
#include "imbbop/sim/params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  imbbop::Params params = imbbop::Params::Rcss19();
  std::vector<std::string> warnings;
  try {
    imbbop::io::ApplyConfText(text, "fuzz.conf", params, warnings);
  } catch (const imbbop::io::ConfError&) {
    // a failed file changes nothing
    if (imbbop::io::FormatServerConf(params) !=
        imbbop::io::FormatServerConf(imbbop::Params::Rcss19())) {
      std::abort();
    }
    return 0;
  }
  (void)imbbop::io::FormatServerConf(params);
  return 0;
}
