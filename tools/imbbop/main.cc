// imbbop: the command-line front end of the library.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.h"
#include "imbbop/io/escape.h"
#include "imbbop/io/limits.h"

#ifndef IMBBOP_VERSION
#define IMBBOP_VERSION "unknown"
#endif

namespace {

// A message as an error line shows it: one line, escaped, at most limits::kMaxMessageChars.
std::string Line(const char* what) {
  return imbbop::io::Escaped(what, imbbop::limits::kMaxMessageChars);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace imbbop::cli;
  CLI::App app{
      "imbbop: ideal-model-based behavior outcome prediction (Stone, Riley & Veloso 2000) for\n"
      "simulated robot soccer, on a simulator faithful to rcssserver.\n\n"
      "Exit status: 0 success, 1 a check ran and failed, 2 bad input.",
      "imbbop"};
  app.set_version_flag("--version", IMBBOP_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  AddDemo(app);
  AddParams(app);
  AddConformance(app);
  AddShot(app);
  AddBreakaway(app);
  AddReproduce(app);
  AddView(app);
  AddMatch(app);
  AddGames(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // unknown subcommand or option, missing or malformed argument: one line, exit 2
    std::fflush(stdout);
    const std::vector<std::string> extra = app.remaining();
    if (app.get_subcommands().empty() && !extra.empty()) {
      // CLI11 would only say that a subcommand is required: name the word it did not know
      const bool option = extra.front().rfind('-', 0) == 0;
      fmt::print(stderr, "imbbop: error: unknown {} '{}' (see imbbop --help)\n",
                 option ? "option" : "subcommand", imbbop::io::Escaped(extra.front()));
    } else {
      fmt::print(stderr, "imbbop: error: {} (see imbbop --help)\n", Line(e.what()));
    }
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fflush(stdout);
    fmt::print(stderr, "imbbop: error: {}\n", Line(e.what()));
    return kExitBadInput;
  } catch (const CheckFailed& e) {
    std::fflush(stdout);
    if (*e.what() != '\0') fmt::print(stderr, "imbbop: {}\n", e.what());
    return kExitFailed;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "imbbop: error: {}\n", Line(e.what()));
    return kExitBadInput;
  }
  return kExitOk;
}
