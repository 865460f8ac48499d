// The viewer's REPLAY object (docs/viewer-format.md) of an io::Replay.
#pragma once

#include <nlohmann/json.hpp>

#include "imbbop/io/replay.h"

namespace imbbop::io {

// r as the viewer's columnar REPLAY object: title, path, log_format, teams, field (m), modes, n,
// time (cycles), mode, score, ball (m, m/cycle), players (every slot in the game in at least one
// frame, in slot order), state, pos (m), body and neck (deg), stamina; positions and velocities
// rounded to 1e-4, angles to 1e-3, stamina as is. annotations and trial are passed through (null
// stays null).
nlohmann::json ReplayToJson(const Replay& r, const nlohmann::json& annotations,
                            const nlohmann::json& trial);

}  // namespace imbbop::io
