"""The state of one run folder, read from the run.json that swarmsim writes.

Only run.json status "complete" means a run is done. A folder with
run.json "running" was either running now or interrupted; "failed" or a
runner's failure note means the last attempt failed; no folder means to do.
"""

from __future__ import annotations

import enum
import json
import os
import shutil
from pathlib import Path

RUN_JSON = "run.json"
LOG_TXT = "log.txt"
# the runner's own notes live in <campaign dir>/.runner/<experiment>/, out of the
# run dirs (swarmsim owns those) and out of `*` globs over the campaign dir:
# what swarmsim printed on stdout/stderr, and a note when it exited non-zero
RUNNER_DIR = ".runner"
OUTPUT_SUFFIX = ".output.txt"
FAILURE_SUFFIX = ".failure.json"


class RunState(enum.Enum):
    DONE = "done"
    RUNNING = "running"
    FAILED = "failed"
    TODO = "to do"


def read_run_json(run_dir: Path) -> dict | None:
    """run.json as a dict, or None when absent or unreadable (a torn write)."""
    try:
        with open(run_dir / RUN_JSON, encoding="utf-8") as run_file:
            document = json.load(run_file)
    except (FileNotFoundError, NotADirectoryError, json.JSONDecodeError, UnicodeDecodeError):
        return None
    return document if isinstance(document, dict) else None


def _runner_note(run_dir: Path, suffix: str) -> Path:
    experiment_dir = run_dir.parent
    return experiment_dir.parent / RUNNER_DIR / experiment_dir.name / (run_dir.name + suffix)


def output_path(run_dir: Path) -> Path:
    return _runner_note(run_dir, OUTPUT_SUFFIX)


def failure_path(run_dir: Path) -> Path:
    return _runner_note(run_dir, FAILURE_SUFFIX)


def is_complete(run_dir: Path) -> bool:
    document = read_run_json(run_dir)
    return document is not None and document.get("status") == "complete"


def run_state(run_dir: Path) -> RunState:
    """What the files say about a run (a stale "running" without a failure note still reads
    RUNNING)."""
    document = read_run_json(run_dir)
    if document is not None:
        status = document.get("status")
        if status == "complete":
            return RunState.DONE
        # (a runner's failure note beside a run.json still "running": its swarmsim died, say
        # by kill -9, before it could write its end; the note goes when the run starts again)
        if status == "running" and not failure_path(run_dir).exists():
            return RunState.RUNNING
        return RunState.FAILED
    if failure_path(run_dir).exists():
        return RunState.FAILED
    return RunState.TODO


def failure_reason(run_dir: Path) -> str:
    """A one-line reason for a failed run: run.json's error or the runner's note."""
    document = read_run_json(run_dir)
    if document is not None and document.get("error"):
        return str(document["error"])
    try:
        with open(failure_path(run_dir), encoding="utf-8") as note_file:
            note = json.load(note_file)
        return str(note.get("reason") or f"swarmsim exited with code {note.get('exit_code')}")
    except (FileNotFoundError, json.JSONDecodeError):
        return "status failed"


def log_path_of_failure(run_dir: Path) -> Path:
    """The file to read about a failure: log.txt if swarmsim wrote it, else its output."""
    log = run_dir / LOG_TXT
    return log if log.exists() else output_path(run_dir)


def clear_run(run_dir: Path) -> None:
    """Removes every trace of an earlier attempt so the run starts afresh."""
    shutil.rmtree(run_dir, ignore_errors=True)
    for leftover in (output_path(run_dir), failure_path(run_dir)):
        try:
            os.unlink(leftover)
        except FileNotFoundError:
            pass


def write_json_atomically(path: Path, document: dict) -> None:
    """Writes JSON to a temporary file beside path and renames it into place."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.tmp.{os.getpid()}")
    with open(temporary, "w", encoding="utf-8") as out:
        json.dump(document, out, indent=2, sort_keys=True)
        out.write("\n")
        out.flush()
        os.fsync(out.fileno())
    os.replace(temporary, path)
