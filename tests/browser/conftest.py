"""Fixtures of the browser tests: the imbbop program, a scratch directory under the build
directory (screenshots stay there), and one headless Debian chromium for the whole session.

Run by ctest (tests/CMakeLists.txt) as
  IMBBOP=build/imbbop IMBBOP_BROWSER_OUT=build/browser /usr/bin/python3 -m pytest tests/browser
"""
import os
import shutil
import subprocess

import pytest


@pytest.fixture(scope="session")
def imbbop():
    path = os.environ.get("IMBBOP")
    assert path and os.access(path, os.X_OK), "set IMBBOP to the imbbop program"
    return os.path.abspath(path)


@pytest.fixture(scope="session")
def out_dir():
    path = os.path.abspath(os.environ.get("IMBBOP_BROWSER_OUT", "browser-out"))
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


@pytest.fixture(scope="session")
def data_dir():
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


@pytest.fixture(scope="session")
def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    for exe in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
        assert os.access(exe, os.X_OK), f"{exe} is missing: run scripts/setup.sh as root"
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,900",
              "--disable-dev-shm-usage", "--force-device-scale-factor=1"):
        opts.add_argument(a)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()


def run(imbbop, *args, expect=0, cwd=None):
    """Runs imbbop with args; asserts its exit status; returns (stdout, stderr)."""
    p = subprocess.run([imbbop, *args], capture_output=True, text=True, cwd=cwd, timeout=600)
    assert p.returncode == expect, f"imbbop {' '.join(args)}: exit {p.returncode}\n{p.stderr}"
    return p.stdout, p.stderr
