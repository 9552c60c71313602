"""Slurm backend: one job array over the pending runs, submitted with sbatch.

A submission is a folder <campaign dir>/slurm/<stamp>/ holding tasks.tsv
(task id -> experiment, seed, run dir, properties file), job.sh (the array
script, which looks its run up in the table) and logs/. The tasks write the
same run dirs as the local backend, so status and resume work alike.
"""

from __future__ import annotations

import dataclasses
import datetime
import shlex
import subprocess
from pathlib import Path

from .manifest import recorded_slurm_jobs
from .rundir import FAILURE_SUFFIX, OUTPUT_SUFFIX, RUNNER_DIR
from .spec import CampaignSpec, Run

TASK_TABLE = "tasks.tsv"
JOB_SCRIPT = "job.sh"
# settings: the experiment's key-factor --set pairs, space-separated KEY=VALUE (the spec keeps
# their levels to letters, digits and _ . + -, so they split safely)
TASK_TABLE_COLUMNS = ("task_id", "experiment", "seed", "run_dir", "properties", "settings")


class SlurmError(Exception):
    """sbatch or squeue failed, or a submission would run runs twice."""


@dataclasses.dataclass(frozen=True)
class SlurmOptions:
    """Passed through to #SBATCH lines when given."""

    partition: str | None = None
    time: str | None = None
    mem: str | None = None
    cpus_per_task: int | None = None
    array_limit: int | None = None
    hold: bool = False

    def sbatch_lines(self) -> list[str]:
        lines = ["#SBATCH --hold"] if self.hold else []
        for flag, value in (("partition", self.partition), ("time", self.time),
                            ("mem", self.mem), ("cpus-per-task", self.cpus_per_task)):
            if value is not None:
                lines.append(f"#SBATCH --{flag}={value}")
        return lines


@dataclasses.dataclass(frozen=True)
class Submission:
    folder: Path
    script: Path
    task_table: Path
    tasks: int


# ---- the task table ------------------------------------------------------

def write_task_table(path: Path, runs: list[Run]) -> None:
    """One line per task: task_id, experiment, seed, run_dir, properties, settings
    (tab-separated)."""
    lines = ["\t".join(TASK_TABLE_COLUMNS)]
    for task_id, run in enumerate(runs):
        fields = (str(task_id), run.experiment.name, str(run.seed), str(run.run_dir),
                  str(run.experiment.properties),
                  " ".join(f"{key}={value}" for key, value in run.experiment.settings))
        if any("\t" in field or "\n" in field for field in fields):
            raise SlurmError(f"{run.label}: a path holds a tab or newline")
        lines.append("\t".join(fields))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def read_task_table(path: Path) -> dict[int, dict[str, str]]:
    """Task id -> its row, as the job script reads it."""
    rows = {}
    header, *body = path.read_text(encoding="utf-8").splitlines()
    names = header.split("\t")
    for line in body:
        row = dict(zip(names, line.split("\t")))
        rows[int(row["task_id"])] = row
    return rows


# ---- the job script --------------------------------------------------------

def job_script(spec: CampaignSpec, submission_folder: Path, tasks: int,
               options: SlurmOptions) -> str:
    """A bash array job: task $SLURM_ARRAY_TASK_ID runs row task_id of the task table."""
    array = f"0-{tasks - 1}" + (f"%{options.array_limit}" if options.array_limit else "")
    set_flags = " ".join(f"--set {shlex.quote(f'{key}={value}')}" for key, value in spec.overrides)
    q = shlex.quote
    return "\n".join([
        "#!/bin/bash",
        f"#SBATCH --job-name={q('swarmsim-' + spec.name)}",
        f"#SBATCH --array={array}",
        f"#SBATCH --output={submission_folder / 'logs' / 'task-%a.out'}",
        *options.sbatch_lines(),
        "# one array task = one (experiment, seed) run, looked up in the task table",
        "set -euo pipefail",
        f"task_table={q(str(submission_folder / TASK_TABLE))}",
        f"campaign_dir={q(str(spec.campaign_dir))}",
        'task_id="${SLURM_ARRAY_TASK_ID:?this script runs as a Slurm array task}"',
        "row=$(awk -F'\\t' -v id=\"$task_id\" 'NR > 1 && $1 == id' \"$task_table\")",
        'if [[ -z "$row" ]]; then echo "task $task_id is not in $task_table" >&2; exit 2; fi',
        "IFS=$'\\t' read -r _ experiment seed run_dir properties settings <<< \"$row\"",
        "experiment_sets=()",
        'for setting in ${settings:-}; do experiment_sets+=(--set "$setting"); done',
        "",
        "is_complete() {",
        "  grep -Eq '\"status\"[[:space:]]*:[[:space:]]*\"complete\"' \"$run_dir/run.json\" 2>/dev/null",
        "}",
        "",
        "# a run already complete (an earlier attempt, a local runner) is left alone",
        "if is_complete; then",
        '  echo "$experiment seed $seed: already complete"; exit 0',
        "fi",
        "",
        "# clear what an earlier attempt left, as the local runner does",
        f'notes="$campaign_dir/{RUNNER_DIR}/$experiment"',
        f'output="$notes/seed-$seed{OUTPUT_SUFFIX}"',
        f'failure="$notes/seed-$seed{FAILURE_SUFFIX}"',
        'rm -rf "$run_dir" "$output" "$failure"',
        'mkdir -p "$(dirname "$run_dir")" "$notes"',
        "",
        "# run swarmsim; done means exit 0 and run.json complete, as for the local runner",
        "exit_code=0",
        f"{q(str(spec.binary))} -l \"$properties\" {set_flags} "
        '${experiment_sets[@]+"${experiment_sets[@]}"} --seed "$seed" '
        f"--iterations {spec.iterations} --out \"$run_dir\" --force --quiet "
        '> "$output" 2>&1 || exit_code=$?',
        'if [[ $exit_code -eq 0 ]] && is_complete; then',
        '  [[ -s "$output" ]] || rm -f "$output"',
        '  echo "$experiment seed $seed: complete"; exit 0',
        "fi",
        'reason="swarmsim exited with code $exit_code"',
        '[[ $exit_code -eq 0 ]] && { reason="swarmsim exited 0 but run.json is not complete"; exit_code=1; }',
        '# the note the local runner leaves for a failed run',
        'printf \'{"experiment": "%s", "seed": %s, "exit_code": %s, "reason": "%s (Slurm job %s)"}\\n\' '
        '"$experiment" "$seed" "$exit_code" "$reason" "${SLURM_JOB_ID:-?}" > "$failure"',
        'echo "$experiment seed $seed: FAILED, $reason; see $run_dir/log.txt or $output" >&2',
        "exit $exit_code",
        "",
    ])


def write_submission(spec: CampaignSpec, pending: list[Run], options: SlurmOptions) -> Submission:
    """Writes the task table and the job script for the pending runs."""
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S-%f")
    folder = spec.campaign_dir / "slurm" / stamp
    (folder / "logs").mkdir(parents=True)
    table = folder / TASK_TABLE
    write_task_table(table, pending)
    script = folder / JOB_SCRIPT
    script.write_text(job_script(spec, folder, len(pending), options), encoding="utf-8")
    script.chmod(0o755)
    return Submission(folder, script, table, len(pending))


# ---- sbatch and squeue -----------------------------------------------------

def submit(submission: Submission) -> str:
    """sbatch the job script; returns the job id."""
    try:
        result = subprocess.run(["sbatch", "--parsable", str(submission.script)],
                                capture_output=True, text=True, check=False)
    except FileNotFoundError:
        raise SlurmError("sbatch not found: is Slurm installed (slurm-client) and on PATH?") from None
    if result.returncode != 0:
        raise SlurmError(f"sbatch failed ({result.returncode}): {result.stderr.strip()}")
    return result.stdout.strip().split(";")[0]


SQUEUE_TIMEOUT_SECONDS = 90
# job states in which a job may still write run dirs
LIVE_JOB_STATES = {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "REQUEUED",
                   "REQUEUE_HOLD", "REQUEUE_FED", "RESIZING", "SIGNALING", "STAGE_OUT", "STOPPED"}


def active_job_ids(campaign_dir: Path) -> list[str]:
    """The jobs submitted for this campaign that Slurm still lists as live."""
    job_ids = [job["job_id"] for job in recorded_slurm_jobs(campaign_dir)]
    live = set()
    for job_id in job_ids:
        # one at a time: squeue refuses a whole list when it has forgotten one id
        try:
            result = subprocess.run(["squeue", "-h", "-o", "%F %T", "-j", job_id],
                                    capture_output=True, text=True, check=False,
                                    timeout=SQUEUE_TIMEOUT_SECONDS)
        except FileNotFoundError:
            raise SlurmError("squeue not found") from None
        except subprocess.TimeoutExpired:
            raise SlurmError(f"squeue gave no answer within {SQUEUE_TIMEOUT_SECONDS} s") from None
        if result.returncode != 0:
            if "Invalid job id" in result.stderr:
                continue  # ended long ago
            raise SlurmError(f"squeue failed ({result.returncode}): {result.stderr.strip()}")
        for line in result.stdout.splitlines():
            array_job_id, state = line.split()
            if state in LIVE_JOB_STATES:
                live.add(array_job_id)
    return sorted(live)
