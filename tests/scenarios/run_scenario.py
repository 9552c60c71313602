#!/usr/bin/python3
"""run_scenario.py — runs one CLI scenario of tests/scenarios/ and checks what it promises.

    run_scenario.py NAME --binary PATH [--keep]

A scenario is a folder tests/scenarios/NAME/ with a scenario.json and the small input files it
needs. The runner makes a fresh temporary folder, runs the binary there (it is the working
directory, so a default runs/ folder would appear there) and checks the exit code, stdout,
stderr and the files left behind. It exits 0 when every check holds, 1 with a list of what
differs otherwise (the temporary folder is then kept and named), 2 on a bad scenario.

scenario.json (every field optional unless said):

  "description": what the scenario shows
  "setup":   actions run once before the first step, in order:
             {"write": PATH, "text": STR}              a text file (parents made)
             {"write": PATH, "lines": [STR, ...]}      the same, one line per item, '\n' ends
                   with "repeat": N                    the text N times (very long lines)
                   with "for": [A, B]                  one file for each i in A..B-1: {i} and
                                                       {next} (i + 1) in PATH and text
             {"bytes": PATH, "hex": HEX}               a file of raw bytes (NUL, a BMP header)
             {"cut": [FROM, TO], "size": N}            the first N bytes of FROM (a truncated
                                                       PNG); "flip": OFFSET also inverts a byte
             {"fifo": PATH}                            a named pipe
             {"png": PATH, "width": W, "height": H, "mode": M}
                                                       a white PNG with a 1 px black border;
                                                       M is rgb (default), gray or rgba
             {"mkdir": PATH}
             {"copy": [FROM, TO]}                      a file or a folder
  "steps":   a list of runs; a scenario with one run may put the step's fields at top level
  "compare": checks across steps, after the last one:
             {"same_file": [P1, P2]}                   byte-identical files
             {"same_json": [FIELD, P1, P2]}            the same value of a run.json field
             {"differ_json": [FIELD, P1, P2]}          different values of that field
             {"same_tree": [D1, D2]}                   same file names and bytes below two dirs
             {"one_run": DIR}                          config.properties and run.json of DIR
                                                       name the same seed (one run wrote both)

A step:
  "args":      the command-line arguments (after the binary); required
  "env":       {NAME: VALUE}: extra environment variables for the binary
  "exit_code": expected exit code (default 0)
  "stdout_contains" / "stderr_contains": substrings that must appear
  "stdout_not_contains" / "stderr_not_contains": substrings that must not appear
  "stdout_regex" / "stderr_regex": Python regexes (re.search, MULTILINE) that must match
  "stdout_empty": bool (default: true when exit_code is 2)
  "stderr_lines": exact number of lines on stderr (default: 1 when exit_code is 2)
  "writes_nothing": the working folder and the scenario folder are left exactly as they were,
             names, bytes and modification times (default: true when exit_code is 2)
  "exists" / "not_exists": paths
  "listing":   {DIR: [NAMES]}: the sorted names directly inside DIR, exactly
  "files":     {PATH: {"contains": [...], "not_contains": [...], "regex": [...],
                       "lines": N, "json": {FIELD: VALUE}, "json_keys": [FIELD, ...],
                       "png_size": [W, H]}}
  "signal":    {"name": "SIGINT", "when_file": PATH, "when_contains": STR, "delay": S}: once
               the file holds the text (the run has started), wait S s (default 1), send it;
               without "when_file", S s after the start
  "timeout":   seconds before the binary is killed and the step fails (default 60)
  "stdout_to": "full" (stdout is /dev/full) or "closed_pipe" (a pipe whose reader is gone)
  "together":  [ARGS, ...]: more runs started at the same moment as this one; every run's exit
               code must be in "exit_codes" (sorted, e.g. [0, 2]); a run with exit code 2 has
               one stderr line; other checks see only the first run's output
  "capture":   {NAME: {"json": PATH, "field": FIELD}}, {NAME: {"file": PATH, "regex": RE}} or
               {NAME: {"stdout": RE}} (group 1, or the whole match): later strings may use {NAME}

Always checked: stderr holds no '\r' (no progress line when stderr is a pipe), and the binary
ends within "timeout" seconds.

Placeholders in every string: {src} the repository root, {dir} the scenario folder, {tmp} the
temporary working folder, {out} = {tmp}/out (not created), {binary}, {bindir} the binary's
folder (plugins/ is below it), and captured names. Other
braces (regex counts like \\d{3}) stay as they are.
"""
import argparse
import hashlib
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))


class ScenarioError(Exception):
    """the scenario itself is malformed"""


def substitute(value, names):
    if isinstance(value, str):
        return re.sub(r"\{(\w+)\}", lambda m: names.get(m.group(1), m.group(0)), value)
    if isinstance(value, list):
        return [substitute(v, names) for v in value]
    if isinstance(value, dict):
        return {substitute(k, names): substitute(v, names) for k, v in value.items()}
    return value


PNG_MODES = {"rgb": (2, b"\x00\x00\x00", b"\xff\xff\xff"),
             "gray": (0, b"\x00", b"\xff"),
             "rgba": (6, b"\x00\x00\x00\xff", b"\xff\xff\xff\xff")}


def png_bytes(width, height, mode="rgb"):
    """a PNG (8-bit rgb, gray or rgba), white with a 1 px black border, from zlib and struct"""
    color_type, black, white = PNG_MODES[mode]
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter: none
        for x in range(width):
            edge = x in (0, width - 1) or y in (0, height - 1)
            rows += black if edge else white

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b""))


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return list(struct.unpack(">II", head[16:24]))


def expand_for(action):
    """a write action with "for": [A, B] as one action per i"""
    if "for" not in action:
        return [action]
    first, last = action["for"]
    out = []
    for i in range(first, last):
        one = {k: v for k, v in action.items() if k != "for"}
        for k in ("write", "text"):
            if k in one:
                one[k] = one[k].replace("{i}", str(i)).replace("{next}", str(i + 1))
        out.append(one)
    return out


def run_setup(actions, names):
    for action in [a for raw in actions for a in expand_for(raw)]:
        action = substitute(action, names)
        if "bytes" in action:
            os.makedirs(os.path.dirname(action["bytes"]), exist_ok=True)
            with open(action["bytes"], "wb") as f:
                f.write(bytes.fromhex(action["hex"]))
        elif "cut" in action:
            source, target = action["cut"]
            with open(source, "rb") as f:
                data = bytearray(f.read()[:int(action["size"])])
            if "flip" in action:
                data[int(action["flip"])] ^= 0xFF
            with open(target, "wb") as f:
                f.write(bytes(data))
        elif "fifo" in action:
            os.mkfifo(action["fifo"])
        elif "write" in action:
            path = action["write"]
            text = action["text"] if "text" in action else "".join(l + "\n" for l in action["lines"])
            text *= int(action.get("repeat", 1))
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8", newline="") as f:
                f.write(text)
        elif "png" in action:
            path = action["png"]
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(png_bytes(int(action["width"]), int(action["height"]),
                                  action.get("mode", "rgb")))
        elif "mkdir" in action:
            os.makedirs(action["mkdir"], exist_ok=True)
        elif "copy" in action:
            source, target = action["copy"]
            if os.path.isdir(source):
                shutil.copytree(source, target)
            else:
                os.makedirs(os.path.dirname(target), exist_ok=True)
                shutil.copy2(source, target)
        else:
            raise ScenarioError("unknown setup action: " + json.dumps(action))


def tree_state(root):
    """every path below ROOT with its kind, size, mtime and content hash"""
    state = {}
    if not os.path.exists(root):
        return state
    for folder, dirs, files in os.walk(root):
        dirs.sort()
        for d in dirs:
            p = os.path.join(folder, d)
            state[os.path.relpath(p, root) + "/"] = ("dir",)
        for name in sorted(files):
            p = os.path.join(folder, name)
            st = os.lstat(p)
            if not os.path.isfile(p) or os.path.islink(p):
                state[os.path.relpath(p, root)] = ("other", st.st_mode, st.st_mtime_ns)
                continue
            with open(p, "rb") as f:
                digest = hashlib.sha256(f.read()).hexdigest()
            state[os.path.relpath(p, root)] = ("file", st.st_size, st.st_mtime_ns, digest)
    return state


def tree_diff(before, after):
    lines = []
    for p in sorted(set(before) | set(after)):
        if p not in before:
            lines.append("    created: " + p)
        elif p not in after:
            lines.append("    removed: " + p)
        elif before[p] != after[p]:
            lines.append("    changed: " + p)
    return lines


def show(text, limit=2000):
    text = text if len(text) <= limit else text[:limit] + "... (%d more chars)" % (len(text) - limit)
    return "\n".join("      | " + l for l in text.splitlines()) or "      | (empty)"


def json_field(path, field):
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    for part in field.split("."):
        data = data[part]
    return data


def check_text(label, text, step, key, problems):
    for s in step.get(key + "_contains", []):
        if s not in text:
            problems.append("%s does not contain %r" % (label, s))
    for s in step.get(key + "_not_contains", []):
        if s in text:
            problems.append("%s contains %r, which it must not" % (label, s))
    for r in step.get(key + "_regex", []):
        if not re.search(r, text, re.MULTILINE):
            problems.append("%s does not match the regex %r" % (label, r))


def check_file(path, spec, problems):
    if not os.path.isfile(path):
        problems.append("missing file: " + path)
        return
    if "png_size" in spec:
        size = png_size(path)
        if size != list(spec["png_size"]):
            problems.append("%s: PNG size %s, expected %s" % (path, size, spec["png_size"]))
    if "png_size" in spec and len(spec) == 1:
        return
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    for s in spec.get("contains", []):
        if s not in text:
            problems.append("%s does not contain %r" % (path, s))
    for s in spec.get("not_contains", []):
        if s in text:
            problems.append("%s contains %r, which it must not" % (path, s))
    for r in spec.get("regex", []):
        if not re.search(r, text, re.MULTILINE):
            problems.append("%s does not match the regex %r" % (path, r))
    if "lines" in spec and len(text.splitlines()) != spec["lines"]:
        problems.append("%s has %d lines, expected %d" % (path, len(text.splitlines()), spec["lines"]))
    if "json" in spec or "json_keys" in spec:
        try:
            data = json.loads(text)
        except ValueError as e:
            problems.append("%s is not JSON: %s" % (path, e))
            return
        for field, expected in spec.get("json", {}).items():
            actual = data
            for part in field.split("."):
                actual = actual.get(part) if isinstance(actual, dict) else None
            if actual != expected:
                problems.append("%s: %s is %r, expected %r" % (path, field, actual, expected))
        for field in spec.get("json_keys", []):
            if field not in data:
                problems.append("%s: no field %r" % (path, field))


def send_signal(proc, spec, timeout):
    """waits until spec["when_file"] holds spec["when_contains"], then spec["delay"] s, then
    sends spec["name"]; a process that ended before is left to the exit-code check"""
    deadline = time.monotonic() + timeout
    while proc.poll() is None and "when_file" in spec:
        try:
            with open(spec["when_file"], encoding="utf-8", errors="replace") as f:
                if spec.get("when_contains", "") in f.read():
                    break
        except OSError:
            pass
        if time.monotonic() > deadline:
            raise subprocess.TimeoutExpired(proc.args, timeout)
        time.sleep(0.05)
    time.sleep(spec.get("delay", 1.0))
    if proc.poll() is None:
        proc.send_signal(getattr(signal, spec["name"]))


def run_step(index, raw_step, binary, names, tmp, scenario_dir, problems):
    step = substitute(raw_step, names)
    if "args" not in step:
        raise ScenarioError("step %d has no args" % index)
    code = step.get("exit_code", 0)
    bad_input = code == 2
    watch = step.get("writes_nothing", bad_input)
    before = (tree_state(tmp), tree_state(scenario_dir)) if watch else None
    label = "step %d" % index
    command = [binary] + step["args"]
    env = dict(os.environ)
    env.setdefault("SDL_VIDEODRIVER", "dummy")
    env.update(step.get("env", {}))
    timeout = step.get("timeout", 60)
    stdout_to = step.get("stdout_to")
    with tempfile.TemporaryFile() as out_file, tempfile.TemporaryFile() as err_file:
        sink = out_file
        if stdout_to == "full":
            sink = open("/dev/full", "wb")
        elif stdout_to == "closed_pipe":
            reader, writer = os.pipe()
            os.close(reader)
            sink = writer
        others = []
        for args in step.get("together", []):
            other_err = tempfile.TemporaryFile()
            others.append((subprocess.Popen([binary] + args, cwd=tmp, env=env,
                                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                            stderr=other_err), other_err))
        proc = subprocess.Popen(command, cwd=tmp, env=env, stdin=subprocess.DEVNULL,
                                stdout=sink, stderr=err_file)
        if stdout_to == "full":
            sink.close()
        elif stdout_to == "closed_pipe":
            os.close(sink)
        try:
            if "signal" in step:
                send_signal(proc, step["signal"], timeout)
            proc.wait(timeout=timeout)
            for other, _ in others:
                other.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            for p in [proc] + [o for o, _ in others]:
                p.kill()
                p.wait()
            problems.append("%s: %s did not end within %s s" % (label, " ".join(command), timeout))
            return
        out_file.seek(0)
        err_file.seek(0)
        out = out_file.read().decode("utf-8", errors="replace")
        err = err_file.read().decode("utf-8", errors="replace")
        other_results = []
        for other, other_err in others:
            other_err.seek(0)
            other_results.append((other.returncode, other_err.read().decode("utf-8", "replace")))
            other_err.close()
    mine = []
    if others:
        codes = sorted([proc.returncode] + [c for c, _ in other_results])
        if codes != sorted(step.get("exit_codes", [code] * len(codes))):
            mine.append("exit codes %s, expected %s" % (codes, sorted(step["exit_codes"])))
        for c, text in [(proc.returncode, err)] + other_results:
            if c == 2 and (len(text.splitlines()) != 1 or not text.endswith("\n")):
                mine.append("a run with exit code 2 wrote %d stderr lines: %r"
                            % (len(text.splitlines()), text))
    elif proc.returncode != code:
        mine.append("exit code %d, expected %d" % (proc.returncode, code))
    check_text("stdout", out, step, "stdout", mine)
    check_text("stderr", err, step, "stderr", mine)
    if step.get("stdout_empty", bad_input) and out:
        mine.append("stdout is not empty")
    lines = step.get("stderr_lines", 1 if bad_input else None) if not others else None
    if lines is not None and (len(err.splitlines()) != lines or (lines and not err.endswith("\n"))):
        mine.append("stderr has %d line(s), expected %d ending in a newline"
                    % (len(err.splitlines()), lines))
    if "\r" in err:
        mine.append("stderr holds a '\\r' (a progress line although stderr is a pipe)")
    if watch:
        after = (tree_state(tmp), tree_state(scenario_dir))
        for where, b, a in (("working folder", before[0], after[0]),
                            ("scenario folder", before[1], after[1])):
            diff = tree_diff(b, a)
            if diff:
                mine.append("the %s changed, expected nothing written:\n%s" % (where, "\n".join(diff)))
    for p in step.get("exists", []):
        if not os.path.exists(p):
            mine.append("missing: " + p)
    for p in step.get("not_exists", []):
        if os.path.exists(p):
            mine.append("exists, but must not: " + p)
    for d, expected in step.get("listing", {}).items():
        actual = sorted(os.listdir(d)) if os.path.isdir(d) else None
        if actual != sorted(expected):
            mine.append("%s holds %s, expected %s" % (d, actual, sorted(expected)))
    for p, spec in step.get("files", {}).items():
        check_file(p, spec, mine)
    for name, spec in raw_step.get("capture", {}).items():
        spec = substitute(spec, names)
        try:
            if "json" in spec:
                names[name] = str(json_field(spec["json"], spec["field"]))
            elif "stdout" in spec:
                m = re.search(spec["stdout"], out, re.MULTILINE)
                if not m:
                    raise KeyError(spec["stdout"])
                names[name] = m.group(1) if m.groups() else m.group(0)
            else:
                with open(spec["file"], encoding="utf-8") as f:
                    m = re.search(spec["regex"], f.read(), re.MULTILINE)
                if not m:
                    raise KeyError(spec["regex"])
                names[name] = m.group(1) if m.groups() else m.group(0)
        except (OSError, KeyError, ValueError) as e:
            mine.append("cannot capture %s: %r" % (name, e))
    if mine:
        problems.append("%s: %s\n    exit code: %d\n    stdout:\n%s\n    stderr:\n%s\n    problems:\n%s"
                        % (label, " ".join(command), proc.returncode, show(out), show(err),
                           "\n".join("    - " + m for m in mine)))


def run_compare(checks, names, problems):
    for check in checks:
        check = substitute(check, names)
        try:
            if "same_file" in check:
                a, b = check["same_file"]
                with open(a, "rb") as fa, open(b, "rb") as fb:
                    if fa.read() != fb.read():
                        problems.append("compare: %s and %s differ" % (a, b))
            elif "same_json" in check:
                field, a, b = check["same_json"]
                va, vb = json_field(a, field), json_field(b, field)
                if va != vb:
                    problems.append("compare: %s is %r in %s but %r in %s" % (field, va, a, vb, b))
            elif "differ_json" in check:
                field, a, b = check["differ_json"]
                va, vb = json_field(a, field), json_field(b, field)
                if va == vb:
                    problems.append("compare: %s is %r in both %s and %s" % (field, va, a, b))
            elif "one_run" in check:
                folder = check["one_run"]
                seed = json_field(os.path.join(folder, "run.json"), "seed")
                with open(os.path.join(folder, "config.properties"), encoding="utf-8") as f:
                    m = re.search(r"^gRandomSeed = (\S+)$", f.read(), re.MULTILINE)
                if not m or m.group(1) != str(seed):
                    problems.append("compare: %s holds config.properties of seed %s beside run.json"
                                    " of seed %s" % (folder, m and m.group(1), seed))
            elif "same_tree" in check:
                a, b = check["same_tree"]
                ta = {p: v[-1] for p, v in tree_state(a).items()}
                tb = {p: v[-1] for p, v in tree_state(b).items()}
                if not ta or ta != tb:
                    diff = [p for p in sorted(set(ta) | set(tb)) if ta.get(p) != tb.get(p)]
                    problems.append("compare: %s and %s differ in: %s" % (a, b, ", ".join(diff) or "(empty)"))
            else:
                raise ScenarioError("unknown compare check: " + json.dumps(check))
        except (OSError, KeyError, ValueError) as e:
            problems.append("compare %s: %r" % (json.dumps(check), e))


def main():
    parser = argparse.ArgumentParser(description="run one scenario of tests/scenarios/")
    parser.add_argument("name", help="the scenario folder's name")
    parser.add_argument("--binary", required=True, help="the swarmsim executable")
    parser.add_argument("--keep", action="store_true", help="keep the temporary folder")
    args = parser.parse_args()

    scenario_dir = os.path.join(HERE, args.name)
    spec_file = os.path.join(scenario_dir, "scenario.json")
    binary = os.path.abspath(args.binary)
    try:
        with open(spec_file, encoding="utf-8") as f:
            spec = json.load(f)
        if not os.access(binary, os.X_OK):
            raise ScenarioError("not an executable: " + binary)
        steps = spec.get("steps")
        if steps is None:
            steps = [{k: v for k, v in spec.items() if k not in ("description", "setup", "compare")}]
    except (OSError, ValueError, ScenarioError) as e:
        print("scenario %s: %s" % (args.name, e), file=sys.stderr)
        return 2

    tmp = tempfile.mkdtemp(prefix="swarmsim-scenario-%s-" % args.name)
    names = {"src": SRC, "dir": scenario_dir, "tmp": tmp, "out": os.path.join(tmp, "out"),
             "binary": binary, "bindir": os.path.dirname(binary)}
    problems = []
    try:
        run_setup(spec.get("setup", []), names)
        for i, step in enumerate(steps, 1):
            run_step(i, step, binary, names, tmp, scenario_dir, problems)
            if problems:
                break  # later steps build on this one
        if not problems:
            run_compare(spec.get("compare", []), names, problems)
    except (ScenarioError, KeyError, TypeError, ValueError) as e:
        print("scenario %s is malformed: %r (temporary folder kept: %s)" % (args.name, e, tmp),
              file=sys.stderr)
        return 2

    if problems:
        print("scenario %s FAILED: %s" % (args.name, spec.get("description", "")))
        for p in problems:
            print("  " + p)
        print("  temporary folder kept: " + tmp)
        return 1
    if args.keep:
        print("temporary folder kept: " + tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)
    print("scenario %s passed (%d step%s)" % (args.name, len(steps), "" if len(steps) == 1 else "s"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
