// How rcssserver 19 reads a real number from its server.conf or its command line: its
// configuration parser is boost::spirit classic's real_p, which does not round correctly — the
// integer part and the fraction's digits are accumulated as integers and the fraction scaled by
// pow(10, -digits) (then pow(10, exponent)): "0.3" is 3 * 0.1 = 0.30000000000000004. A server
// that has its ~/.rcssserver/server.conf (every run after the first) runs with those values.
#pragma once

#include <optional>
#include <string_view>

namespace imbbop {

// The value rcssserver's configuration parser gives text (an optional sign, digits, an
// optional fraction, an optional exponent), or nullopt if text is not such a number.
std::optional<double> ServerReal(std::string_view text);

// value as the server has it after writing it to its server.conf (6 significant digits, as
// std::ostream prints a double) and reading it back with ServerReal.
double ServerConfRoundTrip(double value);

}  // namespace imbbop
