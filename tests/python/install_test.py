"""cmake --install puts the module into a prefix, where it finds its library and plugins."""

import os
import subprocess
import sys

from conftest import BINARY, TINY


def test_installed_module_runs_a_plugin(tmp_path):
    prefix = tmp_path / "prefix"
    done = subprocess.run(["cmake", "--install", str(BINARY.parent), "--prefix", str(prefix)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    site = prefix / "lib" / "python3" / "dist-packages"
    assert any(p.name.startswith("_swarmsim") for p in (site / "swarmsim").iterdir())
    # a fresh interpreter that sees only the prefix, from another folder
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SWARMSIM_PLUGIN_PATH")}
    env["PYTHONPATH"] = str(site)
    code = ("import swarmsim, sys\n"
            "assert swarmsim.__file__.startswith(sys.argv[2]), swarmsim.__file__\n"
            "s = swarmsim.Simulation(sys.argv[1]); s.run()\n"
            "print(s.controller, format(s.state_hash(), '016x'))\n")
    done = subprocess.run([sys.executable, "-c", code, str(TINY), str(site)], capture_output=True,
                          text=True, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    controller, state_hash = done.stdout.split()
    assert controller == "wander"
    # the installed build gives the build's bits
    built = subprocess.run([sys.executable, "-c", code, str(TINY), str(BINARY.parent)],
                           capture_output=True, text=True, cwd=tmp_path,
                           env=dict(env, PYTHONPATH=str(BINARY.parent / "python")))
    assert built.returncode == 0, built.stderr
    assert built.stdout.split()[1] == state_hash
