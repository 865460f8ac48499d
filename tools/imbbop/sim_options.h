// The parameter options every subcommand that simulates shares: --profile NAME, --conf FILE
// (a server.conf applied over the profile) and --set KEY=VALUE (repeatable, applied last).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "imbbop/sim/params.h"

namespace imbbop::cli {

// The options as typed.
struct SimOptions {
  std::vector<std::string> profiles;  // --profile: the profile names (one unless several allowed)
  std::string conf;                   // --conf: a server.conf path, or empty
  std::vector<std::string> sets;      // --set: KEY=VALUE items, in the order given
  std::string player_conf;            // imbbop params' --player-conf, applied after --conf
};

// Adds --profile (defaulting to opt.profiles; several names only if several), --conf and --set
// to sub. opt must outlive sub's parsing.
void AddSimOptions(CLI::App& sub, SimOptions& opt, bool several = false);

// The parameters one profile gives with the options applied, and what was applied.
struct SimParams {
  Params params;                      // validated
  std::string description;            // e.g. "era1999 + conf server.conf + set ball_decay=0.9"
  std::vector<std::string> warnings;  // the conf's unknown keys, then values with no effect
};

// The profile called profile, then --conf, then each --set (a KEY without "server::" or
// "player::" is a server:: key), validated. Throws InputError (one line naming the option, and
// the file and line) for an unknown profile, an unreadable or malformed conf, a malformed --set,
// an unknown --set key or a value that breaks its check.
SimParams BuildParams(const SimOptions& opt, const std::string& profile);

// " --conf FILE --set KEY=VALUE ..." as a POSIX shell reads the words back ("" if neither given).
std::string SimOptionsWords(const SimOptions& opt);

// A word as a POSIX shell reads it back: quoted if it holds anything but [A-Za-z0-9-_./=:,+@%].
std::string ShellQuote(const std::string& word);

// Prints each warning to stderr as "imbbop: warning: WARNING".
void PrintWarnings(const std::vector<std::string>& warnings);

}  // namespace imbbop::cli
