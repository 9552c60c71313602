#!/usr/bin/env bash
# run.sh BUILD_DIR — the out-of-tree plugin workflow, end to end:
#   install swarmsim from BUILD_DIR into a temporary prefix, build prj/template against that
#   installation with find_package(swarmsim), then run its seeker plugin for 200 iterations
#   with the installed binary and with BUILD_DIR/swarmsim, both via SWARMSIM_PLUGIN_PATH.
# Exits non-zero (with the failing step's output) on any failure.
set -euo pipefail

if [[ $# -ne 1 || ! -x "$1/swarmsim" ]]; then
  echo "usage: $0 BUILD_DIR (a built swarmsim tree holding BUILD_DIR/swarmsim)" >&2
  exit 2
fi
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
template="$source_dir/prj/template"
work=$(mktemp -d "${TMPDIR:-/tmp}/swarmsim_template.XXXXXX")
trap 'rm -rf "$work"' EXIT

# runs a step quietly; on failure prints what it said and stops
step() {
  local name=$1
  shift
  if ! "$@" >"$work/$name.log" 2>&1; then
    echo "template_project: step '$name' failed: $*" >&2
    cat "$work/$name.log" >&2
    exit 1
  fi
}

# a run must be complete, 200 iterations long, and carry the plugin's result
check_run() {
  local run=$1
  for want in '"status": "complete"' '"iterations_done": 200' '"seekerTokensCollected"'; do
    if ! grep -q "$want" "$run/run.json"; then
      echo "template_project: $run/run.json lacks $want" >&2
      cat "$run/run.json" >&2
      exit 1
    fi
  done
}

# install, then build the template out of tree against the installation
step install cmake --install "$build_dir" --prefix "$work/prefix"
generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi
step configure cmake -S "$template" -B "$work/build" "${generator[@]}" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release
step build cmake --build "$work/build"
[[ -f "$work/build/plugins/seeker.so" ]] || { echo "template_project: no seeker.so" >&2; exit 1; }

# the plugin is found through SWARMSIM_PLUGIN_PATH and declares its keys
export SWARMSIM_PLUGIN_PATH="$work/build/plugins"
step query "$work/prefix/bin/swarmsim" --query seeker
grep -q gSeekerCruiseTurnDeg "$work/query.log" || { cat "$work/query.log" >&2; exit 1; }

# 200 iterations with the installed binary, then with the build-tree binary
step run_installed "$work/prefix/bin/swarmsim" -l "$template/seeker.properties" \
  --iterations 200 --out "$work/run_installed" --quiet
check_run "$work/run_installed"
step run_built "$build_dir/swarmsim" -l "$template/seeker.properties" \
  --iterations 200 --out "$work/run_built" --quiet
check_run "$work/run_built"

# both binaries ran the same simulation
hash_of() { grep -o '"state_hash": "[^"]*"' "$1/run.json"; }
installed_hash=$(hash_of "$work/run_installed" || true)
if [[ -z "$installed_hash" || "$installed_hash" != "$(hash_of "$work/run_built" || true)" ]]; then
  echo "template_project: installed and built binaries disagree on the state hash" >&2
  exit 1
fi
echo "template_project: ok"
