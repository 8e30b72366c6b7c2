"""Runs the heatcover binary for Processing: --progress on stderr becomes the feedback's
progress bar, every other stderr line goes to the log verbatim, Cancel sends SIGINT (heatcover
then removes its partial outputs and exits with its interrupted code)."""
import os
import re
import shutil
import signal
import subprocess
import threading
import time

from qgis.core import QgsProcessingException, QgsSettings

SETTING = "heatcover/binary"
_PROGRESS = re.compile(r"^([0-9.]+)( - done\.)?")


def find_binary():
    """The heatcover program: the setting heatcover/binary, $HEATCOVER_BIN, or PATH."""
    for candidate in (QgsSettings().value(SETTING, "", type=str), os.environ.get("HEATCOVER_BIN", "")):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("heatcover")
    if found:
        return found
    raise QgsProcessingException(
        "heatcover program not found: set the QGIS setting heatcover/binary, HEATCOVER_BIN, or put heatcover on PATH")


_planners = {}


def planner_names():
    """The planners the heatcover program offers (`heatcover plan --algorithms`: name TAB
    summary, its default first), read once per program; ["best"] (its default) while no
    program is found, so that the dialog still opens and running says what is missing."""
    try:
        binary = find_binary()
    except QgsProcessingException:
        return ["best"]
    if binary not in _planners:
        try:
            out = subprocess.run([binary, "plan", "--algorithms"], capture_output=True, text=True,
                                 timeout=60, check=True).stdout
            names = [line.split("\t", 1)[0] for line in out.splitlines() if line.strip()]
        except (OSError, subprocess.SubprocessError):
            names = []
        _planners[binary] = names or ["best"]
    return list(_planners[binary])


_formats = {}


def export_formats():
    """The export formats the heatcover program writes (`heatcover export --formats`: one line
    per format, name, extensions, one file or per UAV, summary), read once per program, as
    (name, [extensions], label) tuples in the program's order; the GeoPackage alone while no
    program is found, so that the dialog still opens and running says what is missing."""
    try:
        binary = find_binary()
    except QgsProcessingException:
        return [("gpkg", [".gpkg"], "GeoPackage")]
    if binary not in _formats:
        try:
            out = subprocess.run([binary, "export", "--formats"], capture_output=True, text=True,
                                 timeout=60, check=True).stdout
            found = [parse_format_line(line) for line in out.splitlines() if line.strip()]
        except (OSError, subprocess.SubprocessError):
            found = []
        _formats[binary] = [f for f in found if f] or [("gpkg", [".gpkg"], "GeoPackage")]
    return list(_formats[binary])


def parse_format_line(line):
    """One line of `heatcover export --formats` ("  kml  .kml  one file  Google Earth / QGIS: ...
    (also -of libkml)") as (name, [extensions], label), the label being the summary up to its
    first colon or parenthesis; None for a line that is not one."""
    fields = re.split(r"\s{2,}", line.strip(), maxsplit=3)
    if len(fields) < 4 or not fields[1].startswith("."):
        return None
    name, extensions, summary = fields[0], fields[1].split(), fields[3]
    label = re.split(r"[:(]", summary, maxsplit=1)[0].strip() or name
    return name, extensions, label


def progress_percent(text):
    """Percent drawn by heatcover's GDAL-style progress ("0...10...20."): the last number
    plus 2.5 per dot after it; None when text holds no progress."""
    m = _PROGRESS.match(text)
    if not m or not any(ch.isdigit() for ch in m.group(1)):
        return None
    if m.group(2):
        return 100.0
    body = m.group(1)
    numbers = re.findall(r"\d+", body)
    last = int(numbers[-1])
    dots = len(body) - body.rfind(numbers[-1]) - len(numbers[-1])
    return min(100.0, last + 2.5 * dots)


class StderrReader(threading.Thread):
    """Splits heatcover's stderr into progress and log lines."""

    def __init__(self, stream):
        super().__init__(daemon=True)
        self.stream = stream
        self.lock = threading.Lock()
        self.percent = None
        self.lines = []       # complete log lines not yet shown
        self.all_lines = []   # every log line (for the error message)
        self._progress = ""   # the progress drawn so far

    def run(self):
        line = ""
        while True:
            ch = self.stream.read(1)
            if not ch:
                break
            if ch == "\n":
                self._line_done(line)
                line = ""
                continue
            line += ch
            if re.fullmatch(r"[0-9.]+", line):
                self._set_progress(self._progress_text() + line)
        if line:
            self._line_done(line)

    def _progress_text(self):
        return self._progress

    def _set_progress(self, text):
        pct = progress_percent(text)
        if pct is not None:
            with self.lock:
                self.percent = max(pct, self.percent or 0.0)

    def _line_done(self, line):
        m = _PROGRESS.match(line)
        rest = line
        if m and any(ch.isdigit() for ch in m.group(1)):
            self._progress += m.group(1)
            self._set_progress(self._progress + (m.group(2) or ""))
            rest = line[m.end():]
        elif m and set(m.group(1)) == {"."}:
            self._progress += m.group(1)
            self._set_progress(self._progress + (m.group(2) or ""))
            rest = line[m.end():]
        rest = rest.strip()
        if rest:
            with self.lock:
                self.lines.append(rest)
                self.all_lines.append(rest)

    def take(self):
        with self.lock:
            lines, self.lines = self.lines, []
            return self.percent, lines


def run_heatcover(args, feedback, binary=None, progress=True):
    """Runs `heatcover ARGS --progress`; returns stdout. Raises QgsProcessingException with
    heatcover's own error line when it fails or when the user cancels. progress=False for
    `missions`, where --progress asks for the progress table instead."""
    exe = binary or find_binary()
    cmd = [exe] + [str(a) for a in args] + (["--progress"] if progress else [])
    if feedback is not None:
        feedback.pushCommandInfo(" ".join(_quote(c) for c in cmd))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, bufsize=0)
    reader = StderrReader(proc.stderr)
    reader.start()
    out_chunks = []
    out_thread = threading.Thread(target=lambda: out_chunks.append(proc.stdout.read()), daemon=True)
    out_thread.start()
    cancelled = None  # time of the first SIGINT
    while True:
        try:
            proc.wait(timeout=0.1)
            finished = True
        except subprocess.TimeoutExpired:
            finished = False
        _report(reader, feedback)
        if finished:
            break
        if feedback is not None and feedback.isCanceled():
            if cancelled is None:
                # heatcover cleans up and exits 130; the optimiser `best` instead ends its
                # search and writes the best plan so far (exit 0).
                cancelled = time.monotonic()
                proc.send_signal(signal.SIGINT)
            elif time.monotonic() - cancelled > 5:
                proc.send_signal(signal.SIGINT)  # a second Ctrl-C aborts the optimiser too
                cancelled = time.monotonic()
    reader.join(5)
    out_thread.join(5)
    proc.stdout.close()
    proc.stderr.close()
    _report(reader, feedback)
    if cancelled is not None and proc.returncode == 0:
        if feedback is not None:
            feedback.pushInfo("Cancelled: heatcover ended the search early and wrote the best plan found so far")
        return "".join(out_chunks)
    if cancelled is not None:
        raise QgsProcessingException("heatcover was cancelled (SIGINT); nothing was written")
    if proc.returncode != 0:
        errors = [l for l in reader.all_lines if l.startswith("ERROR")] or reader.all_lines[-1:]
        raise QgsProcessingException(
            "heatcover failed (exit code %d): %s" % (proc.returncode, "\n".join(errors) or "no message"))
    return "".join(out_chunks)


def _report(reader, feedback):
    pct, lines = reader.take()
    if feedback is None:
        return
    if pct is not None:
        feedback.setProgress(pct)
    for l in lines:
        if l.startswith("ERROR"):
            feedback.reportError(l)
        else:
            feedback.pushConsoleInfo(l)


def _quote(s):
    return s if re.fullmatch(r"[\w@%+=:,./-]+", s) else "'" + s.replace("'", "'\\''") + "'"
