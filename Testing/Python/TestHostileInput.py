#!/usr/bin/env python3
"""Hostile input through the `minibay` command: one case per run.

    TestHostileInput.py --minibay BIN --input DIR --temp DIR --dem-dir DIR CASE

Each case builds its own hostile input (a FIFO, a device, a sparse file of
gigabytes, a format string, an output that is an input, a degenerate camera,
an absurd time ...), runs `minibay` on it under a time limit, and checks how
it ends: a clean exit code (1, or 2 for usage errors), one error line that
names the file or field and matches the case's pattern, no crash, no hang,
peak memory under a limit, and no file lost or left half-written. `--list`
prints the cases (ctest registers one test each).

A FIFO case never blocks the test itself: the FIFO's other end is held open
by this process (O_RDWR, non-blocking), so a reader that regressed would read
nothing and wait, and the time limit ends it with a failure, not a hang.
"""
import argparse
import hashlib
import json
import os
import resource
import shutil
import signal
import stat
import subprocess
import sys

TIME_LIMIT = 120  # seconds: every case ends in a few seconds when the rule holds
PEAK_LIMIT = 1.5 * 2**30  # bytes of peak resident memory of the child
SPARSE = 3 * 2**30  # a 3 GiB sparse file (no disk used)

SMALL_CAMERA = {
    "eye": {"lon": -122.43, "lat": 37.70, "alt": 6000},
    "lookAt": {"lon": -122.44, "lat": 37.79, "alt": 0},
    "fov": 45,
}


class Case:
    def __init__(self, args, workdir):
        self.args = args
        self.dir = workdir
        self.fds = []

    def path(self, name):
        """A path in the case's folder ("dems/x.dem": the subfolder is made)."""
        p = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        return p

    def scene(self, name, doc):
        p = self.path(name)
        with open(p, "w") as f:
            json.dump(doc, f)
        return p

    def fifo(self, name):
        p = self.path(name)
        os.mkfifo(p)
        # Hold the other end: a regressed reader reads nothing and waits for
        # the time limit instead of blocking forever on open.
        self.fds.append(os.open(p, os.O_RDWR | os.O_NONBLOCK))
        return p

    def sparse(self, name, size=SPARSE):
        p = self.path(name)
        with open(p, "wb") as f:
            f.truncate(size)
        return p

    def zero(self, name):
        p = self.path(name)
        os.symlink("/dev/zero", p)
        return p

    def render(self, scene, *extra, out="out.png", size="96x64"):
        return [self.args.minibay, "render", scene, "-o", self.path(out), "--size", size, "-q",
                "--dem-dir", self.args.dem_dir] + list(extra)


def run(cmd, env=None, stdin=subprocess.DEVNULL):
    """Run cmd under the time limit; (exit code or -signal, stderr, peak bytes)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    try:
        p = subprocess.run(cmd, stdin=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=TIME_LIMIT, env=env)
    except subprocess.TimeoutExpired as e:
        return "timeout", (e.stderr or b"").decode("utf-8", "replace"), 0
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
    if peak <= before * 1024:
        peak = 0  # an earlier child held the maximum; this one was smaller
    try:
        err = p.stderr.decode("utf-8")
    except UnicodeDecodeError:
        # Raw file bytes echoed into a message: marked so expect_error sees them.
        err = p.stderr.decode("utf-8", "replace") + "\x00(stderr is not UTF-8 text)"
    return p.returncode, err, peak


def expect_error(c, cmd, pattern, code=(1,), env=None):
    """A clean failure: exit code in `code`, one 'minibay: error:' line matching pattern."""
    import re
    rc, err, peak = run(cmd, env)
    print("command:", " ".join(cmd))
    print("exit:", rc, "peak MiB:", round(peak / 2**20, 1))
    print("stderr:", err[:2000])
    problems = []
    if rc == "timeout":
        problems.append("timed out after %d s (a hang)" % TIME_LIMIT)
    elif rc not in code:
        problems.append("exit code %r, expected %r (negative: killed by a signal)" % (rc, code))
    lines = [l for l in err.splitlines() if l.strip()]
    if len(lines) != 1:
        problems.append("expected exactly one line on stderr, got %d" % len(lines))
    if not re.search(pattern, err):
        problems.append("stderr does not match %r" % pattern)
    if any(len(l) > 1000 for l in lines):
        problems.append("a line of %d characters" % max(len(l) for l in lines))
    if any(ch < " " and ch not in "\n\t" for ch in err) or "\ufffd" in err:
        problems.append("control characters or raw bytes in the message")
    if peak > PEAK_LIMIT:
        problems.append("peak memory %.0f MiB over %.0f MiB" % (peak / 2**20, PEAK_LIMIT / 2**20))
    return problems


def expect_success(cmd, files=()):
    rc, err, peak = run(cmd)
    print("command:", " ".join(cmd))
    print("exit:", rc, "stderr:", err[:2000])
    problems = []
    if rc != 0:
        problems.append("exit code %r, expected 0" % (rc,))
    for f in files:
        if not os.path.isfile(f):
            problems.append("expected the file %s" % f)
    return problems


def digest(p):
    with open(p, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


# ---------------------------------------------------------------- the cases
CASES = {}


def case(name):
    def register(fn):
        CASES[name] = fn
        return fn
    return register


def small(c, **extra):
    doc = {"terrain": {"dems": ["sf_north.dem"], "triangles": 2000}, "camera": SMALL_CAMERA}
    doc.update(extra)
    return doc


def with_dem(c, make):
    """The small scene, its DEM folder holding make()'s sf_north.dem."""
    make("dems/sf_north.dem")
    cmd = c.render(c.scene("s.json", small(c)))
    cmd[cmd.index("--dem-dir") + 1] = c.path("dems")
    return cmd


def with_model(c, make, name="m.glb"):
    """The small scene with one model, its file made by make()."""
    make(name)
    doc = small(c, models=[{"id": "m", "file": name, "lon": -122.42, "lat": 37.75}])
    return c.render(c.scene("s.json", doc))


def with_feed(c, make):
    """The small scene with a transit feed folder whose stops.txt make() makes."""
    make("feed/stops.txt")
    doc = small(c, transit={"feed": c.path("feed"), "serviceDate": "2018-06-04"})
    return c.render(c.scene("s.json", doc))


def with_events(c, make):
    """`minibay view` of the small scene playing the event file make() makes."""
    return [c.args.minibay, "view", c.scene("s.json", small(c)), "--size", "64x64",
            "--events", make("events.log")]


# Format strings: only the frame placeholder is interpreted.
@case("FormatStringFrames")
def _(c):
    cmd = c.render(c.scene("s.json", small(c)), "--frames", "2", out="f%s%s%s.png")
    return expect_success(cmd, [c.path("f%s%s%s_0000.png"), c.path("f%s%s%s_0001.png")])


@case("FormatStringPercentN")
def _(c):
    cmd = c.render(c.scene("s.json", small(c)), "--frames", "1", out="g%n.png")
    return expect_success(cmd, [c.path("g%n_0000.png")])


@case("FormatStringPlaceholder")
def _(c):
    cmd = c.render(c.scene("s.json", small(c)), "--frames", "2", out="h%05d%x.png")
    return expect_success(cmd, [c.path("h00000%x.png"), c.path("h00001%x.png")])


# FIFOs: refused before they are opened.
@case("FifoScene")
def _(c):
    return expect_error(c, c.render(c.fifo("scene.json")), r"scene\.json: cannot open scene file \(is a FIFO")


@case("FifoDem")
def _(c):
    return expect_error(c, with_dem(c, c.fifo), r"sf_north\.dem: cannot open DEM file \(is a FIFO")


@case("FifoModel")
def _(c):
    return expect_error(c, with_model(c, c.fifo), r"models\[0\]\.file: .*m\.glb.*FIFO")


@case("FifoGltfBuffer")
def _(c):
    c.fifo("b.bin")
    gltf = {"asset": {"version": "2.0"}, "buffers": [{"uri": "b.bin", "byteLength": 36}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    with open(c.path("m.gltf"), "w") as f:
        json.dump(gltf, f)
    doc = small(c, models=[{"id": "m", "file": "m.gltf", "lon": -122.42, "lat": 37.75}])
    return expect_error(c, c.render(c.scene("s.json", doc)), r"b\.bin.*FIFO")


@case("FifoBuildingsFile")
def _(c):
    c.fifo("b.geojson")
    doc = small(c, buildings={"dir": c.dir, "file": "b.geojson"})
    return expect_error(c, c.render(c.scene("s.json", doc)), r"b\.geojson.*FIFO")


@case("FifoFeedFile")
def _(c):
    return expect_error(c, with_feed(c, c.fifo), r"stops\.txt.*FIFO")


@case("FifoEvents")
def _(c):
    return expect_error(c, with_events(c, c.fifo), r"events\.log: --events: cannot open event file \(is a FIFO")


# Devices and files of gigabytes: refused from their size or kind, never read.
@case("DevZeroScene")
def _(c):
    return expect_error(c, c.render(c.zero("scene.json")), r"scene\.json: cannot open scene file \(is a device")


@case("SparseScene")
def _(c):
    return expect_error(c, c.render(c.sparse("scene.json")), r"scene\.json: cannot open scene file \(is 3\.0 GiB")


@case("SparseDem")
def _(c):
    return expect_error(c, with_dem(c, c.sparse), r"sf_north\.dem: cannot open DEM file \(is 3\.0 GiB")


@case("SparseModel")
def _(c):
    return expect_error(c, with_model(c, c.sparse), r"models\[0\]\.file: .*m\.glb")


@case("DevZeroModel")
def _(c):
    return expect_error(c, with_model(c, c.zero), r"models\[0\]\.file: .*m\.glb")


@case("SparseFeedFile")
def _(c):
    return expect_error(c, with_feed(c, c.sparse), r"stops\.txt")


@case("DevZeroEvents")
def _(c):
    return expect_error(c, with_events(c, c.zero), r"events\.log: --events: cannot open event file \(is a device")


# Sizes the machine does not survive.
@case("HugeImageSize")
def _(c):
    return expect_error(c, c.render(c.scene("s.json", small(c)), size="16384x16384"),
                        r"--size: image size 16384x16384 needs about 16\.0 GiB", code=(1, 2))


# Outputs: never an input, a FIFO; an existing file survives.
@case("OutputIsScene")
def _(c):
    scene = c.scene("self.json", small(c))
    before = digest(scene)
    cmd = c.render(scene)
    cmd[cmd.index("-o") + 1] = scene
    problems = expect_error(c, cmd, r"self\.json: output image: is one of the scene's input files")
    if digest(scene) != before:
        problems.append("the scene file was changed")
    return problems


@case("OutputIsDem")
def _(c):
    dems = c.path("dems")
    os.mkdir(dems)
    shutil.copy(os.path.join(c.args.dem_dir, "sf_north.dem"), dems)
    target = os.path.join(dems, "sf_north.dem")
    before = digest(target)
    cmd = c.render(c.scene("s.json", small(c)))
    cmd[cmd.index("--dem-dir") + 1] = dems
    cmd[cmd.index("-o") + 1] = target
    problems = expect_error(c, cmd, r"sf_north\.dem: output image: is one of the scene's input files")
    if digest(target) != before:
        problems.append("the DEM was changed")
    return problems


@case("OutputIsFifo")
def _(c):
    fifo = c.fifo("out.png")
    cmd = c.render(c.scene("s.json", small(c)))
    problems = expect_error(c, cmd, r"out\.png: output image: is a FIFO")
    if not stat.S_ISFIFO(os.lstat(fifo).st_mode):
        problems.append("the FIFO was replaced")
    return problems


# A wrong picture with exit 0 is a failure: degenerate cameras, absurd times.
@case("CameraEyeIsLookAt")
def _(c):
    cam = dict(SMALL_CAMERA, lookAt=SMALL_CAMERA["eye"])
    return expect_error(c, c.render(c.scene("s.json", small(c, camera=cam))),
                        r"s\.json: camera\.lookAt: the same point as camera\.eye")


@case("CameraStraightDown")
def _(c):
    cam = {"eye": {"lon": -122.44, "lat": 37.80, "alt": 5000},
           "lookAt": {"lon": -122.44, "lat": 37.80, "alt": 0}, "fov": 45}
    out = c.path("down.png")
    problems = expect_success(c.render(c.scene("s.json", small(c, camera=cam)), out="down.png"), [out])
    if not problems:
        import matplotlib.image
        img = matplotlib.image.imread(out)[:, :, :3]
        # The terrain fills the view (5 km above the north quad's shore). The
        # background is a vertical gradient, constant along each row: the
        # picture must vary along its rows (mean spread of a row's pixels
        # at least 0.02), which only drawn geometry makes it do.
        spread = float(img.std(axis=1).max(axis=1).mean())
        print("mean spread along rows:", spread)
        if spread < 0.02:
            problems.append("the straight-down view shows only the background: row spread %.4f" % spread)
    return problems


@case("TimeStartHuge")
def _(c):
    return expect_error(c, c.render(c.scene("s.json", small(c, time={"start": 1e308}))),
                        r"s\.json: time\.start: 1e\+308 is outside")


@case("TimeOptionHuge")
def _(c):
    return expect_error(c, c.render(c.scene("s.json", small(c)), "--time", "-1e308"),
                        r"--time: -1e\+308 is outside")


@case("FileNameWithNul")
def _(c):
    doc = small(c, models=[{"id": "m", "file": "m.glb\u0000.gltf", "lon": -122.42, "lat": 37.75}])
    return expect_error(c, c.render(c.scene("s.json", doc)), r"models\[0\]\.file: holds a NUL character")


# Messages: one line, bounded, printable.
@case("HugeUnknownKey")
def _(c):
    doc = small(c)
    doc["k" * (10 * 2**20)] = 1
    return expect_error(c, c.render(c.scene("s.json", doc)), r"s\.json: k+\.\.\. \(10485760 bytes\): unknown key")


@case("RawBytesInSyntaxError")
def _(c):
    p = c.path("s.json")
    with open(p, "wb") as f:
        f.write(b'{"terrain": \x01\x02\xff\xfe garbage}')
    problems = expect_error(c, c.render(p), r"s\.json:1:[0-9]+: JSON syntax error")
    rc, err, _ = run(c.render(p))
    if '"terrain"' in err or "last read" in err:
        problems.append("the file's own bytes are echoed in the message")
    return problems


def main():
    global TIME_LIMIT
    ap = argparse.ArgumentParser()
    ap.add_argument("--minibay")
    ap.add_argument("--temp", default="/tmp")
    ap.add_argument("--dem-dir", default="")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--time-limit", type=float, default=TIME_LIMIT,
                    help="seconds before a run counts as a hang (default %(default)s)")
    ap.add_argument("case", nargs="?")
    args = ap.parse_args()
    TIME_LIMIT = args.time_limit
    if args.list:
        print("\n".join(sorted(CASES)))
        return 0
    if args.case not in CASES:
        print("unknown case %r" % args.case)
        return 2
    needs_dems = not os.path.isfile(os.path.join(args.dem_dir, "sf_north.dem"))
    if needs_dems and args.case in ("FormatStringFrames", "FormatStringPercentN",
                                    "FormatStringPlaceholder", "CameraStraightDown", "OutputIsDem",
                                    "FifoModel", "FifoGltfBuffer", "SparseModel", "DevZeroModel",
                                    "FileNameWithNul"):
        print("skipped: the DEMs are not in", args.dem_dir)
        return 125
    workdir = os.path.join(args.temp, "hostile", args.case)
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    c = Case(args, workdir)
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    problems = CASES[args.case](c)
    for fd in c.fds:
        os.close(fd)
    for p in problems:
        print("FAIL:", p)
    if not problems:
        # The sparse files take no disk, but leave nothing behind anyway.
        shutil.rmtree(workdir, ignore_errors=True)
        print("ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
