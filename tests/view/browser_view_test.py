#!/usr/bin/env python3
"""The run viewer in a real browser: every built-in problem's page (solve, mpc, a path cell) and
the examples' run folders, rendered by Debian's Chromium headless (software WebGL).

    tests/view/browser_view_test.py --jetddp build/jetddp --examples build/examples [--keep DIR]

Each page is opened with its self-test fragment (view/assets/viewer.js: #selftest=A,B&probe=..),
which renders two chosen knots, reads the canvas back and reports per knot the non-background
fraction and, per probe hue, the pixel count and centroid; the page's console errors; the time
to the first frame. Checked: no console or script error, a canvas that is not blank, the two
knots' pictures differ, and per problem what the motion says (the cart-pole's pole below the
cart at the start and above it at the end; the satellite's plumes present at a firing knot and
absent at a coasting one; Valkyrie's moving joints lit; ...). Exits 1 naming every failure.
"""
import argparse
import csv
import html
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

# Hues (degrees) of the scene colours the checks look for (view/model_scenes.cpp, viewer.js).
POLE, CART, PLUME, ROTOR, MOVING, TARGET = 283, 214, 29, 215, 13, 120

# Software WebGL (SwiftShader through ANGLE: a context in 40 ms, where --use-angle=swiftshader
# alone takes 1.4 s), no sandbox (root in a container), /tmp instead of a small /dev/shm, a
# profile of its own (no lock shared with another Chromium).
CHROMIUM_FLAGS = ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--use-gl=angle",
                  "--use-angle=swiftshader-webgl", "--enable-unsafe-swiftshader",
                  "--hide-scrollbars", "--window-size=1100,800", "--virtual-time-budget=4000"]
failures = []


def fail(what):
    failures.append(what)
    print("FAIL:", what, flush=True)


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("browser_view_test: no chromium on PATH (scripts/test installs Debian's chromium)")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    if r.returncode not in kw.pop("ok", (0,)) and r.returncode != 0 and r.returncode != 3:
        raise RuntimeError("%s: exit %d\n%s" % (" ".join(map(str, cmd)), r.returncode, r.stderr))
    return r


def load(folder):
    """summary, header, rows (floats; '' and words as nan) of a run folder."""
    folder = pathlib.Path(folder)
    summary = json.loads((folder / "summary.json").read_text())
    name = "closed_loop.csv" if (folder / "closed_loop.csv").exists() else "trajectory.csv"
    with open(folder / name) as f:
        table = list(csv.reader(f))

    def number(v):
        try:
            return float(v)
        except ValueError:
            return float("nan")
    return summary, table[0], [[number(v) for v in row] for row in table[1:]]


def controls(folder):
    summary, header, rows = load(folder)
    cols = [header.index(n) for n in summary["control_names"]]
    return summary, [[row[c] for c in cols] for row in rows]


def zero_rule(summary, j):
    beta = summary.get("beta") or [0.0]
    ref = summary.get("control_reference") or [0.0]
    return (beta[j] if len(beta) > 1 else beta[0]), (ref[j] if len(ref) > 1 else ref[0])


def firing_and_coasting(folder):
    """The knot with the most thrust, and one where every control is zero (the summary's rule)."""
    summary, U = controls(folder)
    best, coast = 0, None
    for k, u in enumerate(U):
        if any(v != v for v in u):
            continue
        if sum(u) > sum(U[best]):
            best = k
        if coast is None and all(abs(v - zero_rule(summary, j)[1]) <= zero_rule(summary, j)[0]
                                 for j, v in enumerate(u)):
            coast = k
    return best, coast


def most_moving(folder):
    summary, U = controls(folder)
    count = []
    for u in U:
        count.append(-1 if any(v != v for v in u) else
                     sum(abs(v - zero_rule(summary, j)[1]) > zero_rule(summary, j)[0]
                         for j, v in enumerate(u)))
    return max(range(len(count)), key=lambda k: count[k])


def knots_of(folder):
    return len(load(folder)[2])


def view(jetddp, folder, page, extra=()):
    r = subprocess.run([jetddp, "view", str(folder), "-o", str(page), *extra], capture_output=True,
                       text=True, timeout=300)
    if r.returncode != 0:
        fail("jetddp view %s: exit %d: %s" % (folder, r.returncode, r.stderr.strip()))
        return False
    return True


def selftest(browser, page, knots, probes):
    url = "file://%s#selftest=%s&probe=%s" % (page, ",".join(map(str, knots)),
                                              ",".join(map(str, probes)))
    with tempfile.TemporaryDirectory(prefix="jetddp-chromium-") as profile:
        r = subprocess.run([browser, *CHROMIUM_FLAGS, "--user-data-dir=" + profile,
                            "--enable-logging=stderr", "--v=0", "--dump-dom", url],
                           capture_output=True, text=True, timeout=180)
    found = re.findall(r'<pre id="jetddp-selftest">(.*?)</pre>', r.stdout, re.S)
    console = [line for line in r.stderr.splitlines() if ":CONSOLE" in line and
               ("ERROR" in line or "Uncaught" in line)]
    if not found:
        fail("%s: no self-test report (the page did not run); console: %s" % (page, console[:3]))
        return None
    report = json.loads(html.unescape(found[-1]))
    report["console_errors"] = console
    return report


def check_common(name, rep, min_differ=0.002):
    if rep is None:
        return False
    if rep["errors"] or rep["console_errors"]:
        fail("%s: errors in the page: %s %s" % (name, rep["errors"], rep["console_errors"][:3]))
    for k, shot in zip(rep["knots"], rep["shots"]):
        if shot["filled"] < 0.002:
            fail("%s: the canvas is blank at knot %d (%.4f of it drawn)" % (name, k, shot["filled"]))
    if rep.get("differ", 0.0) < min_differ:
        fail("%s: knots %s look the same (%.4f of the pixels differ)" %
             (name, rep["knots"], rep.get("differ", 0.0)))
    if rep["first_frame_ms"] > 5000:
        fail("%s: first frame after %.0f ms" % (name, rep["first_frame_ms"]))
    return True


def probe(rep, shot, n):
    return rep["shots"][shot]["probes"][n]


def check_pendulum_like(name, rep, pivot_probe):
    """Probe 0: the pole; `pivot_probe`: what it hangs from (None: compare the two knots)."""
    if not check_common(name, rep):
        return
    a, b = probe(rep, 0, 0), probe(rep, 1, 0)
    if not a["pixels"] or not b["pixels"]:
        fail("%s: the pole is not drawn (%d, %d pixels)" % (name, a["pixels"], b["pixels"]))
        return
    if pivot_probe is not None:
        ca, cb = probe(rep, 0, pivot_probe), probe(rep, 1, pivot_probe)
        if not (a["y"] > ca["y"] + 5 and b["y"] < cb["y"] - 5):
            fail("%s: the pole should hang below the cart at the start and stand above it at the "
                 "end: pole y %.0f, %.0f; cart y %.0f, %.0f (rows from the top)" %
                 (name, a["y"], b["y"], ca["y"], cb["y"]))
    elif not b["y"] < a["y"] - 20:
        fail("%s: the rod should swing up: centroid y %.0f -> %.0f" % (name, a["y"], b["y"]))


def check_moves(name, rep, n=0, pixels=10):
    if not check_common(name, rep):
        return
    a, b = probe(rep, 0, n), probe(rep, 1, n)
    if a["pixels"] < 20 or b["pixels"] < 20:
        fail("%s: the body is not drawn (%d, %d pixels)" % (name, a["pixels"], b["pixels"]))
        return
    shift = ((a["x"] - b["x"]) ** 2 + (a["y"] - b["y"]) ** 2) ** 0.5
    if shift < pixels:
        fail("%s: the body should move between knots %s: %.1f px" % (name, rep["knots"], shift))


def check_plumes(name, rep):
    if not check_common(name, rep):
        return
    firing, coasting = probe(rep, 0, 0)["pixels"], probe(rep, 1, 0)["pixels"]
    if firing < 30:
        fail("%s: no plume at the firing knot %d (%d pixels)" % (name, rep["knots"][0], firing))
    if coasting > 0:
        fail("%s: plumes drawn at the coasting knot %d (%d pixels)" %
             (name, rep["knots"][1], coasting))


def check_tree(name, rep):
    if not check_common(name, rep, min_differ=0.0005):
        return
    if probe(rep, 0, 0)["pixels"] < 5:
        fail("%s: no moving joint lit at knot %d" % (name, rep["knots"][0]))
    if probe(rep, 0, 1)["pixels"] < 20:
        fail("%s: the reach target is not drawn" % name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jetddp", required=True)
    ap.add_argument("--examples", required=True, help="the examples' build folder (run folders)")
    ap.add_argument("--keep", help="keep the run folders and pages here")
    args = ap.parse_args()
    browser = chromium()
    jetddp = os.path.abspath(args.jetddp)
    work = pathlib.Path(args.keep or tempfile.mkdtemp(prefix="jetddp-view-"))
    work.mkdir(parents=True, exist_ok=True)

    runs = {}
    for p in ("cartpole", "pendulum", "double-integrator", "satellite", "quadrotor", "valkyrie"):
        runs[p] = work / p
        run([jetddp, "solve", "--problem", p, "--out", str(runs[p])])
    runs["mpc-cartpole"] = work / "mpc-cartpole"
    run([jetddp, "mpc", "--problem", "cartpole", "--out", str(runs["mpc-cartpole"])])
    runs["mpc-satellite"] = work / "mpc-satellite"
    run([jetddp, "mpc", "--problem", "satellite", "--duration", "40",
         "--out", str(runs["mpc-satellite"])])
    run([jetddp, "path", "--problem", "cartpole", "--lambda", "1:25:3", "--quiet",
         "--out", str(work / "path")])
    runs["path-cell"] = work / "path" / "cells" / "1"
    examples = pathlib.Path(args.examples)
    runs["example-cartpole"] = examples / "cartpole_run"
    runs["example-unicycle"] = examples / "unicycle_run"
    runs["example-quadrotor"] = examples / "quadrotor_run"
    runs["example-branch-robot"] = examples / "branch_robot_run" / "pseudohuber"

    pages = {}
    for name, folder in runs.items():
        page = work / (name + ".html")
        ok = (view(jetddp, work / "path", page, ["--cell", "1"]) if name == "path-cell"
              else view(jetddp, folder, page))
        if ok:
            pages[name] = page

    size = pages["satellite"].stat().st_size if "satellite" in pages else 0
    print("satellite page: %.2f MB (%d knots)" % (size / 1e6, knots_of(runs["satellite"])))
    if size > 3e6:
        fail("the 1400-knot satellite page is %.2f MB, over 3 MB" % (size / 1e6))

    def last(name):
        return knots_of(runs[name]) - 1

    for name in ("cartpole", "mpc-cartpole", "path-cell", "example-cartpole"):
        if name in pages:
            rep = selftest(browser, pages[name], [0, last(name)], [POLE, CART])
            check_pendulum_like(name, rep, 1)
    if "pendulum" in pages:
        check_pendulum_like("pendulum", selftest(browser, pages["pendulum"],
                                                 [0, last("pendulum")], [POLE]), None)
    for name in ("satellite", "mpc-satellite"):
        if name in pages:
            firing, coasting = firing_and_coasting(runs[name])
            if coasting is None:
                fail("%s: no knot with every thruster off to compare with" % name)
                continue
            rep = selftest(browser, pages[name], [firing, coasting], [PLUME])
            check_plumes(name, rep)
    for name, hue in (("double-integrator", CART), ("quadrotor", ROTOR),
                      ("example-quadrotor", ROTOR), ("example-unicycle", CART)):
        if name in pages:
            check_moves(name, selftest(browser, pages[name], [0, last(name)], [hue]))
    for name in ("valkyrie", "example-branch-robot"):
        if name in pages:
            k = most_moving(runs[name])
            rep = selftest(browser, pages[name], [k, last(name)], [MOVING, TARGET])
            check_tree(name, rep)

    # A run folder without a scene: the plots only, and still no error.
    bare = work / "bare"
    shutil.copytree(runs["cartpole"], bare, dirs_exist_ok=True)
    (bare / "scene.json").unlink()
    if view(jetddp, bare, work / "bare.html"):
        rep = selftest(browser, work / "bare.html", [0, 1], [])
        if rep is None or rep["errors"] or rep["console_errors"]:
            fail("a page without a scene has errors: %s" % (rep and rep["errors"]))

    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("browser_view_test: %d pages rendered and checked in %s" % (len(pages) + 1, browser))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
