#!/usr/bin/env python3
"""`dynlift serve`'s page in a real browser: headless Chromium over the DevTools protocol.

Starts `dynlift serve --port 0`, reads its URL, loads the page and checks:
- moving the object-mass slider shows the L_B that `dynlift design --json --set object.mass=V` prints;
- the lift animation advances frames when played;
- an exercise answered right and wrong: the page says which;
- no console error, no exception, no CSP violation;
- a link with the scenario in its address reopens that case;
- a rejected value shows its one-line message and keeps the last good view, and the controls and
  the address go back to it;
- a cleared number box shows an error beside the field and sends nothing;
- the phase portrait (paper mode) has no point at θ < 0, and its trajectory is the samples';
- the CoPn chart samples φ* itself, where |J_B| vanishes;
- the headline says something, and the page cites no report section (§) it does not have;
- for three presets the headline is the design's verdict sentence that `dynlift simulate` prints first;
- a screenshot that is not blank;
- no request outside the server's origin (Network events);
and prints the slider-to-redrawn time (a measurement, not asserted).

Usage: serve_page_test.py DYNLIFT [--screenshot FILE.png] [--url URL (a running server)]
Exit status 0 when every check passes, 1 otherwise (Chromium missing included).
"""

import argparse
import base64
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
import png_check  # noqa: E402

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def start_server(dynlift):
    proc = subprocess.Popen([dynlift, "serve", "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        m = re.search(r"http://[0-9.:\[\]a-z]+/?", line)
        if m:
            return proc, m.group(0).rstrip("/")
    proc.kill()
    raise SystemExit("dynlift serve printed no URL: " + proc.stderr.read())


def design_L_B(dynlift, mass):
    out = subprocess.run([dynlift, "design", "--json", "--set", "object.mass=%s" % mass], capture_output=True,
                         text=True, check=True).stdout
    return json.loads(out)["L_B"]


def no_console_errors(browser, ignore=lambda entry: False):
    errors = [e["params"]["entry"]["text"] for e in browser.events_of("Log.entryAdded")
              if e["params"]["entry"]["level"] == "error" and not ignore(e["params"]["entry"])]
    errors += [json.dumps(e["params"]["args"])[:300] for e in browser.events_of("Runtime.consoleAPICalled")
               if e["params"]["type"] in ("error", "assert")]
    errors += [e["params"]["exceptionDetails"].get("text", "") + " " +
               json.dumps(e["params"]["exceptionDetails"].get("exception", {}))[:300]
               for e in browser.events_of("Runtime.exceptionThrown")]
    check(not errors, "no console errors" + ("" if not errors else ": " + " | ".join(errors)))


def report_animation(browser, dynlift):
    """report.html (file://, self-contained): the same animation draws and plays, nothing is fetched."""
    work = tempfile.mkdtemp(prefix="dynlift-report-")
    subprocess.run([dynlift, "report", "--out", work + "/report"], check=True, capture_output=True)
    page = "file://" + work + "/report/report.html"
    browser.send("Page.navigate", {"url": page})
    browser.wait_for("!!(document.querySelector('[data-lift-animation]') && "
                     "document.querySelector('[data-lift-animation]').liftAnimation)", timeout=60)
    a = "document.querySelector('[data-lift-animation]').liftAnimation"
    n = browser.evaluate(a + ".samples.length")
    check(n > 100, "report.html's animation holds %d samples" % n)
    before = browser.evaluate(a + ".framesDrawn")
    browser.evaluate("document.querySelector('[data-lift-animation] .lift-play').click()")
    time.sleep(1.5)
    after = browser.evaluate("({drawn: %s.framesDrawn, frame: %s.frame})" % (a, a))
    check(after["drawn"] >= before + 2 and after["frame"] > 0,
          "report.html's animation advances: frame %d, %d frames drawn" % (after["frame"], after["drawn"] - before))
    gap = browser.evaluate("""(() => { const a = %s; let m = 0;
        a.samples.forEach((s, i) => { const h = a.poses[i].hand;
          m = Math.max(m, Math.hypot(h[0] - s.object_x, h[1] - s.object_z)); }); return m; })()""" % a)
    check(gap < 1e-4, "its hand is at the grasp point to the data's 6 digits: %.2g m" % gap)
    no_console_errors(browser)
    # Its figures are data: URIs (inline); anything else but the page itself is a fetch.
    urls = [e["params"]["request"]["url"] for e in browser.events_of("Network.requestWillBeSent")]
    fetched = [u[:100] for u in urls if u != page and not u.startswith("data:")]
    check(page in urls and not fetched, "report.html fetches nothing (%d inline data: images)%s" % (
        sum(u.startswith("data:") for u in urls), "" if not fetched else ": " + ", ".join(fetched)))


def page_views(browser):
    """The first scenario (the paper's default): the phase portrait, the CoPn chart, the words."""
    browser.wait_for("dynliftPage.quiet() && dynliftPage.copn && dynliftPage.copn.length > 0", timeout=120)
    phase = browser.evaluate("""(() => { const c = dynliftPage.charts['phase-chart'];
        const sets = c.data.datasets.map(d => ({label: d.label, n: d.data.length,
          xmin: Math.min(...d.data.map(p => p.x))}));
        const i = dynliftPage.sim.samples.columns.indexOf('theta_A');
        const rows = dynliftPage.sim.samples.rows.filter(r => r[i] !== null);
        return {sets, samples: rows.length, mode: dynliftPage.mode,
                title: c.options.scales.x.title.text}; })()""")
    motion = next((d for d in phase["sets"] if d["label"].startswith("the motion")), None)
    below = [d for d in phase["sets"] if d["n"] and d["xmin"] < 0]
    check(phase["mode"] == "paper" and motion is not None and motion["n"] > 10 and not below,
          "paper mode: the phase portrait draws the motion (%s points from %d samples) and no point at "
          "theta < 0%s" % (motion and motion["n"], phase["samples"], "" if not below else ": " + json.dumps(below)))
    check("deg" in phase["title"], "the phase portrait is in deg (%r)" % phase["title"])
    copn = browser.evaluate("""(() => { const star = dynliftPage.copnPhiStar;
        const pts = dynliftPage.copn; const at = pts.find(p => p.phi === star);
        return {star, design_star: dynliftPage.design.lift_angle_exact_deg, n: pts.length,
                at: at || null, maxJ: Math.max(...pts.map(p => p.JB)),
                drawn: dynliftPage.charts['copn-chart'].data.datasets[1].data.some(p => p.x === star)}; })()""")
    # At phi* with its own t_f*(phi*) the design is the exact one: |J_B| is that of the exact
    # design (rounding), against ~10 N s elsewhere; 1e-6 of the largest leaves room.
    at = copn.get("at")
    ok = (at is not None and copn.get("drawn") and copn.get("star") == copn.get("design_star")
          and at["JB"] < 1e-6 * copn["maxJ"])
    check(ok, "the CoPn chart samples phi* = %s deg itself (%d points): |J_B| there %s N s, largest %s N s"
          % (copn.get("star"), copn.get("n", 0), at and "%.3g" % at["JB"], "%.3g" % copn.get("maxJ", 0)))
    words = browser.evaluate("({headline: document.getElementById('headline')?.textContent || '', "
                             "text: document.querySelector('main').innerText})")
    check(words["headline"].strip() not in ("", "…"), "the headline says %r" % words["headline"][:160])
    sections = sorted(set(re.findall(r"§\s*\d+", words["text"])))
    check(not sections, "the page cites no report section it lacks%s" % ("" if not sections else ": " + ", ".join(sections)))


def simulate_sentence(dynlift, mode, sets):
    """The first line of `dynlift simulate`: the design's verdict sentence, as the report opens with it."""
    args = [dynlift, "simulate", "--mode", mode, "--out", tempfile.mkdtemp(prefix="dynlift_headline_")]
    for k, v in sets.items():
        args += ["--set", "%s=%s" % (k, json.dumps(v))]
    out = subprocess.run(args, capture_output=True, text=True, timeout=300)
    return out.stdout.split("\n", 1)[0] if out.returncode == 0 else "exit %d: %s" % (out.returncode, out.stderr)


def preset_headlines(browser, dynlift):
    """For three presets the headline is the design's verdict sentence, the command line's."""
    for i in (0, 1, 3):
        browser.wait_for("dynliftPage.quiet()", timeout=120)
        g = browser.evaluate("""(() => { const s = document.getElementById('preset'); const g = dynliftPage.generation;
            s.value = '%d'; s.dispatchEvent(new Event('change', {bubbles: true})); return g; })()""" % i)
        browser.wait_for("dynliftPage.generation > %d && dynliftPage.idle()" % g, timeout=120)
        preset = browser.evaluate("({mode: dynliftPage.mode, set: dynliftPage.set, "
                                  "headline: document.getElementById('headline').textContent})")
        expected = simulate_sentence(dynlift, preset["mode"], preset["set"])
        check(preset["headline"] == expected, "preset %d (%s): the headline is the verdict sentence %r (page: %r)"
              % (i, preset["mode"], expected[:120], preset["headline"][:120]))


def cleared_field(browser):
    """An empty number box is an error beside the field; no request, the view and the address stay."""
    browser.wait_for("dynliftPage.quiet()", timeout=120)  # the slow views too: they request on their own
    before = browser.evaluate("({g: dynliftPage.generation, hash: location.hash})")
    sent = len(browser.events_of("Network.requestWillBeSent"))
    browser.evaluate("""(() => { const n = document.querySelector('input[type=number][data-key="impact.torso_pitch_deg"]');
        n.value = ''; n.dispatchEvent(new Event('change', {bubbles: true})); })()""")
    time.sleep(0.5)  # longer than the debounce (100 ms): a request would have been sent by now
    after = browser.evaluate("""(() => { const c = document.querySelector('.control[data-key="impact.torso_pitch_deg"]');
        return {g: dynliftPage.generation, hash: location.hash, idle: dynliftPage.idle(),
                error: c.querySelector('.field-error')?.textContent || '', invalid: c.classList.contains('invalid')}; })()""")
    events = browser.events_of("Network.requestWillBeSent")
    now = len(events)
    check(after["error"] != "" and after["invalid"] and now == sent and after["g"] == before["g"]
          and after["hash"] == before["hash"] and after["idle"],
          "a cleared impact.torso_pitch_deg shows %r beside the field and sends nothing (%d requests%s)"
          % (after["error"], now - sent, "".join(" " + e["params"]["request"]["url"] for e in events[sent:])))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dynlift")
    ap.add_argument("--screenshot", help="also write a full-size screenshot of the page here (the README's)")
    ap.add_argument("--url", help="use this running server instead of starting one")
    ap.add_argument("--report", action="store_true", help="check report.html's animation instead of the page")
    args = ap.parse_args()
    chromium = cdp.find_chromium()
    if not chromium:
        print("FAIL  chromium is not installed: `bash scripts/test.sh` installs the Debian package chromium")
        return 1
    if args.report:
        browser = cdp.Browser(chromium, window=(1280, 1000))
        try:
            browser.attach_page()
            report_animation(browser, args.dynlift)
        except cdp.CdpError as e:
            check(False, "browser: %s" % e)
        finally:
            browser.close()
        print("%d failure(s)" % len(failures))
        return 1 if failures else 0
    server = None
    if args.url:
        url = args.url.rstrip("/")
    else:
        server, url = start_server(args.dynlift)
    origin = urllib.parse.urlsplit(url)
    browser = cdp.Browser(chromium, window=(1280, 1000))
    try:
        browser.attach_page()
        browser.send("Page.navigate", {"url": url + "/"})
        browser.wait_for("window.dynliftPage && dynliftPage.generation >= 1", timeout=60)
        check(True, "the page loads and draws its first scenario")
        page_views(browser)
        preset_headlines(browser, args.dynlift)

        # The object-mass slider: the shown L_B is the CLI's.
        moved = browser.evaluate("""(() => {
            const s = document.querySelector('input[type=range][data-key="object.mass"]');
            const g = dynliftPage.generation;
            s.value = String(Number(s.value) + 1.5);
            s.dispatchEvent(new Event('input', {bubbles: true}));
            return {value: s.value, generation: g};
        })()""")
        browser.wait_for("dynliftPage.generation > %d && !document.body.classList.contains('computing')"
                         % moved["generation"], timeout=10)
        shown = browser.evaluate("document.getElementById('L_B').dataset.value")
        expected = design_L_B(args.dynlift, moved["value"])
        check(float(shown) == expected,
              "object.mass = %s: the page shows L_B = %s, `dynlift design --json` says %r" % (moved["value"], shown,
                                                                                            expected))
        times = []
        for v in ("5", "7", "5.5"):
            browser.wait_for("dynliftPage.quiet()", timeout=60)  # a user who looks before moving again
            g = browser.evaluate("""(() => {
                const s = document.querySelector('input[type=range][data-key="object.mass"]');
                const g = dynliftPage.generation;
                s.value = '%s';
                s.dispatchEvent(new Event('input', {bubbles: true}));
                return {generation: g, value: s.value}; })()""" % v)
            last = g["value"]  # the slider's own value (its step rounds what it is given)
            browser.wait_for("dynliftPage.generation > %d" % g["generation"], timeout=30)
            times.append(browser.evaluate("dynliftPage.lastRedrawMs"))
        browser.wait_for("dynliftPage.idle()", timeout=10)
        times.sort()
        print("measured: page render (ms) " + json.dumps(browser.evaluate("dynliftPage.renderMs")), flush=True)
        print("measured: slider-to-redrawn time (design + verify + simulate, charts and animation redrawn): "
              "median %.1f ms, max %.1f ms over %d moves (target <= 150 ms; load average %.1f)"
              % (times[len(times) // 2], times[-1], len(times), os.getloadavg()[0]), flush=True)
        # Each redraw must leave a chart as tall as its box: a chart sized by a box that is sized by
        # the chart grows on every redraw (to 33 million pixels, seconds per frame).
        charts = browser.evaluate("""[...document.querySelectorAll('.chart-box canvas')].map(c =>
            ({id: c.id, canvas: c.clientHeight, box: c.parentElement.clientHeight}))""")
        grown = [c for c in charts if c["canvas"] > c["box"] or c["box"] > 400]
        check(len(charts) >= 6 and not grown,
              "after %d redraws the %d charts are as tall as their boxes (<= 400 px)%s"
              % (browser.evaluate("dynliftPage.generation"), len(charts), "" if not grown else ": " + json.dumps(grown)))
        shown = browser.evaluate("document.getElementById('L_B').dataset.value")
        check(float(shown) == design_L_B(args.dynlift, last),
              "after three more moves the page shows the L_B of the last mass, %s kg" % last)

        # The animation: frames advance when it plays.
        browser.wait_for("dynliftPage.quiet()", timeout=60)
        before = browser.evaluate("({frame: dynliftPage.anim.frame, drawn: dynliftPage.anim.framesDrawn})")
        browser.evaluate("document.querySelector('.lift-play').click()")
        time.sleep(1.5)
        after = browser.evaluate("({frame: dynliftPage.anim.frame, drawn: dynliftPage.anim.framesDrawn, "
                                 "playing: dynliftPage.anim.playing})")
        check(after["drawn"] >= before["drawn"] + 2 and after["frame"] > before["frame"],
              "the animation advances: frame %d -> %d, %d frames drawn" % (before["frame"], after["frame"],
                                                                           after["drawn"] - before["drawn"]))
        if args.screenshot:  # the README's: the lift just after the impact, beside the controls
            browser.evaluate("(() => { const a = dynliftPage.anim; a.pause(); "
                             "a.seek(a.samples.findIndex(s => s.phase !== 'preliminary') + 60); })()")
            data = browser.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True, "clip": {
                "x": 0, "y": 0, "width": 1280, "height": 1500, "scale": 1}})["data"]
            with open(args.screenshot, "wb") as f:
                f.write(base64.b64decode(data))
            print("wrote " + args.screenshot)
        # The drawn hand is at the box's grasp point: forward kinematics from q1..q7 and the
        # link lengths agrees with the simulation's own object point.
        gap = browser.evaluate("""(() => { const a = dynliftPage.anim; let m = 0;
            a.samples.forEach((s, i) => { const h = a.poses[i].hand;
              m = Math.max(m, Math.hypot(h[0] - s.object_x, h[1] - s.object_z)); }); return m; })()""")
        check(gap < 1e-6, "the animation's hand (forward kinematics) is at the simulated grasp point: %.2g m" % gap)

        # An exercise, answered right and wrong: the page says which.
        browser.wait_for("document.querySelectorAll('.exercise').length > 0", timeout=10)
        questions = browser.evaluate("[...document.querySelectorAll('.exercise')].map(e => ({id: e.dataset.id, "
                                     "title: e.dataset.title, text: e.querySelector('.question').textContent}))")
        target = next((q for q in questions if "r_{BF}" in q["title"] and re.search(r"φ = ([0-9.]+)", q["text"])),
                      None)
        check(target is not None, "the |r_BF| exercise is on the page (%d exercises)" % len(questions))
        if target:
            phi = re.search(r"φ = ([0-9.]+)", target["text"]).group(1)
            # The exercise is on the page's scenario: the CLI gets the same --set values.
            sets = []
            for k, v in browser.evaluate("dynliftPage.set").items():
                sets += ["--set", "%s=%s" % (k, json.dumps(v))]
            out = subprocess.run([args.dynlift, "design", "--json", *sets, "--set", "impact.lift_angle_deg=" + phi],
                                 capture_output=True, text=True, check=True).stdout
            right = json.loads(out)["r_BF"]
            for answer, word in ((right, "Right"), (right * 1.2 + 0.05, "Wrong")):
                said = browser.evaluate("""(async () => {
                    const e = document.querySelector('.exercise[data-id="%s"]');
                    const r = e.querySelector('.result');
                    r.textContent = '';
                    e.querySelector('input').value = '%r';
                    e.querySelector('button').click();
                    for (let i = 0; i < 200 && (r.textContent === '' || r.textContent.startsWith('checking')); ++i)
                      await new Promise(res => setTimeout(res, 25));
                    return r.textContent; })()""" % (target["id"], answer), await_promise=True)
                check(said.startswith(word), "exercise %s answered %.6g: the page says %r" % (target["id"], answer, said))

        # A link reopens its case: the scenario is in the address.
        g = browser.evaluate("dynliftPage.generation")
        browser.send("Page.navigate", {"url": url + "/#mode=exact&object.mass=6"})
        browser.wait_for("window.dynliftPage && dynliftPage.generation > %d && dynliftPage.idle()" % g, timeout=60)
        out = subprocess.run([args.dynlift, "design", "--json", "--mode", "exact", "--set", "object.mass=6"],
                             capture_output=True, text=True, check=True).stdout
        shown = browser.evaluate("({mode: document.getElementById('mode').value, "
                                 "L_B: document.getElementById('L_B').dataset.value})")
        check(shown["mode"] == "exact" and float(shown["L_B"]) == json.loads(out)["L_B"],
              "the link #mode=exact&object.mass=6 reopens that case: mode %s, L_B %s" % (shown["mode"], shown["L_B"]))

        # A cleared number box: an error beside it, nothing sent, nothing changed.
        cleared_field(browser)

        # Bad input: a 400 is shown and the last good view stays.
        good = browser.evaluate("({hash: location.hash, num: document.querySelector("
                                "'input[type=number][data-key=\"object.mass\"]').value})")
        g = browser.evaluate("dynliftPage.generation")
        browser.evaluate("""(() => { const n = document.querySelector('input[type=number][data-key="object.mass"]');
            n.value = '-3'; n.dispatchEvent(new Event('change', {bubbles: true})); })()""")
        msg = browser.wait_for("document.getElementById('status').classList.contains('error') && "
                               "document.getElementById('status').textContent", timeout=10)
        check("object.mass" in msg and browser.evaluate("dynliftPage.generation") == g,
              "a rejected mass is shown (%r) and the last good view stays" % msg)
        after = browser.evaluate("""(() => { const k = 'object.mass';
            const c = document.querySelector('.control[data-key="' + k + '"]');
            return {hash: location.hash, num: c.querySelector('input[type=number]').value,
                    slider: c.querySelector('input[type=range]').value,
                    error: c.querySelector('.field-error')?.textContent || ''}; })()""")
        check(after["hash"] == good["hash"] and after["num"] == good["num"] and "-3" not in after["hash"]
              and "object.mass" in after["error"],
              "after the rejection the controls and the address are the last good scenario's (mass box %s, "
              "address %r) and the field says why (%r)" % (after["num"], after["hash"], after["error"][:80]))

        # The screenshot is not blank (decoded at half size: the pure-Python decoder is slow).
        work = tempfile.mkdtemp(prefix="dynlift-shot-")
        shot = os.path.join(work, "page.png")
        data = browser.send("Page.captureScreenshot", {"format": "png", "clip": {
            "x": 0, "y": 0, "width": 1280, "height": 1000, "scale": 0.5}})["data"]
        with open(shot, "wb") as f:
            f.write(base64.b64decode(data))
        w, h, colours, coloured = png_check.colour_stats(shot)
        check(w == 640 and h == 500 and colours > 50 and coloured > 0.002,
              "the screenshot is drawn: %dx%d, %d colours, %.1f%% coloured" % (w, h, colours, 100 * coloured))

        # No console error, no exception, no CSP violation.
        # (Chromium logs each HTTP 400 as a failed resource: the rejected mass above, on purpose.)
        no_console_errors(browser, lambda entry: entry.get("source") == "network" and "status of 400" in entry["text"])

        # Every request the page made went to the server.
        urls = [e["params"]["request"]["url"] for e in browser.events_of("Network.requestWillBeSent")]
        outside = [u for u in urls if urllib.parse.urlsplit(u)[:2] != origin[:2]]
        check(urls and not outside, "%d requests, none outside %s://%s%s" % (
            len(urls), origin.scheme, origin.netloc, "" if not outside else ": " + ", ".join(outside[:5])))
    except cdp.CdpError as e:
        check(False, "browser: %s" % e)
        for ev in browser.events:  # what the page said before it failed
            if ev.get("method") in ("Log.entryAdded", "Runtime.exceptionThrown", "Runtime.consoleAPICalled"):
                print("      " + json.dumps(ev["params"])[:400])
    finally:
        browser.close()
        if server:
            server.terminate()
            try:
                server.wait(timeout=10)
            except subprocess.TimeoutExpired:
                server.kill()
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
