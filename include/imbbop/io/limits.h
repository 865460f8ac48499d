// Every limit imbbop puts on its input, its budgets and its messages, in one place (README.md,
// "Limits and guarantees", documents them). An input beyond a limit is an error, never a crash.
#pragma once

#include <cstddef>
#include <cstdint>

namespace imbbop::limits {

// --- input files ------------------------------------------------------------------------------

// Largest server.conf / player.conf read (--conf, --player-conf), in bytes (16 MiB).
inline constexpr std::size_t kMaxConfBytes = std::size_t{16} << 20;

// Largest conformance trace read (imbbop conformance), in bytes (256 MiB).
inline constexpr std::size_t kMaxTraceBytes = std::size_t{256} << 20;

// Largest game log read (imbbop view), in bytes (512 MiB: a whole 6,000-cycle ULG6 game with 22
// players is about 14 MB, its JSON log about 45 MB).
inline constexpr std::size_t kMaxReplayBytes = std::size_t{512} << 20;

// Most shows (frames) read from one game log or recorded in one replay, in frames (a full game
// with extra time and penalties has fewer than 20,000; a frame takes about 1.5 kB in memory).
inline constexpr std::size_t kMaxReplayFrames = 200000;

// Most distinct play mode names in one game log, in names (rcssserver has 52).
inline constexpr std::size_t kMaxReplayModes = 256;

// --- nesting ----------------------------------------------------------------------------------

// Deepest nesting of parentheses in one protocol command (player, trainer), in levels
// ("(dash 100)" is 1, "(move (ball) 0 0)" is 2); rcssserver's own commands need at most 3.
inline constexpr int kMaxCommandDepth = 64;

// Deepest nesting of arrays and objects in one JSON record of a trace, in levels (a record
// object is 1; the recorded traces need at most 5).
inline constexpr int kMaxJsonDepth = 64;

// --- budgets ----------------------------------------------------------------------------------

// Most simulator cycles per pairing (a pairing's attempts are counted in int), in cycles.
inline constexpr std::int64_t kMaxCyclesPerPairing = 2147483647;

// Most simulator cycles one command may run in total over all its studies, in cycles (10^11:
// a day on a large machine; a study keeps one result per 10^5 cycles, so at most 10^6 results).
inline constexpr std::int64_t kMaxTotalCycles = 100000000000;

// --- threads ----------------------------------------------------------------------------------

// Most worker threads any --threads accepts, in threads.
inline constexpr int kMaxThreads = 256;

// --- messages ---------------------------------------------------------------------------------

// Most characters of user input quoted in one error or warning, in characters (then "...").
inline constexpr std::size_t kMaxQuotedChars = 80;

// Most characters of one whole error line, in characters (then "..."); the last guard after
// kMaxQuotedChars, e.g. for a message a library gave.
inline constexpr std::size_t kMaxMessageChars = 1000;

// Most repeated warnings of one kind named (e.g. unknown conf keys); the rest are counted.
inline constexpr std::size_t kMaxNamedWarnings = 10;

}  // namespace imbbop::limits
