// imbbop view: one self-contained HTML page replaying game logs and breakaway trials, with the
// models' reasoning overlaid (docs/viewer-format.md; the page itself is tools/imbbop/view/).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "checks.h"
#include "commands.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/result_set.h"
#include "imbbop/experiment/trial_replays.h"
#include "imbbop/io/escape.h"
#include "imbbop/io/input_file.h"
#include "imbbop/io/limits.h"
#include "imbbop/io/rcg_read.h"
#include "imbbop/io/replay_json.h"
#include "sim_options.h"
#include "viewer_assets.h"

namespace imbbop::cli {
namespace {

using nlohmann::json;

struct ViewArgs {
  std::vector<std::string> files;
  std::string out;
  int serve = -1;  // port; -1: write the page instead
  int max_trials = 500;
  SimOptions sim{{"era1999"}, "", {}, ""};
  double start_distance = experiment::TrialSetup{}.start_distance;
  int trial_limit = experiment::TrialSetup{}.trial_cycle_limit;
};

// NAME.annotations.json beside NAME.rcg (or beside any FILE: FILE.annotations.json).
std::string AnnotationsPath(const std::string& path) {
  const std::filesystem::path p(path);
  std::filesystem::path a = p;
  a.replace_extension(".annotations.json");
  return a.string();
}

// The annotations beside path, null if there are none; throws InputError for a file that is
// there but not an annotations object.
json ReadAnnotations(const std::string& path) {
  const std::string a = AnnotationsPath(path);
  std::error_code ec;
  if (!std::filesystem::exists(a, ec)) return nullptr;
  std::string text;
  try {
    text = io::ReadInputFile(a, limits::kMaxReplayBytes);
  } catch (const io::InputFileError& e) {
    throw InputError(e.what());
  }
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(fmt::format("{}: not JSON", io::Escaped(a)));
  if (!j.is_object() || j.value("format", "") != "imbbop-annotations" ||
      j.value("version", 0) != 1 || !j.contains("cycles") || !j["cycles"].is_array()) {
    throw InputError(
        fmt::format("{}: not an imbbop annotations file (format imbbop-annotations, version 1)",
                    io::Escaped(a)));
  }
  return j;
}

// Reads every input into replays; the inputs that fail go to errors (path, one-line message).
void ReadInputs(const ViewArgs& a, const experiment::TrialSetup& setup, const Params& params,
                std::vector<experiment::ViewReplay>& replays, json& errors) {
  for (const std::string& path : a.files) {
    try {
      std::string text;
      try {
        text = io::ReadInputFile(path, limits::kMaxReplayBytes);
      } catch (const io::InputFileError& e) {
        throw InputError(e.what());
      }
      if (experiment::IsTrialsFile(text)) {
        std::vector<experiment::ViewReplay> trials =
            experiment::TrialsForView(path, text, params, setup, a.max_trials);
        for (experiment::ViewReplay& v : trials) replays.push_back(std::move(v));
        continue;
      }
      experiment::ViewReplay v;
      v.replay = io::ReadReplay(text, path);
      v.annotations = ReadAnnotations(path);
      v.trial = nullptr;
      replays.push_back(std::move(v));
    } catch (const std::exception& e) {
      errors.push_back(
          {{"path", path}, {"message", io::Escaped(e.what(), limits::kMaxMessageChars)}});
    }
  }
}

// Replaces the one occurrence of from in s by to (std::logic_error if the template lacks it).
void ReplaceOnce(std::string& s, std::string_view from, std::string_view to) {
  const std::size_t at = s.find(from);
  if (at == std::string::npos) {
    throw std::logic_error(fmt::format("viewer template lacks {}", from));
  }
  s.replace(at, from.size(), to);
}

// The page: the viewer with its styles, script and data inlined.
std::string Page(const json& data) {
  std::string d = data.dump();
  // inside <script type="application/json"> only "</script" could end the element early;
  // escaping every '<' (JSON reads \u003c back as '<') rules it out
  std::string escaped;
  escaped.reserve(d.size() + d.size() / 64);
  for (const char c : d) {
    if (c == '<') {
      escaped += "\\u003c";
    } else {
      escaped += c;
    }
  }
  std::string page = kViewerHTML;
  // data last: it is the largest and must not be searched for the other placeholders
  ReplaceOnce(page, "/*IMBBOP_CSS*/", kViewerCSS);
  ReplaceOnce(page, "/*IMBBOP_JS*/", kViewerJS);
  ReplaceOnce(page, "/*IMBBOP_DATA*/", escaped);
  return page;
}

// Writes text to path atomically (path.tmp.PID, then a rename over path).
void WritePage(const std::string& path, const std::string& text) {
  const std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  try {
    experiment::WriteNewFile(tmp, text);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("--out {}: {}", io::Escaped(path), e.what()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(fmt::format("--out {}: cannot write it: {}", io::Escaped(path), ec.message()));
  }
}

// Sends all of text on fd; false if the peer went away.
bool SendAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::send(fd, text.data(), text.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// Serves page at http://127.0.0.1:port/ until killed (port 0: any free port). Each request is
// read with a 5 s timeout and at most 16 KiB; GET / (or /index.html) answers the page, anything
// else 404 or 405.
[[noreturn]] void Serve(int port, const std::string& page, const std::string& shown) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0)
    throw InputError(fmt::format("--serve: cannot open a socket: {}", std::strerror(errno)));
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(fd, 16) != 0) {
    const int err = errno;
    ::close(fd);
    throw InputError(fmt::format("--serve {}: cannot listen on 127.0.0.1:{}: {}", port, port,
                                 std::strerror(err)));
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  fmt::print("serving {} at http://127.0.0.1:{}/ (Ctrl-C stops)\n", shown, ntohs(addr.sin_port));
  std::fflush(stdout);
  const std::string ok = fmt::format(
      "HTTP/1.1 200 OK\r\nContent-Type: text/html; charset=utf-8\r\nContent-Length: {}\r\n"
      "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
      page.size());
  for (;;) {
    const int c = ::accept4(fd, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) continue;  // EINTR, ECONNABORTED, ...: keep serving
    timeval tv{5, 0};
    ::setsockopt(c, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(c, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    std::string req;
    char buf[4096];
    while (req.find("\r\n\r\n") == std::string::npos && req.size() < 16384) {
      const ssize_t n = ::recv(c, buf, sizeof buf, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      req.append(buf, static_cast<std::size_t>(n));
    }
    const std::string_view line = std::string_view(req).substr(0, req.find("\r\n"));
    if (line.rfind("GET / ", 0) == 0 || line.rfind("GET /index.html ", 0) == 0) {
      if (SendAll(c, ok)) SendAll(c, page);
    } else if (line.rfind("GET ", 0) == 0) {
      SendAll(c, "HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
    } else if (!line.empty()) {
      SendAll(c,
              "HTTP/1.1 405 Method Not Allowed\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
    }
    ::close(c);
  }
}

void RunView(const ViewArgs& a) {
  if (a.max_trials < 1 || a.max_trials > 100000) {
    throw InputError("--max-trials must be in [1, 100000]");
  }
  if (!(a.start_distance > 5.0 && a.start_distance <= 50.0)) {
    throw InputError("--start-distance must be in (5, 50]");
  }
  if (a.trial_limit < 1 || a.trial_limit > 100000) {
    throw InputError("--trial-limit must be in [1, 100000]");
  }
  experiment::TrialSetup setup;
  setup.start_distance = a.start_distance;
  setup.trial_cycle_limit = a.trial_limit;
  const SimParams sim = BuildParams(a.sim, a.sim.profiles.front());
  PrintWarnings(sim.warnings);

  std::vector<experiment::ViewReplay> replays;
  json errors = json::array();
  ReadInputs(a, setup, sim.params, replays, errors);
  json data = {{"format", "imbbop-view"}, {"version", 1}, {"errors", errors}};
  json& list = data["replays"] = json::array();
  for (const experiment::ViewReplay& v : replays)
    list.push_back(io::ReplayToJson(v.replay, v.annotations, v.trial));
  const std::string page = Page(data);

  const std::string shown =
      a.files.size() == 1 ? a.files.front() : fmt::format("{} files", a.files.size());
  if (a.serve < 0) {
    const std::string out = a.out.empty() ? a.files.front() + ".html" : a.out;
    WritePage(out, page);
    fmt::print("{}\n", out);
    std::fflush(stdout);
  }
  if (!errors.empty()) {
    // the page shows every message; the first is the error line, the rest follow it
    for (std::size_t i = 1; i < errors.size(); ++i) {
      fmt::print(stderr, "imbbop: error: {}\n", errors[i]["message"].get<std::string>());
    }
    throw InputError(errors[0]["message"].get<std::string>());
  }
  if (a.serve >= 0) Serve(a.serve, page, shown);
}

}  // namespace

void AddView(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand(
      "view",
      "Watch game logs and breakaway trials in a browser: writes one self-contained HTML page\n"
      "(no network needed) and prints its path, or serves it with --serve. FILE is an\n"
      "rcssserver game log (text ULG5 or ULG6, or the JSON log; the real server's or imbbop's)\n"
      "or a breakaway --trials file (CSV or JSON Lines), whose trials are played again from\n"
      "their seeds with the parameters given here (they must be the study's: a trial that\n"
      "replays otherwise than its record is an error). NAME.annotations.json beside NAME.rcg\n"
      "(imbbop breakaway --rcg DIR --annotate) overlays the striker's reasoning. Keys in the\n"
      "page: space play/pause, arrows step, n/p next/previous event, ? for the rest.\n"
      "An input that cannot be read is listed in the page and is an error (exit 2).");
  sub->add_option("files", a->files, "Game logs (.rcg) and trial files (.csv, .jsonl)")
      ->type_name("FILE")
      ->required()
      ->check(NonEmpty());
  sub->add_option("--out", a->out, "Write the page here (default: the first FILE + .html)")
      ->type_name("PAGE")
      ->check(NonEmpty());
  sub->add_option("--serve", a->serve,
                  "Serve the page on http://127.0.0.1:PORT/ instead of writing it (0: any free "
                  "port; the address is printed)")
      ->type_name("PORT")
      ->transform(Integer<int>(0, 65535));
  sub->add_option("--max-trials", a->max_trials,
                  "At most this many trials of a trials file, taken in turn from each pairing "
                  "and cause")
      ->type_name("N")
      ->transform(Integer<int>())
      ->capture_default_str();
  AddSimOptions(*sub, a->sim);
  sub->add_option("--start-distance", a->start_distance,
                  "The study's --start-distance (m), for trials files")
      ->type_name("M")
      ->capture_default_str();
  sub->add_option("--trial-limit", a->trial_limit, "The study's --trial-limit, for trials files")
      ->type_name("N")
      ->transform(Integer<int>())
      ->capture_default_str();
  sub->callback([a] { RunView(*a); });
}

}  // namespace imbbop::cli
