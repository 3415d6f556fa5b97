#!/usr/bin/env python3
"""The design studio end to end: `hardpoint studio` on a copy of the GT3 model and case study,
its API checked against `hardpoint simulate` and `hardpoint evaluate`, its refusals (token, bad
requests), then the page in headless Chromium: a point dragged with real mouse events and the
curves compared with `hardpoint simulate` of the moved point to the CSV's printed digits, a bad
move, save and `hardpoint check`, the file edited on disk, and Ctrl-C. Writes OUT_DIR/studio.png
(docs/studio.md shows it). Exit 77 (skipped) without Chromium or python3-websocket.
Usage: studio_check.py HARDPOINT SOURCE_DIR OUT_DIR"""
import csv
import json
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import time

try:
    import websocket  # noqa: F401  (python3-websocket, scripts/setup --tests)
except ImportError:
    print("python3-websocket is not installed (scripts/setup --tests installs it)")
    sys.exit(77)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import devtools  # noqa: E402

hardpoint, source, out = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
if not devtools.chromium():
    print("chromium is not installed (scripts/setup --tests installs it)")
    sys.exit(77)
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
model = os.path.join(out, "gt3.yaml")
study = os.path.join(out, "case-study.yaml")
shutil.copy(os.path.join(source, "examples/gt3/gt3.yaml"), model)
shutil.copy(os.path.join(source, "examples/gt3/case-study.yaml"), study)
# The studio's default sweeps (studio/session.cpp default_sweeps, docs/studio.md).
SWEEPS = {"heave": "-50:50:5", "roll": "-1.5:1.5:0.25", "pitch": "-1:1:0.25", "steer": "-180:180:10"}

passed, failed = [], []


def check(name):
    def run(f):
        try:
            f()
            passed.append(name)
            print(f"ok   {name}")
        except Exception as e:  # one failing check does not hide the others
            failed.append(name)
            print(f"FAIL {name}: {type(e).__name__}: {e}")
    return run


def expect(cond, what):
    if not cond:
        raise AssertionError(what)


def simulate_csv(model_file, motion):
    """`hardpoint simulate` of one of the studio's sweeps: {column: [values as printed]}."""
    path = os.path.join(out, f"{os.path.basename(model_file)}-{motion}.csv")
    subprocess.run([hardpoint, "simulate", model_file, "--motion", motion, "--range", SWEEPS[motion], "--csv", path],
                   check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def same_as_cli(header, values, model_file):
    """Every value of every sweep equals the CSV's to its printed digits (%.10g)."""
    compared = 0
    for s in header["sweeps"]:
        table = simulate_csv(model_file, s["motion"])
        expect(list(table) == s["columns"], f"{s['motion']}: the API's columns differ from the CSV's")
        width = len(s["columns"])
        for c, name in enumerate(s["columns"]):
            for i, printed in enumerate(table[name]):
                v = values[s["offset"] + i * width + c]
                expect(float(f"{v:.10g}") == float(printed),
                       f"{s['motion']} {name} row {i}: studio {v!r}, simulate {printed}")
                compared += 1
    return compared


def set_point(text, axle, point, xyz):
    """The model file's text with one point of an axle's `hardpoints:` replaced."""
    start = text.index(f"\n{axle}:")
    at = text.index(f"    {point}:", start)
    end = text.index("\n", at)
    return text[:at] + f"    {point}: [{xyz[0]!r}, {xyz[1]!r}, {xyz[2]!r}]" + text[end:]


@check("bad command lines: exit 1 (bad input) or 3 (the port), with the reason")
def _():
    fsae = os.path.join(source, "examples/fsae/model.yaml")
    for args, status, words in (
            ([fsae, "--sweep", "steer=-300:300:10"], 1, "the steer sweep cannot be completed"),
            ([model, "--sweep", "yaw=-1:1:1"], 1, "--sweep yaw=-1:1:1: expected MOTION=FROM:TO:STEP"),
            ([model, "--sweep", "heave=-1:x:1"], 1, "expected a number, got 'x'"),
            ([model, "--sweep", "heave=1:-1:1"], 1, "")):
        r = subprocess.run([hardpoint, "studio", *args], capture_output=True, text=True, timeout=60)
        expect(r.returncode == status and words in r.stderr, f"{args}: {r.returncode} {r.stderr.strip()}")
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        r = subprocess.run([hardpoint, "studio", model, "--port", str(port)], capture_output=True, text=True, timeout=60)
        expect(r.returncode == 3 and "cannot listen" in r.stderr, f"port taken: {r.returncode} {r.stderr.strip()}")


server = devtools.Studio(hardpoint, model, "--study", study, "--port", "0")
original = open(model).read()
state0, values0 = server.decode(server.request("/api/state")[2])


@check("binds the loopback address only")
def _():
    listening = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        if os.path.exists(table):
            for line in open(table).read().splitlines()[1:]:
                local, state = line.split()[1], line.split()[3]
                address, port = local.split(":")
                if int(port, 16) == server.port and state == "0A":  # LISTEN
                    listening.append(address)
    expect(listening == ["0100007F"], f"listening on {listening} (0100007F is 127.0.0.1)")


@check("refuses a request without the token (403)")
def _():
    for path, token in (("/", False), ("/api/state", False), ("/studio.js", False), ("/?token=" + "0" * 32, False),
                        ("/api/status?token=" + server.token[:-1], False)):
        status, _, body = server.request(path, token=token)
        expect(status == 403, f"{path}: {status}")
        expect(b"token" in body, f"{path}: says why: {body[:80]}")
    expect(server.request("/api/status")[0] == 200, "with the token: 200")
    expect(server.request("/?token=" + server.token, token=False)[0] == 200, "the printed address: 200")


@check("API: every sweep equals hardpoint simulate, the objectives hardpoint evaluate")
def _():
    n = same_as_cli(state0, values0, model)
    expect(n > 5000, f"only {n} values compared")
    table = os.path.join(out, "evaluate.csv")
    subprocess.run([hardpoint, "evaluate", study, "--design", model, "--csv", table], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(table)))
    got = state0["study"]["objectives"]
    expect([r["objective"] for r in rows] == [o["name"] for o in got], "the objectives in the same order")
    for r, o in zip(rows, got):
        expect(float(r["fitness"]) == o["fitness"], f"{o['name']}: studio {o['fitness']!r}, evaluate {r['fitness']}")
    # Hard regions the GT3 baseline is outside of (hardpoint evaluate warns about the same).
    warned = subprocess.run([hardpoint, "evaluate", study, "--design", model], capture_output=True, text=True).stderr
    outside = {f"{r['point']}_{r['axle']}" for r in state0["study"]["regions"] if r.get("violated")}
    expect(outside == set(re.findall(r"design (\w+) lies outside", warned)), f"{outside} against {warned}")


@check("bad requests: a clear message, nothing changed, nothing written")
def _():
    rev = state0["revision"]
    tie = state0["points"]["UPRI_TiePnt_fl"]
    cases = [
        ("malformed JSON", None, b"{points:", 400, "not valid JSON"),
        ("NaN is no JSON number", None, b'{"base": %d, "points": {"UPRI_TiePnt_fl": [NaN, 0, 0]}}' % rev, 400, "not valid JSON"),
        ("a string coordinate", {"base": rev, "points": {"UPRI_TiePnt_fl": [tie[0], "nan", tie[2]]}}, None, 400, "expected a number"),
        ("out of range", {"base": rev, "points": {"UPRI_TiePnt_fl": [tie[0], tie[1], 1e6]}}, None, 400, "out of range"),
        ("overflowing number", None, b'{"base": %d, "points": {"UPRI_TiePnt_fl": [1e999, 0, 0]}}' % rev, 400, ""),
        ("unknown point", {"base": rev, "points": {"UPRI_NoSuchPnt_fl": [0, 0, 0]}}, None, 400, "unknown point 'UPRI_NoSuchPnt_fl'"),
        ("two points", {"base": rev, "points": {"UPRI_TiePnt_fl": [1, 2]}}, None, 400, "expected [x, y, z]"),
        ("a point the car cannot be built with",
         {"base": rev, "points": {"UPRI_UppPnt_fl": state0["points"]["UPRI_LowPnt_fl"]}}, None, 422, "cannot be built"),
        ("an older revision (another tab moved first)", {"base": rev - 1 if rev else rev + 1, "points": {}}, None, 409,
         "changed meanwhile"),
        ("oversized", None, json.dumps({"base": rev, "points": {"x" * 70000: [0, 0, 0]}}).encode(), 413, ""),
    ]
    for name, body, raw, status, words in cases:
        got, _, text = server.request("/api/evaluate", body=body, raw=raw)
        expect(got == status, f"{name}: status {got}, expected {status} ({text[:120]})")
        if words:
            expect(words in json.loads(text)["error"], f"{name}: {text[:160]}")
    header, values = server.decode(server.request("/api/state")[2])
    expect(header["revision"] == rev and header["points"] == state0["points"] and values == values0, "the design changed")
    # The next move starts from the last good design: no point of a refused move stuck to it.
    status, _, body = server.request("/api/evaluate", body={"base": rev, "points": {}})
    header, values = server.decode(body)
    expect(status == 200 and header["points"] == state0["points"] and values == values0, "a refused move was kept")
    expect(open(model).read() == original, "the model file was written")
    # Saving over the opened file needs overwrite.
    got, _, text = server.request("/api/save", body={"path": "gt3.yaml"})
    expect(got == 409 and "opened model file" in json.loads(text)["error"], f"save over the opened file: {got} {text}")
    expect(open(model).read() == original, "the opened file was overwritten")


page = devtools.Page()
page.open(server.address)
page.wait("window.studio && window.studio.ready")


def drawn(key):
    return page.js(f"window.studio.view().drawn().find(p => p.design === 0 && p.key === '{key}').world")


def settle():
    page.wait("!window.studio.busy()")


@check("the page: drawn with no console error, every sweep plotted")
def _():
    expect(not page.problems(), f"console: {page.problems()}")
    expect(page.js("document.querySelectorAll('#plots canvas').length") == 12, "3 channels x 4 sweeps")
    expect(page.js("window.studio.view().drawn().filter(p => p.design === 0).length") == 48, "48 points drawn")
    ink = page.js("""(() => { const c = window.studio.view().canvas, t = document.createElement('canvas');
        t.width = c.width; t.height = c.height; const x = t.getContext('2d'); x.drawImage(c, 0, 0);
        const d = x.getImageData(0, 0, t.width, t.height).data; let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) ++n; return n; })()""")
    expect(ink > 5000, f"the 3-D view is blank ({ink} dark pixels)")


def screen():
    return {p["key"]: p["screen"] for p in page.js("window.studio.view().drawn().filter(p => p.design === 0)")}


@check("the 3-D view: the wheel zooms at the cursor, the right button pans, a name on hover")
def _():
    a, b = "UPRI_UppPnt_rl", "UPRI_UppPnt_fr"
    before = screen()
    x, y = page.js(f"window.studio.view().client('{a}')")
    page.wheel(x, y, -300)
    page.wait(f"window.studio.view().drawn().find(p => p.design === 0 && p.key === '{b}').screen[0] !== {before[b][0]}")
    after = screen()
    spread = lambda s: math.dist(s[a], s[b])
    expect(math.dist(before[a], after[a]) < 3, f"the point under the cursor moved: {before[a]} -> {after[a]}")
    expect(spread(after) > 1.1 * spread(before), f"no zoom: {spread(before)} -> {spread(after)}")
    x0, y0 = 300, 20   # the top of the view, away from every point
    stage = page.js("(() => { const r = window.studio.view().canvas.getBoundingClientRect(); return [r.left, r.top]; })()")
    page.mouse("mousePressed", stage[0] + x0, stage[1] + y0, "right")
    for k in range(1, 6):
        page.mouse("mouseMoved", stage[0] + x0 - 10 * k, stage[1] + y0 + 6 * k, "right")
    page.mouse("mouseReleased", stage[0] + x0 - 50, stage[1] + y0 + 30, "right")
    panned = screen()
    shifts = [(panned[k][0] - after[k][0], panned[k][1] - after[k][1]) for k in after]
    expect(all(math.dist(s, (-50, 30)) < 1.5 for s in shifts), f"not a pan by (-50, 30): {shifts[:3]}")
    page.mouse("mouseMoved", *page.js(f"window.studio.view().client('{a}')"), "none")
    try:
        page.wait(f"document.querySelector('#hp3d .hp3d-tip').textContent.startsWith('{a}')", timeout=3)
    except TimeoutError:
        pass
    tip = page.js("document.querySelector('#hp3d .hp3d-tip').textContent")
    expect(tip.startswith(a) and "mm (model file)" in tip, f"the label on hover: {tip!r}")
    page.js("window.studio.view().setView('iso')")


moved = {}


@check("drag a point along Z with the mouse: the curves equal hardpoint simulate of the moved point")
def _():
    key = "UPRI_TiePnt_fl"
    before = page.js(f"window.studio.design()['{key}']")
    page.key("z")   # the Z axis constraint
    x, y = page.js(f"window.studio.view().client('{key}')")
    page.mouse("mousePressed", x, y)
    for dy in range(3, 13, 3):
        page.mouse("mouseMoved", x, y - dy)
    page.mouse("mouseReleased", x, y - 12)
    settle()
    design = page.js("window.studio.design()")
    after = design[key]
    expect(after[0] == before[0] and after[1] == before[1], f"x, y moved: {before} -> {after}")
    expect(after[2] > before[2] + 5, f"z did not rise: {before} -> {after}")
    expect({k: v for k, v in design.items() if k != key} ==
           {k: v for k, v in state0["points"].items() if k != key}, "another point moved")
    # The mirror image follows: the right point is the left one mirrored.
    left, right = drawn(key), drawn("UPRI_TiePnt_fr")
    expect(all(abs(a - b) < 2e-3 for a, b in zip(left, [right[0], -right[1], right[2]])), f"{left} against {right}")
    moved_file = os.path.join(out, "moved.yaml")
    with open(moved_file, "w") as f:
        f.write(set_point(original, "front", "UPRI_TiePnt", after))
    header, values = page.js("(() => { const s = window.studio.state(); return [s.header, Array.from(s.values)]; })()")
    expect(header["revision"] > state0["revision"], "no new revision")
    same_as_cli(header, values, moved_file)
    heave = state0["sweeps"][0]
    toe0 = [values0[i * len(heave["columns"]) + heave["columns"].index("toe_fl")] for i in range(heave["rows"])]
    expect(page.js("window.studio.column('heave', 'toe_fl')") != toe0, "the toe curve did not change")
    moved.update(design=design, file=moved_file)


@check("a bad move in the page: a message, the last good design stays")
def _():
    good = page.js("window.studio.design()")
    rev = page.js("window.studio.state().header.revision")
    page.js("window.studio.pick('UPRI_UppPnt_fl')")
    low = good["UPRI_LowPnt_fl"]
    page.js(f"""(() => {{ const v = {json.dumps(low)}; ['px', 'py', 'pz'].forEach((id, i) =>
        document.getElementById(id).value = v[i]); document.getElementById('apply').click(); }})()""")
    page.wait("document.getElementById('message').className === 'error'")
    settle()
    expect("cannot be built" in page.js("window.studio.message()"), page.js("window.studio.message()"))
    expect(page.js("window.studio.design()") == good, "the design changed")
    expect(page.js("window.studio.state().header.revision") == rev, "a new revision")
    page.js("document.getElementById('px').value = 'abc'; document.getElementById('apply').click()")
    expect("three numbers" in page.js("window.studio.message()"), page.js("window.studio.message()"))
    expect(page.js("window.studio.state().header.revision") == rev, "a new revision")


@check("save from the page, hardpoint check the file; undo")
def _():
    saved = os.path.join(out, "saved.yaml")
    page.js(f"document.getElementById('save-path').value = {json.dumps(saved)}; document.getElementById('save').click()")
    page.wait("window.studio.message().startsWith('saved')")
    subprocess.run([hardpoint, "check", saved], check=True, stdout=subprocess.DEVNULL)
    # The saved numbers read back exactly: the design's coordinates, every one.
    got = subprocess.run([sys.executable, "-c", "import sys, yaml; print(yaml.safe_load(open(sys.argv[1]))['front']"
                          "['hardpoints']['UPRI_TiePnt'])", saved], capture_output=True, text=True)
    if got.returncode == 0:   # python3-yaml is optional here
        expect(eval(got.stdout) == moved["design"]["UPRI_TiePnt_fl"], f"{got.stdout} != {moved['design']}")
    # Every number of the saved file in its shortest form that reads back exactly (io's model
    # writer): no shorter %g form gives the same double.
    for text in re.findall(r"-?\d+\.?\d*(?:e[-+]?\d+)?", open(saved).read()):
        v = float(text)
        mantissa = re.sub(r"e.*|-", "", text)
        # Significant digits: leading zeros never count; an integer's trailing zeros neither.
        digits = len((mantissa.replace(".", "") if "." in mantissa else mantissa.rstrip("0")).lstrip("0")) or 1
        expect(all(float(f"{v:.{p}g}") != v for p in range(1, digits)), f"{text} has a shorter exact form")
    expect(open(model).read() == original, "the opened file was written")
    again = page.js("window.studio.message()")
    page.js("document.getElementById('save').click()")
    page.wait(f"window.studio.message() !== {json.dumps(again)}")
    expect("tick overwrite" in page.js("window.studio.message()"), "an existing file is kept unless overwrite")
    page.js("document.getElementById('undo').click()")
    settle()
    expect(page.js("window.studio.design()['UPRI_TiePnt_fl']") == state0["points"]["UPRI_TiePnt_fl"], "undo")
    page.js("document.getElementById('redo').click()")
    settle()
    expect(page.js("window.studio.design()['UPRI_TiePnt_fl']") == moved["design"]["UPRI_TiePnt_fl"], "redo")


@check("screenshot")
def _():
    page.js("window.studio.pick('UPRI_TiePnt_fl'); window.studio.view().setView('iso')")
    # The pointer on the toe-heave plot: the readout shows the nearest value.
    x, y = page.js("""(() => { const r = document.querySelectorAll('#plots canvas')[4].getBoundingClientRect();
        return [r.left + 0.8 * r.width, r.top + 0.5 * r.height]; })()""")
    page.mouse("mouseMoved", x, y, "none")
    expect("toe_" in page.js("document.getElementById('readout').textContent"), "no readout")
    settle()
    page.screenshot(os.path.join(out, "studio.png"))
    expect(os.path.getsize(os.path.join(out, "studio.png")) > 50000, "screenshot too small")


@check("the model file edited on disk: the page follows; a broken one is reported")
def _():
    tie = state0["points"]["UPRI_TiePnt_fl"]
    edited = [tie[0], tie[1], tie[2] - 7.5]
    with open(model, "w") as f:
        f.write(set_point(original, "front", "UPRI_TiePnt", edited))
    page.wait(f"JSON.stringify(window.studio.design()['UPRI_TiePnt_fl']) === {json.dumps(json.dumps(edited, separators=(',', ':')))}")
    good = page.js("window.studio.design()")
    with open(model, "w") as f:
        f.write("front: [\n")
    page.wait("window.studio.message().includes('keeps the last good design')")
    expect(page.js("window.studio.design()") == good, "the design changed")
    with open(model, "w") as f:
        f.write(original)


@check("no console error after all that")
def _():
    expect(not page.problems(), f"console: {page.problems()}")


page.close()


@check("Ctrl-C stops the server cleanly")
def _():
    status, printed, err = server.stop()
    expect(status == 0, f"exit status {status}: {err}")
    expect("stopped" in printed, printed)
    with socket.socket() as s:
        expect(s.connect_ex(("127.0.0.1", server.port)) != 0, "still listening")


print(f"{len(passed)} passed, {len(failed)} failed")
sys.exit(1 if failed else 0)
