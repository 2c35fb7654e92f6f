#!/usr/bin/env python3
"""report.html in a real browser: the committed results/default-design (and
the other committed designs), each results/verify-task-ismc/* folder and the
reproduction report are rebuilt by
`sptune report`, loaded in headless Chromium with and without script, and
checked: the figures and tables the files call for are in the DOM (their
counts taken from the files, not from the page), no script error, no request
for anything outside the file, every embedded figure decodes, a click pins a
point's details, the page is within its size limit. Screenshots are saved
for docs/report.md.

  report_browser_test.py --sptune BIN --results DIR --out DIR [--chromium EXE]
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from headless_browser import HeadlessBrowser  # noqa: E402

# The limits docs/report.md states.
DESIGN_VERIFY_LIMIT = 2 * 1024 * 1024
REPRODUCTION_LIMIT = 12 * 1024 * 1024

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what, flush=True)


def count(page, selector):
    return page.evaluate(f"document.querySelectorAll({json.dumps(selector)}).length")


def load(path):
    with open(path) as f:
        return json.load(f)


def design_expectations(folder):
    pareto = load(os.path.join(folder, "pareto.json"))
    gains = load(os.path.join(folder, "gains.json"))
    run = load(os.path.join(folder, "run.json"))
    cert = run["fixed_step_certificate"]
    oos = run.get("out_of_sample", [])
    oos = [] if isinstance(oos, dict) else oos  # {"skipped": why}
    return {
        "#r0-front-0-1 circle.pop": len(pareto["population"]),
        "#r0-front-0-1 circle.point.knee": 1,
        "#r0-front-0-1 circle.point.final": 1,
        "#r0-front-0-1 circle.point.base": 1,
        "#r0-gains tbody tr": len(gains["parameters"]),
        "#r0-genes tbody tr": len(pareto["gene_names"]),
        "#r0-certificate tbody tr": 0 if "skipped" in cert else len(cert["candidates"]) * len(cert["quantities"]),
        "#r0-cases tbody tr": len(gains["objectives_per_case"]) + 1,
        "#r0-hypervolume path.series": 1,
        'svg[id^="r0-trace-"]': 3 * len(gains["cases"]),
        "#r0-out-of-sample tbody tr": sum(len(p["objectives"]) for p in oos),
    }


def verify_expectations(folder):
    v = load(os.path.join(folder, "verify.json"))
    with open(os.path.join(folder, "samples.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    completed = sum(1 for r in rows if r["status"] == "completed")
    failed = sum(1 for r in rows if r["failed"] == "1")
    histograms = len(v["metrics"]) if completed >= 2 else 0
    return {
        'svg[id^="r0-histogram-"]': histograms,
        "line.mark.p95": histograms,
        'svg[id^="r0-failure-"]': len(v["parameters"]),
        "circle.point.failed": failed * len(v["parameters"]),
        "#r0-sensitivity-section rect.bar": len(v["sensitivity"]["ranked"]) * len(v["metrics"]),
        "#r0-worst-sample tbody tr": len(v["worst_sample"]["values"]) + len(v["worst_sample"]["metrics"]),
    }, v


def reproduction_expectations(results):
    studies, figures = [], 0
    for name in sorted(os.listdir(results)):
        record = os.path.join(results, name, "study.json")
        if not os.path.exists(record):
            continue
        studies.append(name)
        figures += sum(1 for f in load(record)["files"]
                       if f.endswith(".svg") and os.path.exists(os.path.join(results, name, f)))
    return studies, figures


def check_page(browser, html, kind, expected, limit, screenshot=None, extra=None):
    size = os.path.getsize(html)
    check(size <= limit, f"{html}: {size} bytes, over the {limit} limit")
    for scripts in (True, False):
        page = browser.open(html, scripts=scripts)
        mode = "with script" if scripts else "without script"
        ran = page.evaluate("document.documentElement.dataset.script || ''")
        check(ran == ("ran" if scripts else ""), f"{html} {mode}: the page script state is '{ran}'")
        check(page.errors() == [], f"{html} {mode}: errors {page.errors()}")
        outside = [u for u in page.requests() if u != page.url and not u.startswith("data:")]
        check(outside == [], f"{html} {mode}: requested {outside}")
        for selector, n in expected.items():
            got = count(page, selector)
            if n == "any":
                check(got > 0, f"{html} {mode}: no {selector}")
            else:
                check(got == n, f"{html} {mode}: {selector} x{got}, expected {n}")
        broken = page.evaluate("Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
                               ".map(i => i.alt)")
        check(broken == [], f"{html} {mode}: images that did not decode: {broken}")
        if extra:
            extra(page, scripts, mode)
        if scripts and screenshot:
            page.screenshot(screenshot, max_height=2600)
            print(f"{kind}: screenshot {screenshot}", flush=True)
        page.close()
    print(f"{kind}: {html} ({size} bytes) checked", flush=True)


def click_pins_details(page, scripts, mode):
    # The first front point's details appear in its figure's panel on a click (script only).
    detail = page.evaluate("""(() => { const p = document.querySelector('#r0-front-0-1 circle.pop');
        p.dispatchEvent(new MouseEvent('click', {bubbles: true}));
        return [p.querySelector('title').textContent,
                document.getElementById('r0-front-0-1-detail').textContent]; })()""")
    check(detail[0].startswith("front point 0") and "genes" not in detail[0] and "=" in detail[0],
          f"design {mode}: the first point's tooltip is '{detail[0]}'")
    if scripts:
        check(detail[1] == detail[0], f"design {mode}: the clicked point's details are not in the panel")
    else:
        check(detail[1] != detail[0], f"design {mode}: the panel changed without script")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sptune", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--chromium", default="chromium")
    a = ap.parse_args()
    if shutil.which(a.chromium) is None:
        print(f"FAIL: {a.chromium} not found: apt-get install chromium (tools/apt-packages.txt)")
        return 1
    os.makedirs(a.out, exist_ok=True)

    def report(folders, out):
        subprocess.run([a.sptune, "report", *folders, "--out", out], check=True, stdout=subprocess.DEVNULL)
        return out

    results = os.path.abspath(a.results)
    design_dir = os.path.join(results, "default-design")
    verify_root = os.path.join(results, "verify-task-ismc")
    verify_dirs = sorted(os.path.join(verify_root, d) for d in os.listdir(verify_root)
                         if os.path.exists(os.path.join(verify_root, d, "verify.json")))
    check(len(verify_dirs) == 6, f"{len(verify_dirs)} verify folders in {verify_root}, expected 6")

    browser = HeadlessBrowser(a.chromium)
    try:
        check_page(browser, report([design_dir], os.path.join(a.out, "design.html")), "design",
                   design_expectations(design_dir), DESIGN_VERIFY_LIMIT, os.path.join(a.out, "report-design.png"),
                   click_pins_details)
        # The other committed designs: every controller family's gains, fuzzy systems among them.
        others = sorted(d for d in os.listdir(results) if d.endswith("-design") and d != "default-design")
        check(len(others) >= 5, f"{len(others)} other committed designs in {results}")
        for d in others:
            folder = os.path.join(results, d)
            check_page(browser, report([folder], os.path.join(a.out, d + ".html")), "design",
                       design_expectations(folder), DESIGN_VERIFY_LIMIT, None, click_pins_details)
        for i, d in enumerate(verify_dirs):
            expected, v = verify_expectations(d)
            rerun = v["worst_sample"]["rerun"]

            def extra(page, scripts, mode, rerun=rerun, d=d):
                text = page.evaluate("document.getElementById('r0-rerun').textContent")
                check(rerun in text, f"{d} {mode}: the rerun command '{rerun}' is not shown ({text})")
                shown = page.evaluate("document.getElementById('r0-failure').textContent")
                check("interval" in shown, f"{d} {mode}: no failure probability interval ({shown})")

            name = os.path.basename(d)
            check_page(browser, report([d], os.path.join(a.out, f"verify-{name}.html")), "verify", expected,
                       DESIGN_VERIFY_LIMIT,
                       os.path.join(a.out, "report-verify.png") if name == "design-delay1" else None, extra)
        studies, figures = reproduction_expectations(results)

        def study_sections(page, scripts, mode):
            for name in studies:  # each study's section, its anchor followed by its heading
                heading = page.evaluate("(() => { let n = document.getElementById(" + json.dumps(name) + ");"
                                        " while (n && !n.nextElementSibling) n = n.parentElement;"
                                        " n = n ? n.nextElementSibling : null;"
                                        " return n ? n.tagName + ' ' + n.textContent : ''; })()")
                check(heading.startswith("H2 " + name), f"reproduction {mode}: section {name} starts with '{heading}'")
            check(len(studies) >= 11, f"reproduction: {len(studies)} studies in {results}")

        check_page(browser, report([results], os.path.join(a.out, "reproduction.html")), "reproduction",
                   {"img": figures, "table": "any"}, REPRODUCTION_LIMIT, os.path.join(a.out, "report-reproduction.png"),
                   study_sections)
    finally:
        browser.close()
    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("all report pages checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
