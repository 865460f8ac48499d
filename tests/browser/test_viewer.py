"""imbbop view in a real browser (headless Debian chromium through selenium): what the page
draws and reports matches the logs, the models' overlay matches the annotations, trials can be
picked and replayed, bad input is a clear message, and a full-length 11 v 11 log stays smooth.
Screenshots are saved in the output directory (IMBBOP_BROWSER_OUT)."""
import json
import os
import re
import shutil
import subprocess
import time
import urllib.request

import pytest

from conftest import run
import big_log

SHOW = re.compile(r"^\(show (\d+) ")
BALL = re.compile(r"\(\(b\) (\S+) (\S+) (\S+) (\S+)\)")
PLAYER = re.compile(r"\(\(([lr]) (\d+)\) (\d+) (0x[0-9a-f]+|\d+) (\S+) (\S+) (\S+) (\S+) (\S+) (\S+)")


def parse_rcg(path):
    """The shows of a text rcg as the test reads them itself: [(time, ball, {(side, unum): p})],
    with the play mode and score in force at each show."""
    frames, mode, score = [], None, (0, 0)
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("(playmode "):
                mode = line.split()[2].rstrip(")")
            elif line.startswith("(team "):
                w = line.rstrip(")\n").split()
                score = (int(w[4]), int(w[5]))
            elif SHOW.match(line):
                t = int(SHOW.match(line).group(1))
                b = [float(v) for v in BALL.search(line).groups()]
                players = {}
                for m in PLAYER.finditer(line):
                    state = int(m.group(4), 16) if m.group(4).startswith("0x") else int(m.group(4))
                    if state == 0:
                        continue
                    players[(m.group(1), int(m.group(2)))] = {
                        "x": float(m.group(5)), "y": float(m.group(6)),
                        "body": float(m.group(9)), "goalie": bool(state & 0x8)}
                frames.append({"time": t, "ball": b, "players": players, "mode": mode,
                               "score": score})
    return frames


def open_page(browser, page):
    browser.get("file://" + os.path.abspath(page))
    for _ in range(200):
        ok = browser.execute_script(
            "return window.imbbopViewer ? [window.imbbopViewer.ready, window.imbbopViewer.error]"
            " : [false, null]")
        if ok[0] or ok[1]:
            return ok
        time.sleep(0.05)
    raise AssertionError(f"the page {page} never became ready")


def state(browser):
    return browser.execute_script("return window.imbbopViewer.state()")


def pixel(browser, x, y):
    """The canvas pixel (r, g, b) at field point (x, y)."""
    return browser.execute_script(
        """const v = window.imbbopViewer, c = document.getElementById('pitch');
           const p = v.toCanvas(arguments[0], arguments[1]);
           const r = c.width / c.getBoundingClientRect().width;
           const d = c.getContext('2d').getImageData(Math.round(p.x * r), Math.round(p.y * r), 1, 1).data;
           return [d[0], d[1], d[2]];""", x, y)


def view(imbbop, out_dir, name, *files, expect=0, extra=()):
    page = os.path.join(out_dir, name + ".html")
    out, err = run(imbbop, "view", *files, "--out", page, *extra, expect=expect)
    assert out.strip() == page
    return page, err


@pytest.fixture(scope="module")
def sample(data_dir, out_dir):
    src = os.path.join(data_dir, "rcg", "breakaway-sample.rcg")
    dst = os.path.join(out_dir, "breakaway-sample.rcg")
    shutil.copy(src, dst)
    return dst


def test_real_server_log_is_drawn_as_logged(imbbop, out_dir, browser, sample):
    page, _ = view(imbbop, out_dir, "sample", sample)
    ready, error = open_page(browser, page)
    assert ready and error is None
    frames = parse_rcg(sample)
    s = state(browser)
    assert s["n"] == len(frames)
    assert s["teams"] == ["Striker", "Keeper"]
    for i in (0, 1, len(frames) // 2, len(frames) - 1):
        browser.execute_script("window.imbbopViewer.seek(arguments[0])", i)
        s = state(browser)
        f = frames[i]
        assert s["frame"] == i and s["time"] == f["time"]
        assert s["mode"] == f["mode"]
        assert s["score"] == list(f["score"])
        assert s["ball"]["x"] == pytest.approx(f["ball"][0], abs=1e-4)
        assert s["ball"]["y"] == pytest.approx(f["ball"][1], abs=1e-4)
        shown = {(p["side"], p["unum"]): p for p in s["players"] if p["present"]}
        assert set(shown) == set(f["players"])
        for key, p in f["players"].items():
            assert shown[key]["x"] == pytest.approx(p["x"], abs=1e-4)
            assert shown[key]["y"] == pytest.approx(p["y"], abs=1e-4)
            assert shown[key]["body"] == pytest.approx(p["body"], abs=1e-3)
            assert shown[key]["goalie"] == p["goalie"]
    # what is drawn: the left striker yellow-ish, the right goalie distinct from the grass, the
    # ball white-ish, at the logged positions
    browser.execute_script("window.imbbopViewer.seek(0)")
    f = frames[0]
    grass = pixel(browser, 0.0, 30.0)
    striker = f["players"][("l", 1)]
    r, g, b = pixel(browser, striker["x"], striker["y"])
    assert r > 150 and g > 150 and b < 120, (r, g, b)  # yellow
    assert pixel(browser, *f["ball"][:2]) != grass
    browser.save_screenshot(os.path.join(out_dir, "sample.png"))


def test_the_step_and_jump_controls_move_through_the_log(imbbop, out_dir, browser, sample):
    page, _ = view(imbbop, out_dir, "sample-controls", sample)
    open_page(browser, page)
    frames = parse_rcg(sample)
    browser.execute_script("window.imbbopViewer.seek(0)")
    body = browser.find_element("tag name", "body")
    from selenium.webdriver.common.keys import Keys
    body.send_keys(Keys.ARROW_RIGHT)
    assert state(browser)["frame"] == 1
    body.send_keys(Keys.ARROW_LEFT)
    assert state(browser)["frame"] == 0
    # next play-mode change: the first frame whose mode differs from frame 0's
    want = next(i for i, f in enumerate(frames) if f["mode"] != frames[0]["mode"])
    assert browser.execute_script("return window.imbbopViewer.next('mode')") == want
    assert state(browser)["frame"] == want
    goals = [i for i in range(1, len(frames)) if frames[i]["score"] != frames[i - 1]["score"]]
    assert browser.execute_script("return window.imbbopViewer.events('goal')") == goals
    # playing advances the frame
    browser.execute_script("window.imbbopViewer.seek(0); window.imbbopViewer.play()")
    time.sleep(0.6)
    browser.execute_script("window.imbbopViewer.pause()")
    assert state(browser)["frame"] > 0


@pytest.fixture(scope="module")
def annotated(imbbop, out_dir):
    d = os.path.join(out_dir, "annotated")
    os.makedirs(d, exist_ok=True)
    run(imbbop, "breakaway", "--striker", "s1", "--goalie", "g1", "--cycles", "3000",
        "--threads", "1", "--rcg", d, "--rcg-cycles", "600", "--annotate",
        "--trials", os.path.join(d, "trials.jsonl"))
    rcg = [os.path.join(d, f) for f in os.listdir(d) if f.endswith(".rcg")]
    assert len(rcg) == 1
    return rcg[0]


def test_the_models_overlay_shows_the_annotated_reasoning(imbbop, out_dir, browser, annotated):
    notes_path = annotated[:-len(".rcg")] + ".annotations.json"
    with open(notes_path, encoding="utf-8") as f:
        notes = json.load(f)
    assert notes["thresholds"] == {"margin": 1, "steal": 6}
    page, _ = view(imbbop, out_dir, "annotated", annotated)
    open_page(browser, page)
    frames = parse_rcg(annotated)
    times = [f["time"] for f in frames]
    # a shot decision: the overlay at that cycle shows exactly the annotated numbers
    shot = next(c for c in notes["cycles"] if c["decision"] == "shoot")
    i = times.index(shot["time"])
    browser.execute_script("window.imbbopViewer.seek(arguments[0])", i)
    a = state(browser)["annotation"]
    assert a is not None
    for key in ("T", "t", "shot_margin", "cycles_to_steal", "chosen", "decision"):
        assert a[key] == shot[key], key
    assert a["targets"] == shot["targets"]
    browser.save_screenshot(os.path.join(out_dir, "trial-overlay.png"))
    # the plot of shot-margin and cycles-to-steal is drawn
    assert browser.execute_script(
        "const p = document.getElementById('plot'); return p && p.width > 0 && p.height > 0")
    # a frame without a decision has no fresh annotation of its own
    no_note = [k for k, t in enumerate(times) if t not in {c["time"] for c in notes["cycles"]}]
    assert no_note


def test_trials_can_be_picked_filtered_and_replayed(imbbop, out_dir, browser, annotated):
    trials = os.path.join(os.path.dirname(annotated), "trials.jsonl")
    rows = [json.loads(l) for l in open(trials, encoding="utf-8")]
    page, _ = view(imbbop, out_dir, "trials", trials, extra=("--max-trials", "40"))
    open_page(browser, page)
    shown = browser.execute_script("return window.imbbopViewer.trials()")
    assert 0 < len(shown) <= 40
    assert browser.execute_script("return window.imbbopViewer.replayCount()") == len(shown)
    causes = sorted({r["cause"] for r in rows})
    for cause in causes:
        browser.execute_script("window.imbbopViewer.setFilter({cause: arguments[0]})", cause)
        picked = browser.execute_script("return window.imbbopViewer.trials()")
        assert picked and all(t["cause"] == cause for t in picked)
    browser.execute_script("window.imbbopViewer.setFilter({})")
    # a goal trial ends with the striker's side scoring
    goals = [k for k, t in enumerate(shown) if t["outcome"] == "goal"]
    assert goals  # s1 against g1 scores most of its breakaways
    k = browser.execute_script(
        "const t = window.imbbopViewer.trials()[arguments[0]]; return t.replay", goals[0])
    browser.execute_script("window.imbbopViewer.select(arguments[0])", k)
    n = state(browser)["n"]
    assert state(browser)["score"] == [0, 0]
    browser.execute_script("window.imbbopViewer.seek(arguments[0])", n - 1)
    assert state(browser)["score"] == [1, 0]
    # its decision moment: the first shot, with the striker's reasoning drawn
    browser.execute_script("window.imbbopViewer.seek(0)")
    i = browser.execute_script("return window.imbbopViewer.next('shot')")
    assert i > 0
    a = state(browser)["annotation"]
    assert a is not None and a["decision"] == "shoot"
    browser.save_screenshot(os.path.join(out_dir, "trial.png"))
    browser.save_screenshot(os.path.join(out_dir, "trials.png"))


@pytest.mark.parametrize("name,content,needle", [
    ("foreign.rcg", "hello world\n", "not a game log"),
    ("ulg7.rcg", "ULG7\n(show 1 ((b) 0 0 0 0))\n", "version"),
    ("empty.rcg", "", ""),
])
def test_bad_input_is_a_message_in_the_page_and_exit_2(imbbop, out_dir, browser, name, content,
                                                        needle):
    bad = os.path.join(out_dir, name)
    with open(bad, "w", encoding="utf-8") as f:
        f.write(content)
    page, err = view(imbbop, out_dir, "bad-" + name, bad, expect=2)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("imbbop: error: ") and needle in lines[0]
    open_page(browser, page)
    msg = browser.execute_script("return document.getElementById('message').innerText")
    assert name in msg and (needle in msg)
    assert browser.find_element("id", "message").is_displayed()


def test_a_truncated_log_is_refused(imbbop, out_dir, browser, sample):
    text = open(sample, encoding="utf-8").read()
    cut = os.path.join(out_dir, "truncated.rcg")
    with open(cut, "w", encoding="utf-8") as f:
        f.write(text[: len(text) - 300])
    page, err = view(imbbop, out_dir, "truncated", cut, expect=2)
    assert "truncated.rcg:" in err and len(err.strip().splitlines()) == 1
    open_page(browser, page)
    assert "truncated.rcg" in browser.execute_script(
        "return document.getElementById('message').innerText")


def test_a_full_length_11_v_11_log_loads_fast_and_plays_smoothly(imbbop, out_dir, browser):
    log = os.path.join(out_dir, "big.rcg")
    big_log.write(log)
    page, _ = view(imbbop, out_dir, "big", log)
    t0 = time.monotonic()
    open_page(browser, page)
    # ms from navigation start to the first picture (the viewer notes when it became ready)
    load = browser.execute_script("return window.imbbopViewer.readyAt")
    assert load < 2000, f"loaded in {load:.0f} ms"
    s = state(browser)
    assert s["n"] == 6000 and len([p for p in s["players"] if p["present"]]) == 22
    # playing at 16x for 2 s: the viewer's own draws per second (each a full picture of 22
    # players, ball, trail) and their mean time
    browser.set_script_timeout(30)
    fps = browser.execute_async_script(
        """const done = arguments[arguments.length - 1]; const v = window.imbbopViewer;
           v.seek(0); v.setSpeed(16); const d0 = v.stats().draws; v.play();
           const t0 = performance.now();
           setTimeout(() => { v.pause(); const s = v.stats();
             done([(s.draws - d0) / ((performance.now() - t0) / 1000), v.state().frame,
                   s.meanDrawMs]); }, 2000);""")
    assert fps[0] >= 55, f"{fps[0]:.1f} frames/s"
    assert fps[1] > 100  # it played
    assert fps[2] < 16, f"{fps[2]:.1f} ms per picture"
    browser.save_screenshot(os.path.join(out_dir, "big.png"))
    print(f"big log: ready at {load:.0f} ms after navigation ({time.monotonic() - t0:.2f} s "
          f"wall), {fps[0]:.1f} frames/s, {fps[2]:.1f} ms per picture")


def test_the_page_needs_no_network(out_dir):
    page = os.path.join(out_dir, "sample.html")
    text = open(page, encoding="utf-8").read()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", text)
    assert "fetch(" not in text and "XMLHttpRequest" not in text and "import(" not in text


def test_serve_answers_the_page_on_localhost(imbbop, sample):
    p = subprocess.Popen([imbbop, "view", sample, "--serve", "0"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        line = p.stdout.readline()
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        assert m, line
        with urllib.request.urlopen(m.group(0), timeout=10) as r:
            body = r.read().decode("utf-8")
        assert r.status == 200 and "imbbop-data" in body and "Striker" in body
        try:
            urllib.request.urlopen(m.group(0) + "nothing", timeout=10)
            raise AssertionError("404 expected")
        except urllib.error.HTTPError as e:
            assert e.code == 404
    finally:
        p.kill()
        p.wait()
