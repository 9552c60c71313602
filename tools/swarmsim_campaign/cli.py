"""Command line: `campaign run SPEC ...` and `campaign status SPEC ...`.

Exit codes: 0 every run complete (or submitted), 1 some run failed (or an internal error),
2 bad spec or usage, 3 the campaign is busy (another runner or live Slurm jobs), 130
number when interrupted; every error is one line on stderr (tool_exit.py).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

from tool_exit import EXIT_INTERRUPTED, UsageError, one_line, one_line_parser, run_tool

from .local import Interrupted, print_dry_run, run_locally
from .manifest import (SLURM_JOBS_FILE, CampaignBusy, CampaignLock, check_and_write_manifest,
                       record_slurm_job, runner_dir)
from .progress import ProgressLine
from .rundir import is_complete
from .slurm import SlurmError, SlurmOptions, active_job_ids, submit, write_submission
from .spec import CampaignSpec, SpecError, load_spec
from .status import campaign_status, format_status, status_json

EXIT_OK, EXIT_FAILED_RUNS, EXIT_BAD_INPUT, EXIT_BUSY = 0, 1, 2, 3
# failed runs repeated in the closing summary (each was also reported as it failed)
FAILURES_LISTED = 20


def build_parser() -> argparse.ArgumentParser:
    parser = one_line_parser(argparse.ArgumentParser)(prog="campaign", description=
                                     "Run a swarmsim campaign (experiments x seeds) and follow it.")
    commands = parser.add_subparsers(dest="command", required=True)

    run = commands.add_parser("run", help="run (or resume) every run that is not complete")
    run.add_argument("spec", help="campaign spec (TOML), e.g. prj/gecco2017/campaign.toml")
    run.add_argument("--dir", help="campaign folder (default: the spec's campaign.dir)")
    run.add_argument("--jobs", type=int, default=len(os.sched_getaffinity(0)),
                     help="swarmsim processes at once, local backend (default: cores)")
    run.add_argument("--backend", choices=("local", "slurm"), default="local")
    run.add_argument("--binary", help="the swarmsim to run (default: the spec's campaign.binary)")
    run.add_argument("--dry-run", action="store_true",
                     help="local: print the commands; slurm: write the job script, do not submit")
    slurm = run.add_argument_group("slurm backend (passed to #SBATCH)")
    slurm.add_argument("--partition")
    slurm.add_argument("--time", help="time limit per run, e.g. 04:00:00")
    slurm.add_argument("--mem", help="memory per run, e.g. 2G")
    slurm.add_argument("--cpus-per-task", type=int)
    slurm.add_argument("--array-limit", type=int, help="at most this many array tasks at once")
    slurm.add_argument("--hold", action="store_true",
                       help="submit held: nothing runs until `scontrol release JOBID`")

    status = commands.add_parser("status", help="count runs done, running, failed, to do")
    status.add_argument("spec")
    status.add_argument("--dir", help="campaign folder (default: the spec's campaign.dir)")
    status.add_argument("--json", action="store_true", help="print the counts as JSON")
    return parser


def main(argv: list[str] | None = None) -> int:
    return run_tool("campaign", _main, (SpecError, UsageError, OSError), argv, error_prefix="")


def _main(argv: list[str] | None) -> int:
    arguments = build_parser().parse_args(argv)
    try:
        spec = load_spec(arguments.spec)
        if arguments.dir:
            spec = spec.with_campaign_dir(Path(arguments.dir))
        check_campaign_dir(spec.campaign_dir)
        if getattr(arguments, "binary", None):
            spec = spec.with_binary(Path(arguments.binary))
        if arguments.command == "status":
            return status_command(spec, arguments)
        return run_command(spec, arguments)
    except (CampaignBusy, SlurmError) as error:
        print(f"campaign: {one_line(error)}", file=sys.stderr)
        return EXIT_BUSY if isinstance(error, CampaignBusy) else EXIT_FAILED_RUNS


def check_campaign_dir(campaign_dir: Path) -> None:
    """The campaign folder is a directory, or can be made: its nearest existing ancestor is a
    writable directory."""
    if campaign_dir.exists():
        if not campaign_dir.is_dir():
            raise SpecError(f"{campaign_dir}: the campaign folder exists and is not a directory")
        return
    ancestor = campaign_dir
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir() or not os.access(ancestor, os.W_OK | os.X_OK):
        raise SpecError(f"{campaign_dir}: the campaign folder cannot be made "
                        f"({ancestor} is not a writable directory)")


def check_experiments(spec: CampaignSpec) -> None:
    """Every experiment file with the spec's overrides, read by swarmsim itself before anything
    is written (--print-config checks every key and value and writes nothing): a misspelled
    or bad override is one error, not a failure of every run."""
    for experiment in spec.experiments:
        command = spec.experiment_command(experiment, spec.seeds[0]) + ["--print-config"]
        result = subprocess.run(command, capture_output=True, text=True, check=False)
        if result.returncode != 0:
            lines = result.stderr.strip().splitlines()
            why = lines[-1] if lines else f"swarmsim exited with code {result.returncode}"
            if result.returncode != 2:
                why = f"swarmsim --print-config exited with code {result.returncode}: {why}"
            raise SpecError(f"experiment {experiment.name}: {why}")


def status_command(spec: CampaignSpec, arguments) -> int:
    status = campaign_status(spec)
    print(status_json(status) if arguments.json else format_status(spec, status))
    return EXIT_OK


def run_command(spec: CampaignSpec, arguments) -> int:
    if arguments.jobs < 1:
        raise SpecError("--jobs must be at least 1")
    if not os.access(spec.binary, os.X_OK):
        raise SpecError(f"simulator {spec.binary} not found or not executable (build it first)")
    check_experiments(spec)
    runs = spec.runs()
    pending = [run for run in runs if not is_complete(run.run_dir)]
    if arguments.dry_run and arguments.backend == "local":
        print_dry_run(spec, pending)
        return EXIT_OK
    with CampaignLock(spec.campaign_dir):
        try:
            live_jobs = active_job_ids(spec.campaign_dir)
        except SlurmError as error:
            raise CampaignBusy(f"cannot tell whether this campaign's Slurm jobs still run ({error}); "
                               f"if they are gone, remove {runner_dir(spec.campaign_dir) / SLURM_JOBS_FILE}"
                               ) from None
        if live_jobs:
            raise CampaignBusy(f"Slurm job(s) {', '.join(live_jobs)} of this campaign are still "
                               "queued or running; wait for them or scancel them")
        check_and_write_manifest(spec)
        # runs finished by anyone before the lock was taken are not run again
        pending = [run for run in runs if not is_complete(run.run_dir)]
        print(f"campaign {spec.name}: {len(runs)} runs, {len(runs) - len(pending)} complete, "
              f"{len(pending)} to run ({arguments.backend}) in {spec.campaign_dir}", file=sys.stderr)
        if not pending:
            return EXIT_OK
        if arguments.backend == "slurm":
            return run_on_slurm(spec, pending, arguments)
        return run_here(spec, pending, len(runs), arguments.jobs)


def run_here(spec: CampaignSpec, pending, total: int, jobs: int) -> int:
    progress = ProgressLine()
    try:
        outcomes = run_locally(spec, pending, jobs, total - len(pending), total, progress)
    except Interrupted as interruption:
        print(f"campaign: stopped by {interruption}; rerun the same command to resume",
              file=sys.stderr)
        return EXIT_INTERRUPTED
    failed = [outcome for outcome in outcomes if not outcome.ok]
    print(f"campaign {spec.name}: {len(outcomes) - len(failed)} run(s) complete, "
          f"{len(failed)} failed", file=sys.stderr)
    for outcome in failed[:FAILURES_LISTED]:
        print(f"  failed: {outcome.run.label}: {outcome.reason}; log: {outcome.log_path}",
              file=sys.stderr)
    if len(failed) > FAILURES_LISTED:
        print(f"  ... and {len(failed) - FAILURES_LISTED} more: "
              f"tools/campaign status {spec.spec_path} lists them all", file=sys.stderr)
    return EXIT_FAILED_RUNS if failed else EXIT_OK


def run_on_slurm(spec: CampaignSpec, pending, arguments) -> int:
    options = SlurmOptions(arguments.partition, arguments.time, arguments.mem,
                           arguments.cpus_per_task, arguments.array_limit, arguments.hold)
    submission = write_submission(spec, pending, options)
    if arguments.dry_run:
        print(f"wrote {submission.script} ({submission.tasks} array tasks, "
              f"table {submission.task_table}); not submitted")
        return EXIT_OK
    job_id = submit(submission)
    record_slurm_job(spec.campaign_dir, job_id, submission.script, submission.tasks)
    print(f"submitted Slurm job {job_id}: {submission.tasks} array tasks ({submission.script}); "
          f"follow with: tools/campaign status {spec.spec_path}")
    return EXIT_OK
