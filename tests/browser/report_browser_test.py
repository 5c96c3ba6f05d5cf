#!/usr/bin/env python3
"""report.html in a real headless Chromium (docs/results.md "report.html").

Runs a small suite (go1 trotting over rough ground, one traced episode) with the locobench command into a temporary
directory, opens its report.html from disk (file://) and checks what a person would see:
  - the page loads with no console error and the replay says it is ready;
  - a screenshot of the replay is not uniform, shows terrain, and the robot's colour near the image centre
    (the camera looks at the base);
  - moving the time slider with the keyboard moves the robot: the pose the page exposes (data-base-pose) changes,
    the base has walked, and the screenshot changes; play advances the frame.
A second suite (two robots, two policies, level ground and stairs, two seeds) checks the page's tables and choices:
  - at 1400 px the page has no horizontal scroll, and neither has any table of its first section (the summary);
  - a click on a header sorts the rows by that column, both ways; choosing a robot, or typing a filter, hides the
    other rows; the wide aggregates table opens compact and shows every column on demand;
  - the replay opens on the episode that fell, and the episode list words every outcome.
Exit 0 pass, 1 fail, 77 skipped (no browser here; fails instead when LOCOBENCH_REQUIRE_BROWSER=1, as in CI).
"""
import argparse
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"


def unavailable(why):
    if os.environ.get("LOCOBENCH_REQUIRE_BROWSER") == "1":
        print(f"FAIL: {why}; LOCOBENCH_REQUIRE_BROWSER=1 (scripts/setup.sh test installs chromium, chromium-driver, "
              "python3-selenium and python3-pil)")
        sys.exit(1)
    print(f"SKIP: {why}; install Debian's chromium chromium-driver python3-selenium python3-pil to run this test")
    sys.exit(SKIP)


try:
    from PIL import Image
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError as error:
    unavailable(f"python module {error.name} is missing")
for program in (CHROMIUM, CHROMEDRIVER):
    if not os.access(program, os.X_OK):
        unavailable(f"{program} is not installed")

SUITE = {
    "schema_version": 1,
    "name": "browser",
    "robots": ["go1"],
    "policies": ["builtin:trot"],
    "terrains": [{"type": "random_uniform", "difficulty": 0.6}],
    "commands": [{"name": "forward", "vx_mps": 0.5}],
    "seeds": [0],
    "episode_length_s": 3,
    "traces": "first_seed",
}

# Ask1's level-ground seed policy falls on 0.19 m stairs (docs/training.md); builtin:trot climbs 0.05 m ones.
TABLE_SUITE = {
    "schema_version": 1,
    "name": "browser_tables",
    "robots": ["go1", "ask1"],
    "policies": ["builtin:trot", {"name": "ask1-seed", "robots": ["ask1"]}],
    "terrains": [{"type": "flat"}, {"type": "stairs_straight", "difficulties": [0.0, 0.8]}],
    "commands": [{"name": "forward", "vx_mps": 0.4}],
    "seeds": [0, 1],
    "episode_length_s": 4,
    "gait": {"frequency_hz": 2.5, "swing_height_m": 0.1},
    "traces": "first_seed",
}


def robot_pixels(image, box):
    """Pixels of the robot's colour (orange: red well above green and blue; terrain and sky never are) in box."""
    count = 0
    for r, g, b in image.crop(box).getdata():
        if r > g + 40 and r > b + 90:
            count += 1
    return count


def terrain_pixels(image):
    """Pixels of the terrain's blue-grey ramp (blue at least green, green above red) that are not the sky."""
    sky = (0xDF, 0xE7, 0xEF)
    count = 0
    for r, g, b in image.getdata():
        if b >= g - 8 and g > r and max(abs(r - sky[0]), abs(g - sky[1]), abs(b - sky[2])) > 12:
            count += 1
    return count


def changed_fraction(a, b):
    changed = sum(1 for p, q in zip(a.getdata(), b.getdata()) if max(abs(x - y) for x, y in zip(p, q)) > 24)
    return changed / (a.width * a.height)


def column_texts(driver, table, column):
    """The text of one column in the table's visible rows, top to bottom."""
    return driver.execute_script(
        "return Array.from(arguments[0].tBodies[0].rows).filter(r => r.style.display !== 'none')"
        ".map(r => r.cells[arguments[1]].textContent.trim());", table, column)


def check_tables(driver, report, check):
    driver.set_window_size(1400, 1000)
    driver.get("file://" + report)
    WebDriverWait(driver, 120).until(lambda d: d.execute_script(
        "const v = document.getElementById('replay'); return !!v && (v.dataset.ready === '1' || !!v.dataset.error);"))
    inner = driver.execute_script("return window.innerWidth;")
    page = driver.execute_script("return document.documentElement.scrollWidth;")
    check(page <= inner, f"no horizontal scroll at 1400 px (page {page} px, window {inner} px)")
    boxes = driver.execute_script(
        "return Array.from(document.querySelectorAll('#summary .table-box')).map(b => [b.scrollWidth, b.clientWidth]);")
    check(boxes and all(w <= c for w, c in boxes), f"every summary table fits its section: {boxes}")

    first = driver.find_element(By.CSS_SELECTOR, "#summary h2").text
    check(first == "Leaderboard", f"the summary opens with the leaderboard (first heading: {first!r})")
    board = driver.find_element(By.XPATH, "//section[@id='summary']//h2[.='Leaderboard']/following::table[1]")
    board_headers = [th.text.strip().rstrip(" ▲▼") for th in board.find_elements(By.CSS_SELECTOR, "thead th")]
    check(board_headers[:2] == ["policy", "flat tracking error (m/s)"] and board.is_displayed(),
          f"the leaderboard table shows policies and their flat tracking error: {board_headers[:3]}")
    table = driver.find_element(By.XPATH, "//section[@id='summary']//h2[.='Aggregates']/following::table[1]")
    check(table.get_attribute("data-sortable") == "1", "the aggregates table is sortable")
    headers = [th.text.strip().rstrip(" ▲▼") for th in table.find_elements(By.CSS_SELECTOR, "thead th")]
    difficulty = headers.index("difficulty")
    header = table.find_elements(By.CSS_SELECTOR, "thead th")[difficulty]
    header.click()
    up = [float(t.split()[0]) for t in column_texts(driver, table, difficulty)]
    check(up == sorted(up) and up[0] < up[-1], f"a click sorts by difficulty, ascending: {up}")
    header.click()
    down = [float(t.split()[0]) for t in column_texts(driver, table, difficulty)]
    check(down == sorted(up, reverse=True), f"a second click sorts descending: {down}")

    robots = column_texts(driver, table, headers.index("robot"))
    choice = table.find_element(By.XPATH, "preceding::select[@data-filter-column='robot'][1]")
    choice.send_keys("ask1")
    shown = column_texts(driver, table, headers.index("robot"))
    check(shown and set(shown) == {"ask1"} and len(shown) < len(robots),
          f"choosing robot ask1 leaves only its rows ({len(shown)} of {len(robots)})")
    text = table.find_element(By.XPATH, "preceding::input[@data-filter-text][1]")
    text.send_keys("ask1-seed")
    policies = column_texts(driver, table, headers.index("policy"))
    check(policies and set(policies) == {"ask1-seed"}, f"the text filter keeps rows that contain it: {set(policies)}")

    hidden = driver.execute_script(
        "return Array.from(arguments[0].tHead.rows[0].cells).filter(c => c.style.display === 'none').length;", table)
    check(len(headers) > 10 and hidden > 0, f"the {len(headers)}-column table opens compact ({hidden} hidden)")
    button = table.find_element(By.XPATH, "preceding::button[@data-columns][1]")
    button.click()
    hidden = driver.execute_script(
        "return Array.from(arguments[0].tHead.rows[0].cells).filter(c => c.style.display === 'none').length;", table)
    check(hidden == 0 and button.get_attribute("data-columns") == "all", "one click shows every column")

    view = driver.find_element(By.ID, "replay")
    opened = driver.execute_script(
        "const s = document.getElementById('replay-episode'); return s.options[s.selectedIndex].text;")
    check(view.get_attribute("data-episode") == view.get_attribute("data-first"),
          "the replay shows the episode the page chose")
    check("fell at" in opened, f"the replay opens on the episode that fell: {opened}")
    outcomes = [td.text for td in driver.find_elements(By.CSS_SELECTOR, "table.episode-list tbody td:last-child")]
    check(any(o.startswith("fell at") for o in outcomes) and any(o.startswith("completed, ") for o in outcomes),
          f"the episode list words each outcome: {outcomes}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--locobench", required=True)
    args = parser.parse_args()
    keep = bool(os.environ.get("LOCOBENCH_KEEP_TEST_FILES"))
    work = tempfile.mkdtemp(prefix="locobench-browser-")
    failures = []

    def check(condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            failures.append(what)

    try:
        suite = os.path.join(work, "suite.json")
        with open(suite, "w") as f:
            json.dump(SUITE, f)
        results = os.path.join(work, "results")
        subprocess.run([args.locobench, "run", suite, "--out", results, "--quiet"], check=True)
        report = os.path.join(results, "report.html")
        check(os.path.isfile(report), "locobench run wrote report.html")

        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for flag in ("--headless=new", "--no-sandbox", "--no-first-run", "--disable-quic", "--disable-sync",
                     "--disable-background-networking", "--disable-component-update", "--window-size=1280,1000",
                     # WebGL on the CPU (no GPU in CI): SwiftShader, which Chromium now enables only on request.
                     "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                     f"--user-data-dir={os.path.join(work, 'profile')}"):
            options.add_argument(flag)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        try:
            driver.get("file://" + report)
            WebDriverWait(driver, 120).until(lambda d: d.execute_script(
                "const v = document.getElementById('replay');"
                "return !!v && (v.dataset.ready === '1' || !!v.dataset.error);"))
            view = driver.find_element(By.ID, "replay")
            error = view.get_attribute("data-error")
            check(not error, f"the replay is ready (data-error: {error})")
            if error:
                return 1
            driver.execute_script("arguments[0].scrollIntoView();", view)
            canvas = driver.find_element(By.CSS_SELECTOR, "#replay-canvas canvas")
            before = Image.open(io.BytesIO(canvas.screenshot_as_png)).convert("RGB")
            before.save(os.path.join(work, "before.png"))
            w, h = before.size
            centre = (int(0.4 * w), int(0.4 * h), int(0.6 * w), int(0.6 * h))
            colours = len(set(before.getdata()))
            check(colours > 100, f"the screenshot is not uniform ({colours} colours)")
            orange = robot_pixels(before, centre)
            check(orange > 0.01 * (0.2 * w) * (0.2 * h), f"the robot's colour near the centre ({orange} pixels)")
            ground = terrain_pixels(before)
            check(ground > 0.2 * w * h, f"terrain in the screenshot ({ground} of {w * h} pixels)")

            pose_before = json.loads(view.get_attribute("data-base-pose"))
            slider = driver.find_element(By.ID, "replay-time")
            last = int(slider.get_attribute("max"))
            check(last >= 50, f"the slider spans the episode ({last + 1} frames)")
            slider.send_keys(Keys.END)  # as a person moves it, with the keyboard
            WebDriverWait(driver, 30).until(lambda d: view.get_attribute("data-frame") == str(last))
            pose_after = json.loads(view.get_attribute("data-base-pose"))
            check(pose_after != pose_before, f"the slider moved the robot: {pose_before[:3]} → {pose_after[:3]}")
            walked = ((pose_after[0] - pose_before[0]) ** 2 + (pose_after[1] - pose_before[1]) ** 2) ** 0.5
            check(walked > 0.5, f"the base walked ({walked:.2f} m in 3 s at 0.5 m/s)")
            after = Image.open(io.BytesIO(canvas.screenshot_as_png)).convert("RGB")
            after.save(os.path.join(work, "after.png"))
            fraction = changed_fraction(before, after)
            check(fraction > 0.01, f"the screenshot changed with the slider ({100 * fraction:.1f} % of pixels)")
            check(robot_pixels(after, centre) > 0.01 * (0.2 * w) * (0.2 * h), "the robot is still in view")

            slider.send_keys(Keys.HOME)
            WebDriverWait(driver, 30).until(lambda d: view.get_attribute("data-frame") == "0")
            driver.find_element(By.ID, "replay-play").click()
            time.sleep(1.0)
            frame = int(view.get_attribute("data-frame"))
            check(frame > 0, f"play advances the replay (frame {frame} after 1 s)")

            severe = [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]
            check(not severe, f"no console errors: {severe}")

            tables = os.path.join(work, "tables.json")
            with open(tables, "w") as f:
                json.dump(TABLE_SUITE, f)
            tables_out = os.path.join(work, "tables")
            subprocess.run([args.locobench, "run", tables, "--out", tables_out, "--quiet"], check=True)
            check_tables(driver, os.path.join(tables_out, "report.html"), check)
        finally:
            driver.quit()
    finally:
        if keep:
            print(f"files kept in {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
