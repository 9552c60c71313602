"""Campaign status: how many runs are done, running, failed and still to do.

A run whose run.json says "running" counts as running only while someone
can be running it: a local runner holds the campaign lock or a Slurm job of
this campaign is still queued. Otherwise it was interrupted, and is to do.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from .manifest import local_runner_active, recorded_slurm_jobs
from .rundir import RunState, failure_reason, log_path_of_failure, run_state
from .slurm import SlurmError, active_job_ids
from .spec import CampaignSpec, Run


@dataclasses.dataclass
class CampaignStatus:
    total: int
    done: list[Run]
    running: list[Run]
    failed: list[Run]
    todo: list[Run]
    interrupted: list[Run]
    active_slurm_jobs: list[str]
    local_runner: bool

    def counts(self) -> dict[str, int]:
        return {"total": self.total, "done": len(self.done), "running": len(self.running),
                "failed": len(self.failed), "to do": len(self.todo),
                "interrupted": len(self.interrupted)}


def campaign_status(spec: CampaignSpec) -> CampaignStatus:
    runs = spec.runs()
    local_runner = local_runner_active(spec.campaign_dir)
    slurm_jobs = _active_slurm_jobs(spec.campaign_dir)
    someone_running = local_runner or bool(slurm_jobs)
    groups: dict[RunState, list[Run]] = {state: [] for state in RunState}
    interrupted = []
    for run in runs:
        state = run_state(run.run_dir)
        if state is RunState.RUNNING and not someone_running:
            interrupted.append(run)
            state = RunState.TODO
        groups[state].append(run)
    return CampaignStatus(len(runs), groups[RunState.DONE], groups[RunState.RUNNING],
                          groups[RunState.FAILED], groups[RunState.TODO], interrupted,
                          slurm_jobs, local_runner)


def _active_slurm_jobs(campaign_dir: Path) -> list[str]:
    if not recorded_slurm_jobs(campaign_dir):
        return []
    try:
        return active_job_ids(campaign_dir)
    except SlurmError:
        # no squeue here: a recorded job may still run elsewhere
        return ["unknown"]


def format_status(spec: CampaignSpec, status: CampaignStatus) -> str:
    """Human-readable status with the failed runs and their log paths."""
    lines = [f"campaign {spec.name} in {spec.campaign_dir}: {status.total} runs",
             f"  done     {len(status.done)}",
             f"  running  {len(status.running)}",
             f"  failed   {len(status.failed)}",
             f"  to do    {len(status.todo)}"
             + (f" ({len(status.interrupted)} interrupted)" if status.interrupted else "")]
    if status.local_runner:
        lines.append("a local runner is working on this campaign")
    if status.active_slurm_jobs:
        lines.append("Slurm jobs still queued or running: " + ", ".join(status.active_slurm_jobs))
    if status.failed:
        lines.append("failed runs:")
        for run in status.failed:
            lines.append(f"  {run.label}: {failure_reason(run.run_dir)}; "
                         f"log: {log_path_of_failure(run.run_dir)}")
    return "\n".join(lines)


def status_json(status: CampaignStatus) -> str:
    """Machine-readable status: the counts and the failed runs."""
    return json.dumps({
        **status.counts(),
        "failed_runs": [{"experiment": r.experiment.name, "seed": r.seed,
                         "reason": failure_reason(r.run_dir),
                         "log": str(log_path_of_failure(r.run_dir))} for r in status.failed],
        "active_slurm_jobs": status.active_slurm_jobs,
        "local_runner": status.local_runner,
    }, indent=2)
