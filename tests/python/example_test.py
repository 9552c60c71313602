"""prj/python/: the evolution example and the reset/step wrapper run as documented."""

import subprocess
import sys

import numpy as np
import swarmsim

from conftest import ROOT, WANDER

sys.path.insert(0, str(ROOT / "prj" / "python"))
import evolve_avoider  # noqa: E402
import gym_style  # noqa: E402


def test_evolution_prints_each_generation_and_plots(in_tmp, capsys):
    assert evolve_avoider.main(["--generations", "2", "--lam", "2", "--robots", "8", "--steps",
                                "60", "--plot", "fit.png"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [l.split(":")[0] for l in lines[:2]] == ["generation   1/2", "generation   2/2"]
    png = (in_tmp / "fit.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 1000
    assert np.load(in_tmp / "fit.npy").shape == (18,)


def test_the_fitness_is_worked_by_hand(in_tmp):
    # a policy of zeros stands still: moved 0, fitness 0; full speed ahead (bias 3 on the
    # translation, tanh(3) = 0.995) on an open arena scores close to the moved fraction
    args = type("A", (), {"steps": 30, "robots": 4})()
    assert evolve_avoider.evaluate(np.zeros(18), args, seed=1) == 0.0
    forward = np.zeros(18)
    forward[8] = 3.0
    assert 0.3 < evolve_avoider.evaluate(forward, args, seed=1) <= 0.995


def test_bad_arguments_exit_2(in_tmp):
    done = subprocess.run([sys.executable, str(ROOT / "prj" / "python" / "evolve_avoider.py"),
                           "--lam", "0"], capture_output=True, text=True)
    assert done.returncode == 2 and "--lam must be at least 1" in done.stderr


def test_reset_step_loop(in_tmp):
    env = gym_style.SwarmEnv(WANDER, robots=6, max_steps=20)
    obs, info = env.reset(seed=2)
    assert obs.shape == (6, 8, 2) and info["iteration"] == 1
    steps = 0
    while True:
        obs, rewards, terminated, truncated, info = env.step(np.tile([2.0, 5.0], (6, 1)))
        steps += 1
        assert rewards.shape == (6,)
        if terminated or truncated:
            break
    assert steps == 19 and info["iteration"] == 20
    np.testing.assert_array_equal(env.sim.robots.rotation, [5.0] * 6)
    # the same seed, the same actions: the same world
    first = env.sim.state_hash()
    env.reset(seed=2)
    for _ in range(19):
        env.step(np.tile([2.0, 5.0], (6, 1)))
    assert env.sim.state_hash() == first
    env.close()
