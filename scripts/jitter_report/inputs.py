"""Readers of a scripts/jitter output folder: JSON summaries, the processes' histogram CSVs,
cyclictest's JSON and histogram file, the renderer's log, the slice folders. Every problem is an
InputError (one line, exit code 2)."""

import json
import os
import re

from .histogram import LAST_BIN


class InputError(Exception):
    """A missing or malformed input file; reported as one line, exit code 2."""


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise InputError(f"{path} is not JSON: {e}") from e


def read_hist_csv(path):
    """The processes' histogram CSV (name,bin_us,count) -> {name: hist}."""
    out = {}
    try:
        with open(path) as f:
            header = f.readline().strip()
            if header != "name,bin_us,count":
                raise InputError(f"{path}: header is {header!r}, expected 'name,bin_us,count'")
            for i, line in enumerate(f, start=2):
                line = line.strip()
                if not line:
                    continue
                parts = line.split(",")
                try:
                    name, b, c = parts[0], int(parts[1]), int(parts[2])
                except (IndexError, ValueError) as e:
                    raise InputError(f"{path}:{i}: bad row {line!r}") from e
                if b < 0 or c < 0 or b > LAST_BIN:
                    raise InputError(f"{path}:{i}: bin or count out of range: {line!r}")
                h = out.setdefault(name, {})
                h[b] = h.get(b, 0) + c
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    return out


def read_cyclictest(case_dir):
    """cyclictest's JSON and its --histfile -> list of threads {cpu, cycles, max_us, hist,
    overflows, histfile_matches}. Samples beyond the histogram (overflows) go to the last bin."""
    js = read_json(os.path.join(case_dir, "cyclictest.json"))
    try:
        threads_js = js["thread"]
        n = int(js["num_threads"])
    except (KeyError, TypeError, ValueError) as e:
        raise InputError(f"{case_dir}/cyclictest.json has no thread data") from e
    # The text histogram: rows "bin count0 count1", then "# Histogram Overflows: a b".
    path = os.path.join(case_dir, "cyclictest.hist")
    text_hists = [dict() for _ in range(n)]
    overflows = [0] * n
    try:
        with open(path) as f:
            for line in f:
                if line.startswith("# Histogram Overflows:"):
                    overflows = [int(x) for x in line.split(":", 1)[1].split()]
                elif line and line[0].isdigit():
                    parts = line.split()
                    b = int(parts[0])
                    for j in range(n):
                        c = int(parts[1 + j])
                        if c:
                            text_hists[j][b] = c
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    except (ValueError, IndexError) as e:
        raise InputError(f"{path}: malformed histogram row") from e
    threads = []
    for j in range(n):
        t = threads_js.get(str(j))
        if t is None:
            raise InputError(f"{case_dir}/cyclictest.json: no thread {j}")
        hist = {int(b): int(c) for b, c in t.get("histogram", {}).items() if int(c)}
        cycles = int(t["cycles"])
        ovf = overflows[j] if j < len(overflows) else 0
        threads.append({
            "cpu": int(t.get("cpu", j)),
            "cycles": cycles,
            "max_us": float(t["max"]),
            "hist_in_range": hist,
            "overflows": ovf,
            "histfile_matches_json": hist == text_hists[j],
        })
        full = dict(hist)
        if ovf:
            full[LAST_BIN] = full.get(LAST_BIN, 0) + ovf
        threads[-1]["hist"] = full
    return js, threads


def read_render_log(path):
    """Frames written and dropped, from the renderer's final line."""
    if not os.path.exists(path):
        return None
    last = None
    with open(path, errors="replace") as f:
        for line in f:
            m = re.search(r"frames written (\d+), dropped (\d+), slots (\d+)", line)
            if m:
                last = {"frames_written": int(m[1]), "frames_dropped": int(m[2]),
                        "frame_slots": int(m[3])}
    return last


def slice_dirs(root):
    dirs = []
    for name in os.listdir(root):
        m = re.fullmatch(r"slice(\d+)", name)
        if m and os.path.isdir(os.path.join(root, name)):
            dirs.append((int(m[1]), os.path.join(root, name)))
    return [d for _, d in sorted(dirs)]
