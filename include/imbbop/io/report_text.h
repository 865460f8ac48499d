// Numbers as the text reports (the shot command's text and picture) write them.
#pragma once

#include <string>

#include "imbbop/geom/vec2.h"

namespace imbbop::io {

// A time in cycles: whole numbers without decimals ("7", "-0" as "0"), others with two
// ("7.25"), infinity as "never".
std::string CyclesText(double cycles);

// A position (m) as "(x, y)" with two decimals, coordinates within 0.005 of 0 written as 0.00.
std::string PositionText(Vec2 p);

}  // namespace imbbop::io
