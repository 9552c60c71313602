"""The campaign folder's own files: campaign.json, the runner lock, Slurm jobs.

campaign.json records the resolved spec for the analysis. A campaign folder
made with other settings (iterations, overrides, changed properties files)
is refused, so one folder never mixes runs of two different campaigns.
"""

from __future__ import annotations

import datetime
import errno
import fcntl
import json
import os
import socket
import time
from pathlib import Path

from .rundir import RUNNER_DIR, is_complete, write_json_atomically
from .spec import CampaignSpec, SpecError

MANIFEST = "campaign.json"
MANIFEST_FORMAT = 1
LOCK_FILE = "lock"
SLURM_JOBS_FILE = "slurm-jobs.json"


class CampaignBusy(Exception):
    """Another runner holds the campaign folder."""


def manifest_document(spec: CampaignSpec) -> dict:
    """The spec resolved: everything the analysis needs to find and read the runs."""
    return {
        "format": MANIFEST_FORMAT,
        "name": spec.name,
        "spec": str(spec.spec_path),
        "root": str(spec.root),
        "campaign_dir": str(spec.campaign_dir),
        "binary": str(spec.binary),
        "iterations": spec.iterations,
        "seeds": list(spec.seeds),
        "overrides": dict(spec.overrides),
        # the factors, their levels and control levels (the analysis reads the design here)
        "design": spec.design,
        "experiments": [
            {"name": e.name, "properties": str(e.properties), "properties_sha256": e.properties_sha256,
             "levels": dict(e.levels), "settings": dict(e.settings)}
            for e in spec.experiments],
        "runs": [
            {"experiment": r.experiment.name, "seed": r.seed,
             "run_dir": str(r.run_dir.relative_to(spec.campaign_dir))}
            for r in spec.runs()],
        "updated": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "host": socket.gethostname(),
    }


def read_manifest(campaign_dir: Path) -> dict | None:
    try:
        with open(campaign_dir / MANIFEST, encoding="utf-8") as manifest_file:
            return json.load(manifest_file)
    except FileNotFoundError:
        return None
    except json.JSONDecodeError as error:
        raise SpecError(f"{campaign_dir / MANIFEST}: unreadable ({error})") from None


def check_and_write_manifest(spec: CampaignSpec) -> None:
    """Refuses a campaign folder made with other settings, then records this spec."""
    earlier = read_manifest(spec.campaign_dir)
    if earlier is not None:
        with_complete_runs = {run.experiment.name for run in spec.runs() if is_complete(run.run_dir)}
        conflicts = _conflicts(earlier, manifest_document(spec), with_complete_runs)
        if conflicts:
            raise SpecError(
                f"{spec.campaign_dir} holds a campaign run with other settings "
                f"({'; '.join(conflicts)}); use another --dir or remove that folder")
    write_json_atomically(spec.campaign_dir / MANIFEST, manifest_document(spec))


def _conflicts(earlier: dict, now: dict, with_complete_runs: set[str]) -> list[str]:
    """Differences that would make the runs already there unlike the new ones
    (an experiment file may change while none of its runs is complete)."""
    conflicts = []
    for field in ("iterations", "overrides"):
        if earlier.get(field) != now[field]:
            conflicts.append(f"{field} {earlier.get(field)!r} then, {now[field]!r} now")
    earlier_hashes = {e["name"]: e.get("properties_sha256") for e in earlier.get("experiments", [])}
    for experiment in now["experiments"]:
        name = experiment["name"]
        if name in with_complete_runs and name in earlier_hashes \
                and earlier_hashes[name] != experiment["properties_sha256"]:
            conflicts.append(f"experiment {name}: properties file changed")
    return conflicts


# ---- the runner lock -------------------------------------------------------

def runner_dir(campaign_dir: Path) -> Path:
    return campaign_dir / RUNNER_DIR


class CampaignLock:
    """An exclusive flock on <campaign dir>/.runner/lock, held while a runner works."""

    def __init__(self, campaign_dir: Path):
        self.path = runner_dir(campaign_dir) / LOCK_FILE
        self.descriptor: int | None = None

    def acquire(self, wait_seconds: float = 2.0) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.descriptor = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        deadline = time.monotonic() + wait_seconds
        while True:
            try:
                fcntl.flock(self.descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
                return
            except OSError as error:
                if error.errno not in (errno.EAGAIN, errno.EACCES):
                    raise
                if time.monotonic() > deadline:
                    os.close(self.descriptor)
                    self.descriptor = None
                    raise CampaignBusy(f"another runner is working on {self.path.parent.parent}")
                time.sleep(0.1)

    def release(self) -> None:
        if self.descriptor is not None:
            os.close(self.descriptor)
            self.descriptor = None

    def __enter__(self) -> "CampaignLock":
        self.acquire()
        return self

    def __exit__(self, *exception) -> None:
        self.release()


def local_runner_active(campaign_dir: Path) -> bool:
    """True while some local runner holds the campaign lock."""
    path = runner_dir(campaign_dir) / LOCK_FILE
    try:
        descriptor = os.open(path, os.O_RDONLY | os.O_CLOEXEC)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(descriptor, fcntl.LOCK_SH | fcntl.LOCK_NB)
        return False
    except OSError:
        return True
    finally:
        os.close(descriptor)


# ---- Slurm jobs submitted for this campaign ---------------------------------

def recorded_slurm_jobs(campaign_dir: Path) -> list[dict]:
    path = runner_dir(campaign_dir) / SLURM_JOBS_FILE
    try:
        with open(path, encoding="utf-8") as jobs_file:
            jobs = json.load(jobs_file)
    except FileNotFoundError:
        return []
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise SpecError(f"{path}: not the runner's list of Slurm jobs ({error}); if no job of "
                        "this campaign is queued or running, remove it") from None
    if not isinstance(jobs, list) or not all(isinstance(job, dict) and "job_id" in job
                                             for job in jobs):
        raise SpecError(f"{path}: not the runner's list of Slurm jobs (a list of jobs with "
                        "job_id expected); if no job of this campaign is queued or running, "
                        "remove it")
    return jobs


def record_slurm_job(campaign_dir: Path, job_id: str, script: Path, tasks: int) -> None:
    jobs = recorded_slurm_jobs(campaign_dir)
    jobs.append({"job_id": job_id, "script": str(script), "tasks": tasks,
                 "submitted": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")})
    write_json_atomically(runner_dir(campaign_dir) / SLURM_JOBS_FILE, jobs)
