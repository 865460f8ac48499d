"""A synthetic 6,000-cycle 11 v 11 game log in rcssserver's text ULG6 format (for the viewer's
load-time and frame-rate test: imbbop has no full games yet). Players wander around their home
positions, the ball is passed between random players, and a goal is scored every 1,000 cycles.
"""
import math
import random


def write(path, cycles=6000, seed=7):
    rng = random.Random(seed)
    home = [(-50, 0), (-35, -20), (-35, -7), (-35, 7), (-35, 20), (-15, -25), (-15, -8),
            (-15, 8), (-15, 25), (-3, -8), (-3, 8)]
    players = []
    for side in (1, -1):
        for u, (x, y) in enumerate(home, start=1):
            players.append({"side": side, "unum": u, "x": side * x, "y": y, "body": 0.0})
    lines = ["ULG6",
             "(server_param (goal_width 14.02)(ball_size 0.085)(catchable_area_l 1.2)"
             "(catchable_area_w 1)(half_time 300))",
             "(player_param (player_types 18))",
             "(player_type (id 0)(player_size 0.3)(kickable_margin 0.7))"]
    bx, by, bvx, bvy = 0.0, 0.0, 0.0, 0.0
    score = [0, 0]
    mode = None
    for t in range(1, cycles + 1):
        want = "play_on" if t % 1000 > 5 else ("goal_l" if t > 1000 else "kick_off_l")
        if t % 1000 == 0:
            score[0 if (t // 1000) % 2 else 1] += 1
            lines.append(f"(team {t} Left Right {score[0]} {score[1]})")
        if t == 1:
            lines.append(f"(team {t} Left Right 0 0)")
        if want != mode:
            lines.append(f"(playmode {t} {want})")
            mode = want
        if t % 25 == 0:
            p = rng.choice(players)
            a = math.atan2(p["y"] - by, p["x"] - bx)
            s = min(2.7, math.hypot(p["x"] - bx, p["y"] - by) * 0.06 + 0.5)
            bvx, bvy = s * math.cos(a), s * math.sin(a)
        bx = max(-54, min(54, bx + bvx))
        by = max(-35, min(35, by + bvy))
        bvx *= 0.94
        bvy *= 0.94
        entries = [f"((b) {bx:.4f} {by:.4f} {bvx:.4f} {bvy:.4f})"]
        for p in players:
            p["body"] = (p["body"] + rng.uniform(-20, 20) + 180) % 360 - 180
            p["x"] = max(-54, min(54, p["x"] + 0.3 * math.cos(math.radians(p["body"]))))
            p["y"] = max(-35, min(35, p["y"] + 0.3 * math.sin(math.radians(p["body"]))))
            state = 0x1 | (0x8 if p["unum"] == 1 else 0)
            sc = "l" if p["side"] == 1 else "r"
            entries.append(
                f"(({sc} {p['unum']}) 0 0x{state:x} {p['x']:.4f} {p['y']:.4f} 0 0 "
                f"{p['body']:.3f} 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) "
                f"(c 0 0 0 0 0 0 0 0 0 0 0 0))")
        lines.append(f"(show {t} " + " ".join(entries) + ")")
    with open(path, "w", encoding="ascii") as f:
        f.write("\n".join(lines) + "\n")
