// Parsing rcssserver's client and trainer command text ("(dash 100 45)", "(move (ball) 1 2)").
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/sim/step.h"

namespace imbbop::io {

// A command that is not well-formed or not known: what() says which and why.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One player command as the simulator acts on it.
struct ClientCommand {
  enum class Kind { kBody, kTurnNeck, kChangeView, kSynchSee, kIgnored };
  Kind kind = Kind::kIgnored;
  BodyCommand body;                           // for kBody
  double neck_moment = 0;                     // deg, for kTurnNeck
  ViewWidth view_width = ViewWidth::kNormal;  // for kChangeView
  int view_quality = 0;                       // for kChangeView: 1 high, -1 low, 0 not given
  std::string name;                           // the command's name as sent ("dash", "say", ...)
};

// The commands of one datagram from a player, in order (a datagram may hold several, e.g.
// "(turn_neck 90)(turn 45)"). Commands without physical effect (say, change_view, done, ...)
// are kIgnored. Throws ProtocolError for a malformed or unknown command.
std::vector<ClientCommand> ParsePlayerCommands(std::string_view text);

// One trainer command.
struct TrainerCommand {
  enum class Kind { kMoveBall, kMovePlayer, kChangeMode, kStart, kIgnored };
  Kind kind = Kind::kIgnored;
  std::string team;       // kMovePlayer: the team name
  int unum = 0;           // kMovePlayer
  Vec2 pos;               // m, global
  bool has_body = false;  // kMovePlayer: body given (deg)
  double body = 0.0;
  bool has_vel = false;  // velocity given (m/cycle)
  Vec2 vel;
  PlayMode mode = PlayMode::kNull;  // kChangeMode
};

// Parses one trainer command; throws ProtocolError for a malformed or unknown one.
TrainerCommand ParseTrainerCommand(std::string_view text);

}  // namespace imbbop::io
