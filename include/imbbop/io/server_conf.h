// Reading and writing parameters in the syntax rcssserver 19 writes (server.conf, player.conf).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/sim/params.h"

namespace imbbop::io {

// A malformed line or an impossible value: what() is "FILE:LINE: key: problem".
class ConfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Applies the `prefix::key = value` lines of text (file named source in messages) to params.
// Comments (#, //, /* */) and blank lines are skipped. Keys rcssserver knows but the simulator
// does not use go to params.other; unknown keys are appended to warnings as "FILE:LINE: ...".
// Throws ConfError on a malformed line, a non-numeric value for a numeric key, or a value that
// breaks its check (e.g. a negative decay or a zero speed max), or a kept value that could not
// be written back (a control character other than tab, or both ' and " outside one quoted
// string).
void ApplyConfText(std::string_view text, std::string_view source, Params& params,
                   std::vector<std::string>& warnings);

// ApplyConfText on the contents of path; throws ConfError if it cannot be read.
void ApplyConfFile(const std::string& path, Params& params, std::vector<std::string>& warnings);

// Applies one `server::key` / `player::key` option given as name and value text, as a trace
// header or a command line gives them (e.g. "server::ball_speed_max", "2.7"); the same checks.
void ApplyOption(std::string_view key, std::string_view value, std::string_view source,
                 Params& params, std::vector<std::string>& warnings);

// Warnings, one line each, for the values in params that have no effect: a server:: parameter
// the simulator does not simulate (kUnsimulatedParams) whose value differs from base's (the
// profile's), e.g. "server::half_time = 600 is not simulated (halves come with the full
// referee); it has no effect", and a key of params.other whose value differs from rcssserver
// 19's default (the version keys aside). At most max_named are named; one more line counts
// the rest.
std::vector<std::string> UnsimulatedWarnings(const Params& params, const Params& base,
                                             std::size_t max_named = 10);

// params in server.conf syntax, one "# server::name (unit, meaning)" comment and one
// "server::name = value" line per parameter, then the kept other keys (a value quoted when it
// would not read back as one token: in ' unless it holds one, else in "). ApplyConfText of the
// text gives back the same values.
std::string FormatServerConf(const Params& params);

}  // namespace imbbop::io
