#!/usr/bin/env bash
# runs the reduced study's campaigns in the order that lands results soonest, every one
# resumable (run it again after any stop), and writes each campaign's summary into
# prj/gecco2017/results/<campaign>/ as it completes (commit those; never the run folders).
# usage: prj/gecco2017/run_study.sh [--binary BUILD/swarmsim] [--jobs N]
# The order: the calibrated and shipped campaigns' seeds 1-10 first (the default arms of the
# sensitivity study, at its 10 seeds), then the learning alternatives, then seeds 11-30, then
# the alternatives with their own neutral lines (those whose config set exists).
set -euo pipefail
cd "$(dirname "$0")/../.."
binary=build/swarmsim jobs=2
while (($#)); do
  case "$1" in
    --binary) binary=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    *) echo "run_study: unknown argument '$1' (expected --binary PATH or --jobs N)" >&2; exit 2 ;;
  esac
done
campaigns=prj/gecco2017/campaigns
# a campaign's seeds 1-10 alone, as a spec beside it (ignored by git)
first_ten() {
  local staged=$campaigns/.$1-seeds1-10.toml
  sed 's/seeds = { first = 1, last = 30 }/seeds = { first = 1, last = 10 }/' \
    "$campaigns/$1.toml" > "$staged"
  echo "$staged"
}
# runs SPEC and writes the summary of its folder into results/NAME
run() {
  local spec=$1 name=$2
  tools/campaign run "$spec" --binary "$binary" --jobs "$jobs"
  tools/analyze "runs/gecco2017-$name" --out "prj/gecco2017/results/$name" --no-epochs
}
run "$(first_ten calibrated)" calibrated
run "$campaigns/sensitivity-gLearningUpdateValue-consumed.toml" sensitivity-gLearningUpdateValue-consumed
run "$(first_ten shipped)" shipped
for alternative in gLearningValue-step gMultiplierClamp-false gInitialMultiplierDraw-load \
    gLearningSign-gene gInboxKey-sender gEnergyMax-2500; do
  run "$campaigns/sensitivity-$alternative.toml" "sensitivity-$alternative"
done
run "$campaigns/calibrated.toml" calibrated
run "$campaigns/shipped.toml" shipped
for alternative in gEnergyAtLoad-start gEnergyMax-2500-gDeltaEnergy-flows gRobotDiameter-5 \
    gEnergyStepSpeeds-signed gCommunicationCost-every-neighbour; do
  config=$(sed -n 's/^pattern = "\(.*\)\/{environment}.*/\1/p' "$campaigns/sensitivity-$alternative.toml")
  if [[ ! -d "$config" ]]; then
    echo "run_study: $alternative waits for its neutral line ($config is missing:" \
      "prj/gecco2017/sensitivity.py calibrate $alternative)" >&2
    continue
  fi
  run "$campaigns/sensitivity-$alternative.toml" "sensitivity-$alternative"
done
tools/analyze --dependence prj/gecco2017/results --seeds 1-10 --out prj/gecco2017/results/dependence.md
