// The view commands: change_view and synch_see (rcssserver 19's Player::change_view, both forms,
// and Player::synch_see). Vision itself is not simulated yet; the view is kept for it and for
// the game log.
#include "imbbop/sim/step.h"

namespace imbbop {

bool ApplyChangeView(World& w, int slot, ViewWidth width, int quality) {
  Player& p = w.players[slot];
  if (!p.enabled) return false;
  // the two-word form with a low quality is refused to a synch_see player (player.cpp, the
  // two-argument change_view); the one-word form always means high quality
  if (quality < 0 && p.synch_see) return false;
  p.view_width = width;
  p.view_high = quality >= 0;
  ++p.counts.change_view;
  return true;
}

void ApplySynchSee(World& w, int slot) {
  Player& p = w.players[slot];
  if (!p.enabled) return;
  p.synch_see = true;
  p.view_high = true;
}

double VisibleAngle(double visible_angle, const Player& p) {
  const double a = visible_angle;
  switch (p.view_width) {
    case ViewWidth::kNarrow:
      return p.synch_see ? a * (2.0 / 3.0) : a / 2.0;
    case ViewWidth::kNormal:
      return p.synch_see ? a * (4.0 / 3.0) : a;
    case ViewWidth::kWide:
      return p.synch_see ? a * (6.0 / 3.0) : a * 2.0;
  }
  return a;
}

}  // namespace imbbop
