#include "python.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>

#include "imbbop/experiment/result_set.h"

namespace imbbop::cli {
namespace {

// s in single quotes for the shell ('\'' for a quote inside)
std::string Quote(const std::string& s) {
  std::string q(1, '\'');
  for (const char c : s) {
    if (c == '\'') {
      q.push_back('\'');
      q.push_back('\\');
      q.push_back('\'');
      q.push_back('\'');
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

// the last non-empty line of a small text file (python's complaint)
std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace

bool RunPython(std::string_view script, const std::vector<std::string>& args,
               std::string_view input, std::string* error) {
  // a private directory (mkdtemp, mode 0700) that nobody else can enter or plant links in;
  // removed on every path out of here
  std::unique_ptr<experiment::PrivateTempDir> tmp;
  try {
    tmp = std::make_unique<experiment::PrivateTempDir>("imbbop-py-");
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  const std::string dir = tmp->path();
  const std::string py = dir + "/script.py";
  const std::string err = dir + "/stderr.txt";
  try {
    experiment::WriteNewFile(py, script);  // O_CREAT|O_EXCL|O_NOFOLLOW
    experiment::WriteNewFile(err, "");
  } catch (const std::exception& e) {
    *error = std::string("cannot write a temporary script: ") + e.what();
    return false;
  }
  std::vector<std::string> pythons;
  if (const char* env = std::getenv("IMBBOP_PYTHON"); env != nullptr && *env != '\0') {
    pythons.emplace_back(env);
  } else {
    pythons = {"/usr/bin/python3", "python3"};
  }
  bool ok = false;
  std::string tried;
  std::string why;
  for (const std::string& interp : pythons) {
    if (!tried.empty()) tried.append(", ");
    tried.append(interp);
    std::string cmd = Quote(interp);
    cmd.push_back(' ');
    cmd.append(Quote(py));
    for (const std::string& a : args) {
      cmd.push_back(' ');
      cmd.append(Quote(a));
    }
    cmd.append(" >/dev/null 2>");
    cmd.append(Quote(err));
    std::fflush(stdout);
    FILE* pipe = ::popen(cmd.c_str(), "w");
    if (pipe == nullptr) continue;
    // a python that exits before reading must not kill us with SIGPIPE
    void (*old)(int) = std::signal(SIGPIPE, SIG_IGN);
    if (!input.empty()) std::fwrite(input.data(), 1, input.size(), pipe);
    const int status = ::pclose(pipe);
    std::signal(SIGPIPE, old);
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (rc == 0) {
      ok = true;
      break;
    }
    if (rc == 126 || rc == 127) continue;  // no such interpreter
    if (rc == kPythonNoMatplotlib) {
      why = "matplotlib cannot be imported by " + tried +
            " (install Debian's python3-matplotlib, see scripts/setup.sh)";
      continue;
    }
    why = interp;
    why.append(" failed: ");
    why.append(LastLine(err));
    break;
  }
  if (!ok) {
    *error = why.empty() ? "no python3 was found (tried " + tried + ")" : why;
  }
  return ok;
}

}  // namespace imbbop::cli
