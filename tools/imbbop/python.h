// Running a Python helper script (pictures and figures need python3 with matplotlib).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace imbbop::cli {

// Exit status a helper script uses to say matplotlib cannot be imported (the next interpreter
// is then tried).
inline constexpr int kPythonNoMatplotlib = 3;

// Runs script (the text of a Python program) with args and input on its stdin under the first
// interpreter that works: $IMBBOP_PYTHON, else /usr/bin/python3 (Debian's, where
// python3-matplotlib lives), else python3 on PATH. Returns true on exit status 0; else false
// with a one-line reason in *error. The script is written into a private temporary directory
// (mkdtemp under $TMPDIR or /tmp, mode 0700, never through a link) removed before returning.
bool RunPython(std::string_view script, const std::vector<std::string>& args,
               std::string_view input, std::string* error);

}  // namespace imbbop::cli
