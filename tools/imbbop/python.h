// Running a Python helper script (figures need python3 with matplotlib).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace imbbop::cli {

// Runs script (the text of a Python program) with args under the first interpreter that
// works: $IMBBOP_PYTHON, else /usr/bin/python3 (Debian's, where python3-matplotlib lives),
// else python3 on PATH. Returns true on exit status 0; else false with a one-line reason.
bool RunPython(std::string_view script, const std::vector<std::string>& args, std::string* error);

}  // namespace imbbop::cli
