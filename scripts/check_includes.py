#!/usr/bin/python3
"""Checks the include graph of imbbop's C++ sources against the layers in README.md.

Every file in include/imbbop/<layer>/, src/<layer>/, tools/imbbop/ and bench/ is read; each
quoted #include is resolved (imbbop/... under include/, else beside the file). It fails, with one
line per problem, if
  - a file of one layer includes a file of a layer it may not depend on (the layers' allowed
    dependencies are LAYERS below: the CMake targets' own, README "How the code is laid out");
  - two or more files include each other in a loop;
  - a header an agent is written against (the agent layer's, but for the world model and the
    game loop, which join agents to the simulator) reaches imbbop/sim/world.h or
    imbbop/sim/step.h, directly or through other headers: strategies see only the Belief.
Usage: check_includes.py [SOURCE_DIR]   (default: the directory above this script)
       check_includes.py --self-test        (the checker finds each kind of problem)
"""
import os
import re
import sys

# layer -> the layers it may include (besides itself), as the CMake targets link them
LAYERS = {
    "geom": set(),
    "sim": {"geom"},
    "model": {"sim", "geom"},
    "io": {"model", "sim", "geom"},
    "agent": {"io", "model", "sim", "geom"},
    "draw": {"io", "model", "sim", "geom"},
    "experiment": {"agent", "io", "model", "sim", "geom"},
    "env": {"experiment", "agent", "io", "model", "sim", "geom"},
    "tools": {"experiment", "draw", "agent", "io", "model", "sim", "geom"},
    "python": {"env", "experiment", "draw", "agent", "io", "model", "sim", "geom"},
    "bench": {"env", "experiment", "draw", "agent", "io", "model", "sim", "geom"},
}
# agent-layer headers that may see the World: they connect agents to the simulator
AGENT_WORLD_OK = {"include/imbbop/agent/world_model.h", "include/imbbop/agent/game_loop.h"}
WORLD_HEADERS = {"include/imbbop/sim/world.h", "include/imbbop/sim/step.h"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
EXTS = (".h", ".cc", ".inc")


def layer_of(rel):
    parts = rel.split("/")
    if parts[0] == "include" and len(parts) > 2:
        return parts[2]
    if parts[0] == "src" and len(parts) > 1:
        return parts[1]
    if parts[0] == "tools":
        return "tools"
    if parts[0] == "bench":
        return "bench"
    if parts[0] == "python":
        return "python"
    return None


def self_test():
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory() as root:
        def write(rel, *incs):
            os.makedirs(os.path.join(root, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write("".join(f'#include "{i}"\n' for i in incs))
        write("include/imbbop/sim/world.h")
        write("include/imbbop/sim/step.h", "imbbop/sim/world.h")
        write("include/imbbop/model/a.h", "imbbop/model/b.h", "imbbop/agent/belief.h")
        write("include/imbbop/model/b.h", "imbbop/model/a.h")
        write("include/imbbop/agent/belief.h", "imbbop/sim/world.h")
        write("include/imbbop/agent/world_model.h", "imbbop/sim/world.h")
        out = subprocess.run([sys.executable, __file__, root], capture_output=True, text=True)
        want = ["layer model includes include/imbbop/agent/belief.h",
                "include loop: include/imbbop/model/a.h -> include/imbbop/model/b.h",
                "include/imbbop/agent/belief.h: an agent's header reaches"]
        missing = [w for w in want if w not in out.stdout]
        if out.returncode != 1 or missing or "world_model.h: an agent" in out.stdout:
            print("check_includes self-test failed:", out.returncode, missing, out.stdout)
            return 1
    print("check_includes self-test: upward include, loop and World-reaching agent header found")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), ".."))
    files = []
    for top in ("include/imbbop", "src", "tools/imbbop", "bench", "python/src"):
        for d, _, names in os.walk(os.path.join(root, top)):
            files += [os.path.relpath(os.path.join(d, n), root) for n in names if n.endswith(EXTS)]
    if not files:
        print(f"check_includes: no sources under {root}")
        return 2
    graph = {}
    problems = []
    for rel in sorted(files):
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            text = f.read()
        deps = []
        for inc in INCLUDE.findall(text):
            if inc.startswith("imbbop/"):
                target = "include/" + inc
            else:
                target = os.path.normpath(os.path.join(os.path.dirname(rel), inc))
            if not os.path.exists(os.path.join(root, target)):
                continue  # generated (strategy_list.inc) or a system header in quotes
            deps.append(target)
            a, b = layer_of(rel), layer_of(target)
            if a and b and a != b and b not in LAYERS.get(a, set()):
                problems.append(f"{rel}: layer {a} includes {target} of layer {b}")
        graph[rel] = deps

    # loops: depth-first search with colours
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in graph.get(n, []):
            if state.get(m) == 1:
                loop = stack[stack.index(m):] + [m]
                problems.append("include loop: " + " -> ".join(loop))
            elif m not in state:
                visit(m)
        stack.pop()
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n)

    # what an agent's headers reach
    def reach(n, seen):
        for m in graph.get(n, []):
            if m not in seen:
                seen.add(m)
                reach(m, seen)
        return seen

    agent_headers = [f for f in graph
                     if (f.startswith("include/imbbop/agent/") or
                         (f.startswith("src/agent/") and f.endswith(".h")))
                     and f not in AGENT_WORLD_OK]
    for h in sorted(agent_headers):
        bad = sorted(reach(h, set()) & WORLD_HEADERS)
        if bad:
            problems.append(f"{h}: an agent's header reaches {', '.join(bad)} (strategies see "
                            "the Belief only)")

    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"check_includes: {len(graph)} files, layers respected, no include loops, agent "
          f"headers ({len(agent_headers)}) World-free")
    return 0


if __name__ == "__main__":
    sys.exit(main())
