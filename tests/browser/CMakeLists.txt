# report.html in a real headless Chromium (report_browser_test.py), driven through chromium-driver by Debian's
# python3-selenium; screenshots read with python3-pil. Debian's own python3 is used: its packages are not on the path
# of another python3 (pyenv, a virtualenv). Without a browser the test is skipped (exit 77, "Skipped" in CTest, with
# the reason in its output) unless LOCOBENCH_REQUIRE_BROWSER=1 — scripts/setup.sh test sets it, so CI fails instead.
find_program(LOCOBENCH_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT LOCOBENCH_DEBIAN_PYTHON3)
  find_program(LOCOBENCH_DEBIAN_PYTHON3 python3 REQUIRED)
endif()
add_test(NAME browser_report_html
         COMMAND ${LOCOBENCH_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
                 --locobench $<TARGET_FILE:locobench>)
set_tests_properties(browser_report_html PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)
