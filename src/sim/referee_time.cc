// TimeRef (rcssserver src/referee.cpp TimeRef::analyse, src/stadium.cpp Stadium::callHalfTime):
// half time after each half_time of play time, the extra halves after a draw, time over after
// the normal (and extra) halves. Memory: TimeRefState. The kick-off of the next half is the
// trainer's (start), Stadium::kickOff (TrainerStart in step.cc). A draw at the end with
// penalty_shoot_outs on is left to PenaltyRef (referee_penalty.cc), as in the server.
#include <algorithm>
#include <cmath>

#include "referee.h"

namespace imbbop::detail {

namespace time_ref {
namespace {

void TimeUp(const Params& params, World& w) {
  ChangePlayMode(params, w, PlayMode::kTimeOver);
}

bool TeamPresent(const World& w, Side side) {
  return std::any_of(w.players.begin(), w.players.end(),
                     [&](const Player& p) { return p.enabled && p.side == side; });
}

// Stadium::callHalfTime, then TimeRef's placePlayersInTheirField
void CallHalfTime(const Params& params, World& w, int count) {
  const Side side = count % 2 == 0 ? Side::kLeft : Side::kRight;
  const int normal_halves = static_cast<int>(params.nr_normal_halfs);
  w.ball_catcher = -1;
  PlaceBall(params, w, PlayMode::kBeforeKickOff, side, {0.0, 0.0});
  if (count < normal_halves) {
    w.time = params.half_time_cycles() * count;
  } else {
    w.time = params.half_time_cycles() * normal_halves +
             params.extra_half_time_cycles() * (count - normal_halves);
  }
  // only the stamina capacity comes back, at the start of the extra halves
  if (count == normal_halves) {
    for (Player& p : w.players) {
      if (p.enabled) p.capacity = params.stamina_capacity;
    }
  }
  // (the wind's half-time flip: wind is not simulated)
  PlacePlayersInTheirField(params, w);
}

}  // namespace

void Analyse(const Params& params, World& w, Events&) {
  const PlayMode pm = w.play_mode;
  if (pm == PlayMode::kBeforeKickOff || pm == PlayMode::kTimeOver || IsStoppage(pm)) return;
  const int half = params.half_time_cycles();
  if (half <= 0) return;  // no halves: time is ignored
  const int normal_halves = static_cast<int>(params.nr_normal_halfs);
  // within the first half nothing below can happen (every limit is a whole half or more)
  if (w.time < half && normal_halves >= 1) return;
  int& count = w.referee.time.half_time_count;
  const int normal = half * normal_halves;
  const int extra = params.extra_half_time_cycles();
  const int maximum = normal + extra * static_cast<int>(params.nr_extra_halfs);
  const bool level = w.score[0] == w.score[1];
  if (w.time >= maximum) {
    if (params.penalty_shoot_outs != 0.0 && level) return;  // PenaltyRef's (referee.cpp:520)
    TimeUp(params, w);
    return;
  }
  if (w.time >= normal) {
    const int extra_count = count + 1 - normal_halves;
    if (!TeamPresent(w, Side::kLeft) || !TeamPresent(w, Side::kRight)) {
      TimeUp(params, w);  // time_up_without_a_team
    } else if (params.golden_goal != 0.0 && !level) {
      TimeUp(params, w);
    } else if (w.time >= normal + extra * extra_count) {
      if (extra_count == 0 && !level) {
        TimeUp(params, w);
      } else {
        ++count;  // time_extended
        CallHalfTime(params, w, count);
      }
    }
    return;
  }
  if (w.time >= half * (count + 1)) {
    ++count;  // half_time
    CallHalfTime(params, w, count);
  }
}

}  // namespace time_ref
}  // namespace imbbop::detail
