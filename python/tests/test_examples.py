"""The examples run end to end (small budgets): the random search prints the learned
thresholds beside the paper's, the learning-curve script writes its figure."""
import os
import re
import subprocess
import sys

EXAMPLES = os.environ.get("IMBBOP_EXAMPLES",
                          os.path.join(os.path.dirname(__file__), "..", "examples"))


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args],
                          capture_output=True, text=True, timeout=300)


def test_random_search_prints_learned_and_paper_thresholds():
    p = run("random_search.py", "--iterations", "2", "--candidates", "4", "--trials", "32",
            "--final-trials", "128", "--goalie", "g1")
    assert p.returncode == 0, p.stderr
    rows = {m.group(1): (float(m.group(2)), float(m.group(3)), float(m.group(4)))
            for m in re.finditer(r"^(learned|paper)\s+(\S+)\s+(\S+)\s+(\S+)", p.stdout, re.M)}
    assert set(rows) == {"learned", "paper"}
    assert rows["paper"][:2] == (1.0, 6.0)
    for m, s, rate in rows.values():
        assert 0.0 <= rate <= 1.0 and -4.0 <= m <= 10.0 and 0.0 <= s <= 15.0
    assert p.stdout.count("iteration ") == 2


def test_random_search_refuses_an_unknown_goalie():
    p = run("random_search.py", "--goalie", "nosuch")
    assert p.returncode == 2
    assert p.stderr.startswith("random_search: error: ") and "nosuch" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1


def test_learning_curve_writes_a_png(tmp_path):
    out = tmp_path / "curve.png"
    p = run("learning_curve.py", "--out", str(out), "--iterations", "2", "--population", "4",
            "--trials", "32", "--check-trials", "64")
    assert p.returncode == 0, p.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
    # the start and one point per iteration, each a goal rate
    rates = [float(m.group(1)) for m in re.finditer(r"goal rate (\d\.\d+)", p.stdout)]
    assert len(rates) == 2 + 1 + 1 and all(0.0 <= r <= 1.0 for r in rates)


def test_learning_curve_refuses_bad_budgets(tmp_path):
    p = run("learning_curve.py", "--out", str(tmp_path / "c.png"), "--population", "1")
    assert p.returncode == 2 and "population" in p.stderr
    assert not (tmp_path / "c.png").exists()
