// The imbbop program's subcommands. Each Add* registers one subcommand on the root app.
#pragma once

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace imbbop::cli {

// Exit statuses shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // checked and failed (e.g. a trace beyond tolerance)
inline constexpr int kExitBadInput = 2;  // bad input: unknown option, unreadable file, ...

// Bad input: main prints "imbbop: error: <what>" and exits with kExitBadInput.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A completed check that failed: main exits with kExitFailed without printing more.
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void AddDemo(CLI::App& app);
void AddParams(CLI::App& app);
void AddConformance(CLI::App& app);
void AddShot(CLI::App& app);
void AddBreakaway(CLI::App& app);
void AddReproduce(CLI::App& app);
void AddView(CLI::App& app);
void AddMatch(CLI::App& app);
void AddGames(CLI::App& app);

}  // namespace imbbop::cli
