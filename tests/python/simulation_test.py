"""swarmsim.Simulation: loading as the command line does, stepping, the run folder, the hash."""

import json
import os

import pytest
import swarmsim

from conftest import MEDEA, TINY, WANDER, cli, cli_run


def cli_error(*args):
    """the command line's one error line, without its 'swarmsim: '"""
    code, _, err = cli(*args)
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("swarmsim: ")
    return err[len("swarmsim: "):].rstrip("\n")


def test_unknown_key_is_the_command_lines_config_error(in_tmp):
    with pytest.raises(swarmsim.ConfigError) as caught:
        swarmsim.Simulation(TINY, set={"gSensorRang": 3})
    assert str(caught.value) == cli_error("-l", TINY, "--set", "gSensorRang=3")
    assert "did you mean gSensorRange?" in str(caught.value)
    assert list(in_tmp.iterdir()) == []


def test_bad_value_missing_file_and_full_arena_are_config_errors(in_tmp):
    cases = [
        ({"gMaxIt": 0}, ["--set", "gMaxIt=0"]),
        ({"gInitialNumberOfRobots": 100000}, ["--set", "gInitialNumberOfRobots=100000"]),
        ({"gEnvironmentImageFilename": "nope.png"}, ["--set", "gEnvironmentImageFilename=nope.png"]),
    ]
    for sets, args in cases:
        with pytest.raises(swarmsim.ConfigError) as caught:
            swarmsim.Simulation(TINY, set=sets, out="run")
        assert str(caught.value) == cli_error("-l", TINY, "--out", "run", *args)
    with pytest.raises(swarmsim.ConfigError) as caught:
        swarmsim.Simulation("missing.properties")
    assert str(caught.value) == cli_error("-l", "missing.properties")
    # nothing written on bad input
    assert list(in_tmp.iterdir()) == []
    # a ConfigError is a ValueError
    assert issubclass(swarmsim.ConfigError, ValueError)


def test_bad_arguments_are_python_errors(in_tmp):
    with pytest.raises(TypeError):
        swarmsim.Simulation(TINY, set={"gMaxIt": [1]})
    with pytest.raises(ValueError):
        swarmsim.Simulation(TINY, out="")
    with pytest.raises(ValueError):
        swarmsim.Simulation(TINY, log_level="loud")
    with pytest.raises(TypeError):
        swarmsim.Simulation(TINY, controller=object())
    with pytest.raises(TypeError):
        swarmsim.Simulation(TINY, observers=[object()])


def test_step_and_run_count_iterations(in_tmp):
    sim = swarmsim.Simulation(TINY)
    assert sim.iteration == 0 and sim.max_iterations == 20
    sim.step()
    sim.step(4)
    assert sim.iteration == 5
    sim.step(0)
    assert sim.iteration == 5
    with pytest.raises(ValueError):
        sim.step(-1)
    sim.run()
    assert sim.iteration == 20 and sim.finished
    with pytest.raises(RuntimeError, match="the run has ended"):
        sim.step()
    sim.close()
    assert sim.closed
    with pytest.raises(ValueError, match="closed"):
        sim.iteration
    # no run folder without out=, and nothing left in the current folder
    assert list(in_tmp.iterdir()) == []


def test_params_are_the_resolved_configuration(in_tmp):
    sim = swarmsim.Simulation(TINY, set={"gMaxIt": 7, "gSnapshots": False}, seed=9)
    p = sim.params
    assert p["gMaxIt"] == 7 and p["gRandomSeed"] == 9 and p["gController"] == "wander"
    assert p["gSnapshots"] is False and p["gInitialNumberOfRobots"] == 4
    # defaults included, typed
    assert p["gSensorRange"] == 196.0 and isinstance(p["gSensorRange"], float)
    assert isinstance(p["gLogEpoch"], int) and sim.controller == "wander"


def test_state_hash_is_the_command_lines(tmp_path, in_tmp):
    for properties, iterations in ((TINY, 20), (WANDER, 300)):
        record = cli_run(tmp_path, properties, f"gMaxIt={iterations}", "gRandomSeed=3",
                         "gSnapshots=false", name=f"cli{iterations}")
        sim = swarmsim.Simulation(properties, set={"gMaxIt": iterations, "gSnapshots": False},
                                  seed=3)
        sim.run()
        assert format(sim.state_hash(), "016x") == record["state_hash"]
        # stepping by hand reaches the same state
        stepped = swarmsim.Simulation(properties, set={"gMaxIt": iterations, "gSnapshots": False},
                                      seed=3)
        stepped.step(iterations - 1)
        stepped.step()
        assert stepped.state_hash() == sim.state_hash()


def test_out_makes_the_command_lines_run_folder(tmp_path, in_tmp):
    record = cli_run(tmp_path, TINY, "gSnapshots=true", "gSnapshotsFrequency=8")
    snapshots = {"gSnapshots": True, "gSnapshotsFrequency": 8}
    with swarmsim.Simulation(TINY, set=snapshots, out="py") as sim:
        assert sim.out.name == "py"
        # the folder is claimed: a second run on it is refused
        with pytest.raises(swarmsim.ConfigError, match="another run|not empty"):
            swarmsim.Simulation(TINY, out="py")
        sim.run()
    listing = sorted(p.name for p in (in_tmp / "py").iterdir())
    assert listing == sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert listing == ["config.properties", "log.txt", "run.json", "snapshots", "wander.csv"]
    assert sorted(os.listdir(in_tmp / "py" / "snapshots")) == [
        "it_000000000.png", "it_000000008.png", "it_000000016.png", "it_000000020.png"]
    for png in os.listdir(tmp_path / "cli" / "snapshots"):
        assert (in_tmp / "py" / "snapshots" / png).read_bytes() == (
            tmp_path / "cli" / "snapshots" / png).read_bytes()
    py_record = json.loads((in_tmp / "py" / "run.json").read_text())
    assert py_record["status"] == "complete" and py_record["iterations_done"] == 20
    assert py_record["state_hash"] == record["state_hash"]
    assert (in_tmp / "py" / "wander.csv").read_text() == (tmp_path / "cli" / "wander.csv").read_text()
    cli_config = (tmp_path / "cli" / "config.properties").read_text()
    assert (in_tmp / "py" / "config.properties").read_text() == cli_config
    # out of a non-empty folder is refused unless force=True
    with pytest.raises(swarmsim.ConfigError, match="not empty"):
        swarmsim.Simulation(TINY, out="py")
    swarmsim.Simulation(TINY, out="py", force=True).close()


def test_close_before_the_end_records_a_complete_shorter_run(in_tmp):
    sim = swarmsim.Simulation(TINY, out="short")
    sim.step(5)
    sim.close()
    sim.close()
    record = json.loads((in_tmp / "short" / "run.json").read_text())
    assert record["status"] == "complete" and record["iterations_done"] == 5
    assert not (in_tmp / "short" / ".swarmsim.lock").exists()


def test_medea_rf_runs_from_python_unchanged(tmp_path, in_tmp):
    sets = ["gMaxIt=400", "gRandomSeed=3", "gLogEpoch=100"]
    record = cli_run(tmp_path, MEDEA, *sets)
    sim = swarmsim.Simulation(MEDEA, set={"gMaxIt": 400, "gLogEpoch": 100}, seed=3, out="py")
    assert sim.controller == "medea_rf"
    sim.run()
    assert format(sim.state_hash(), "016x") == record["state_hash"]
    assert sim.results == pytest.approx(record["results"], nan_ok=True)
    sim.close()
    for name in ("epochs.csv",):
        assert (in_tmp / "py" / name).read_text() == (tmp_path / "cli" / name).read_text()


def test_two_simulations_at_once_keep_their_own_folders(tmp_path, in_tmp):
    record = cli_run(tmp_path, TINY)
    a = swarmsim.Simulation(TINY, out="a")
    b = swarmsim.Simulation(TINY, out="b")
    a.step(3)
    b.run()
    a.run()
    b.close()
    a.close()
    for name in ("a", "b"):
        r = json.loads((in_tmp / name / "run.json").read_text())
        assert r["status"] == "complete" and r["state_hash"] == record["state_hash"]
        assert (in_tmp / name / "log.txt").exists()
