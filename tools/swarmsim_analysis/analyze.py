"""tools/analyze: a campaign folder in; results.csv, epochs.csv, tables, figures, report.md out."""

import argparse
import csv
from pathlib import Path
import sys

import pandas as pd

from .campaign import Campaign, load_campaign
from .figures import all_figures
from .logs import EPOCH_COLUMNS, InputError
from .render import table_latex, table_markdown, tables_document
from .report import report_markdown
from .tables import all_tables

RESULT_COLUMNS = ("experiment", "environment", "season_length", "variant", "seed", "status",
                  "end_total_token_ratio", "excluded")
FACTOR_COLUMNS = ("experiment", "environment", "season_length", "variant", "seed")
COMPARISON_COLUMNS = ("table", "group", "a", "b", "n_a", "n_b", "median_a", "median_b", "test",
                      "statistic", "p_value", "direction", "vargha_delaney_a", "magnitude",
                      "arrow", "note")


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        prog="analyze", description="Statistics, tables, figures and a report for a swarmsim "
        "campaign folder (<campaign>/<experiment>/seed-<n>/).")
    parser.add_argument("campaign", type=Path, help="the campaign folder")
    parser.add_argument("--out", type=Path, default=None,
                        help="output folder (default: CAMPAIGN/analysis)")
    return parser.parse_args(argv)


def main(argv=None) -> int:
    arguments = parse_arguments(argv)
    out_dir = arguments.out or arguments.campaign / "analysis"
    try:
        campaign = load_campaign(arguments.campaign, skip=[out_dir])
        written = analyze(campaign, out_dir)
    except InputError as error:
        print(f"analyze: error: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"analyze: error: cannot write the output: {error}", file=sys.stderr)
        return 2
    used = sum(run.included for run in campaign.runs)
    print(f"analyze: {used} of {len(campaign.runs)} runs used; "
          f"{len(written)} files in {out_dir}; report: {out_dir / 'report.md'}")
    return 0


# every output file of the analysis; returns their paths
def analyze(campaign: Campaign, out_dir: Path) -> list[Path]:
    (out_dir / "tables").mkdir(parents=True, exist_ok=True)
    (out_dir / "figures").mkdir(parents=True, exist_ok=True)
    written = [write_results(campaign, out_dir / "results.csv"),
               write_epochs(campaign, out_dir / "epochs.csv")]
    # the four tables, in both formats, and every comparison behind them
    tables = all_tables(campaign)
    for table in tables:
        for suffix, text in ((".md", table_markdown(table)), (".tex", table_latex(table))):
            path = out_dir / "tables" / f"{table.slug}{suffix}"
            path.write_text(text, encoding="utf-8")
            written.append(path)
    (out_dir / "tables" / "tables.tex").write_text(tables_document(tables), encoding="utf-8")
    written.append(out_dir / "tables" / "tables.tex")
    written.append(write_comparisons(tables, out_dir / "comparisons.csv"))
    figures = all_figures(campaign, out_dir / "figures")
    written += figures
    report = out_dir / "report.md"
    report.write_text(report_markdown(campaign, tables, figures, out_dir), encoding="utf-8")
    return written + [report]


# one row per run folder, used or not
def write_results(campaign: Campaign, path: Path) -> Path:
    with path.open("w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(RESULT_COLUMNS)
        for name in campaign.experiments():
            for run in campaign.runs_of(name):
                factors = run.factors
                writer.writerow([
                    run.experiment, factors.environment if factors else "",
                    factors.season_length if factors else "", factors.variant if factors else "",
                    run.seed, run.status,
                    "" if run.end_value is None else repr(float(run.end_value)),
                    run.exclusion or ""])
    return path


# every epoch row of every used run, with the factor columns in front
def write_epochs(campaign: Campaign, path: Path) -> Path:
    frames = []
    for name in campaign.experiments():
        for run in campaign.runs_of(name):
            if not run.included:
                continue
            factors = run.factors
            frame = run.epochs.copy()
            frame.insert(0, "seed", run.seed)
            frame.insert(0, "variant", factors.variant if factors else "")
            frame.insert(0, "season_length", factors.season_length if factors else "")
            frame.insert(0, "environment", factors.environment if factors else "")
            frame.insert(0, "experiment", run.experiment)
            frames.append(frame)
    if frames:
        epochs = pd.concat(frames, ignore_index=True, sort=False)
    else:
        epochs = pd.DataFrame(columns=list(FACTOR_COLUMNS) + list(EPOCH_COLUMNS))
    # integral columns print without a decimal point; undefined cells stay empty
    for column in epochs.columns[len(FACTOR_COLUMNS):]:
        values = epochs[column]
        if values.notna().all() and (values == values.round()).all():
            epochs[column] = values.astype("int64")
    epochs.to_csv(path, index=False, float_format="%.10g")
    return path


def write_comparisons(tables, path: Path) -> Path:
    with path.open("w", newline="", encoding="utf-8") as file:
        writer = csv.DictWriter(file, fieldnames=COMPARISON_COLUMNS)
        writer.writeheader()
        for table in tables:
            for record in table.comparisons:
                writer.writerow(record)
    return path


if __name__ == "__main__":
    sys.exit(main())
