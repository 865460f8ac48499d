#include "python.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

bool RunPython(std::string_view script, const std::vector<std::string>& args, std::string* error) {
  namespace fs = std::filesystem;
  std::string name("imbbop-py-");
  name.append(std::to_string(::getpid()));
  const fs::path dir = fs::temp_directory_path() / name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path py = dir / "script.py";
  const fs::path err = dir / "stderr.txt";
  {
    std::ofstream out(py);
    out << script;
    if (!out) {
      *error = "cannot write a temporary script in " + dir.string();
      return false;
    }
  }
  std::vector<std::string> pythons;
  if (const char* env = std::getenv("IMBBOP_PYTHON"); env != nullptr && *env != '\0') {
    pythons.emplace_back(env);
  } else {
    pythons = {"/usr/bin/python3", "python3"};
  }
  bool ok = false;
  std::string why = "no python3 found (tried /usr/bin/python3 and python3 on PATH)";
  for (const std::string& interp : pythons) {
    if (interp.find('/') != std::string::npos && !fs::exists(interp)) continue;
    std::string cmd = Quote(interp);
    cmd.push_back(' ');
    cmd.append(Quote(py.string()));
    for (const std::string& a : args) {
      cmd.push_back(' ');
      cmd.append(Quote(a));
    }
    cmd.append(" </dev/null >/dev/null 2>");
    cmd.append(Quote(err.string()));
    const int rc = std::system(cmd.c_str());
    if (rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0) {
      ok = true;
      break;
    }
    const std::string last = LastLine(err.string());
    why = interp;
    why.append(": ");
    why.append(last.empty() ? std::string("failed") : last);
    if (rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 127) continue;  // not found: next
  }
  fs::remove_all(dir, ec);
  if (!ok) *error = why;
  return ok;
}

}  // namespace imbbop::cli
