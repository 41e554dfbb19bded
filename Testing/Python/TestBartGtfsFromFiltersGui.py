"""Run by the paraview GUI (paraview --script=...): TestBartGtfsFromFilters.py
in the GUI's own view, its options from the environment (MINIBAY_PY_DIR, MINIBAY_PLUGIN,
MINIBAY_SCENE, MINIBAY_COMMAND, MINIBAY_DEM_DIR, MINIBAY_TEST_TEMP_DIR and
MINIBAY_FROM_FILTERS_ARGS, e.g. "--report-only"), then quits. It writes one
marker line to the terminal; the calling test fails on any error in
ParaView's output or when the marker says FAILED or is missing."""
import os
import shlex
import sys
import traceback


def _say(line):
    os.write(1, (line + "\n").encode())


class _Terminal(object):
    """The script's print()s to the terminal (the GUI keeps Python's output in its own window)."""

    def write(self, text):
        os.write(1, text.encode())

    def flush(self):
        pass


code = 1
try:
    sys.stdout = sys.stderr = _Terminal()
    env = os.environ
    env["MINIBAY_GUI_MARKER"] = "1"
    script = os.path.join(env["MINIBAY_PY_DIR"], "TestBartGtfsFromFilters.py")
    sys.argv = [script, "--plugin", env["MINIBAY_PLUGIN"], "--temp", env["MINIBAY_TEST_TEMP_DIR"],
                "--dem-dir", env.get("MINIBAY_DEM_DIR", ""), "--scene", env["MINIBAY_SCENE"],
                "--minibay", env["MINIBAY_COMMAND"], "--size", "480x270"] \
        + shlex.split(env.get("MINIBAY_FROM_FILTERS_ARGS", ""))
    import runpy
    try:
        runpy.run_path(script, run_name="__main__")
        code = 0
    except SystemExit as e:
        code = 0 if e.code in (0, None) else (e.code if isinstance(e.code, int) else 1)
    sys.stdout.flush()
    sys.stderr.flush()
    _say("MINIBAY-GUI-OK" if code == 0 else "MINIBAY-GUI-FAILED: exit code %s" % code)
except Exception:  # report anything, then quit: a GUI left open would hang the test
    _say("MINIBAY-GUI-FAILED: " + traceback.format_exc().replace("\n", " | "))
    code = 1
os._exit(0 if code == 0 else 1)
