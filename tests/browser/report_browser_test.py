#!/usr/bin/env python3
"""report.html in a real headless Chromium (docs/results.md "report.html").

Runs a small suite (go1 trotting over rough ground, one traced episode) with the locobench command into a temporary
directory, opens its report.html from disk (file://) and checks what a person would see:
  - the page loads with no console error and the replay says it is ready;
  - a screenshot of the replay is not uniform, shows terrain, and the robot's colour near the image centre
    (the camera looks at the base);
  - moving the time slider with the keyboard moves the robot: the pose the page exposes (data-base-pose) changes,
    the base has walked, and the screenshot changes; play advances the frame.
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
