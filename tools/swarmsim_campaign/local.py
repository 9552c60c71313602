"""Local backend: every pending run as its own swarmsim process, N at a time.

Children die with the runner: each one asks the kernel (prctl
PR_SET_PDEATHSIG) for SIGKILL when the runner dies, even by SIGKILL; on
SIGINT/SIGTERM the runner terminates its children itself and exits. A run
that was cut short leaves no run.json "complete", so the next runner clears
its folder and runs it again from the start.
"""

from __future__ import annotations

import ctypes
import dataclasses
import datetime
import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

from .progress import ProgressLine
from .rundir import (clear_run, failure_path, is_complete, log_path_of_failure, output_path,
                     read_run_json, write_json_atomically)
from .spec import CampaignSpec, Run

PR_SET_PDEATHSIG = 1
POLL_SECONDS = 0.1
TERMINATE_GRACE_SECONDS = 5.0


class Interrupted(Exception):
    """The runner got SIGINT or SIGTERM."""

    def __init__(self, signal_number: int):
        super().__init__(signal.Signals(signal_number).name)
        self.signal_number = signal_number


@dataclasses.dataclass
class RunOutcome:
    run: Run
    ok: bool
    exit_code: int
    reason: str = ""
    robot_steps: int = 0

    @property
    def log_path(self) -> Path:
        return log_path_of_failure(self.run.run_dir)


@dataclasses.dataclass
class ActiveRun:
    run: Run
    process: subprocess.Popen
    output_file: object


def _die_with_parent_hook():
    """A preexec_fn: SIGKILL this child when the runner dies (checked for a race)."""
    libc = ctypes.CDLL("libc.so.6", use_errno=True)
    runner_pid = os.getpid()

    def hook() -> None:
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() != runner_pid:
            os._exit(1)
    return hook


def start_run(spec: CampaignSpec, run: Run, preexec) -> ActiveRun:
    """Clears what an earlier attempt left, then starts swarmsim for one run."""
    clear_run(run.run_dir)
    run.run_dir.parent.mkdir(parents=True, exist_ok=True)
    output = output_path(run.run_dir)
    output.parent.mkdir(parents=True, exist_ok=True)
    output_file = open(output, "wb")
    process = subprocess.Popen(spec.swarmsim_command(run), stdin=subprocess.DEVNULL,
                               stdout=output_file, stderr=subprocess.STDOUT,
                               close_fds=True, preexec_fn=preexec)
    return ActiveRun(run, process, output_file)


def finish_run(active: ActiveRun, exit_code: int) -> RunOutcome:
    """Judges a finished process by its exit code and run.json; notes failures."""
    active.output_file.close()
    run = active.run
    document = read_run_json(run.run_dir)
    status = document.get("status") if document else None
    if exit_code == 0 and status == "complete":
        output = output_path(run.run_dir)
        if output.stat().st_size == 0:
            output.unlink()
        return RunOutcome(run, True, 0, robot_steps=_robot_steps(document))
    if exit_code == 0:
        reason = f"swarmsim exited 0 but run.json status is {status!r}"
    elif exit_code < 0:
        reason = f"swarmsim killed by {signal.Signals(-exit_code).name}"
    else:
        reason = f"swarmsim exited with code {exit_code}"
    if document and document.get("error"):
        reason += f": {document['error']}"
    else:
        reason += last_line_of(output_path(run.run_dir))
    write_json_atomically(failure_path(run.run_dir), {
        "experiment": run.experiment.name, "seed": run.seed, "exit_code": exit_code,
        "reason": reason, "time": datetime.datetime.now().isoformat(timespec="seconds")})
    return RunOutcome(run, False, exit_code, reason)


def last_line_of(output: Path, limit: int = 300) -> str:
    """': <the last non-empty line swarmsim printed>', or '' when it printed nothing."""
    try:
        lines = [line for line in output.read_text(errors="replace").splitlines() if line.strip()]
    except FileNotFoundError:
        return ""
    return f": {lines[-1][:limit]}" if lines else ""


def _robot_steps(document: dict) -> int:
    robots, iterations = document.get("robots"), document.get("iterations")
    if isinstance(robots, int) and isinstance(iterations, int):
        return robots * iterations
    return 0


def run_locally(spec: CampaignSpec, pending: list[Run], jobs: int, already_done: int,
                total: int, progress: ProgressLine) -> list[RunOutcome]:
    """Runs pending with at most `jobs` processes; raises Interrupted on SIGINT/SIGTERM."""
    def on_signal(signal_number, _frame):
        raise Interrupted(signal_number)

    previous_handlers = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    preexec = _die_with_parent_hook()
    queue = list(reversed(pending))
    active: list[ActiveRun] = []
    outcomes: list[RunOutcome] = []
    progress.start(done=already_done, total=total)
    try:
        while queue or active:
            # keep `jobs` processes busy
            while queue and len(active) < jobs:
                active.append(start_run(spec, queue.pop(), preexec))
            # collect the ones that ended
            still_running = []
            for entry in active:
                exit_code = entry.process.poll()
                if exit_code is None:
                    still_running.append(entry)
                    continue
                outcome = finish_run(entry, exit_code)
                outcomes.append(outcome)
                progress.run_finished(outcome.ok, outcome.robot_steps)
                if not outcome.ok:
                    progress.message(f"FAILED {outcome.run.label}: {outcome.reason}; "
                                     f"log: {outcome.log_path}")
            active = still_running
            progress.update(running=len(active), remaining=len(queue) + len(active))
            if active:
                time.sleep(POLL_SECONDS)
    except Interrupted:
        progress.message(f"interrupted: stopping {len(active)} running swarmsim process(es)")
        terminate_all(active)
        raise
    finally:
        progress.finish()
        for signal_number, handler in previous_handlers.items():
            signal.signal(signal_number, handler)
    return outcomes


def terminate_all(active: list[ActiveRun]) -> None:
    """SIGTERM to each child, SIGKILL to those still there after a grace period;
    then the folders of the runs cut short are cleared: they are simply to do."""
    # a second signal must not cut this short
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    for entry in active:
        if entry.process.poll() is None:
            entry.process.terminate()
    deadline = time.monotonic() + TERMINATE_GRACE_SECONDS
    for entry in active:
        try:
            entry.process.wait(timeout=max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            entry.process.kill()
            entry.process.wait()
        entry.output_file.close()
        if not is_complete(entry.run.run_dir):
            clear_run(entry.run.run_dir)


def print_dry_run(spec: CampaignSpec, pending: list[Run]) -> None:
    """The commands a local run would start, one a line, shell-quoted."""
    for run in pending:
        print(shlex.join(spec.swarmsim_command(run)), file=sys.stdout)
