"""tools/analyze: a campaign folder in; results.csv, epochs.csv, tables, figures, report.md out.

`tools/analyze --dependence FOLDER` instead builds the Markdown table of Table 1's arrows
per results folder under FOLDER (dependence.py), from their results.csv alone.
"""

import argparse
import csv
import io
from pathlib import Path
import sys

import pandas as pd

from tool_exit import UsageError, one_line, one_line_parser, run_tool, write_text_atomically

from .campaign import Campaign, load_campaign
from .figures import all_figures
from .logs import EPOCH_COLUMNS, InputError
from .render import table_latex, table_markdown, tables_document
from .report import report_markdown
from .tables import all_tables

COMPARISON_COLUMNS = ("table", "group", "a", "b", "n_a", "n_b", "median_a", "median_b", "test",
                      "statistic", "p_value", "direction", "vargha_delaney_a", "magnitude",
                      "arrow", "note")
# run.json fields besides results that describe the run itself (not when or where it ran)
RUN_FIELDS = ("iterations", "robots", "state_hash")
END_VALUE = "end_total_token_ratio"
# the other reading of the paper's end value: the ratio of the last complete season
SEASON_END_VALUE = "season_end_token_ratio"


def parse_arguments(argv):
    parser = one_line_parser(argparse.ArgumentParser)(
        prog="analyze", description="Statistics, tables, figures and a report for a swarmsim "
        "campaign folder (<campaign>/<experiment>/seed-<n>/); or, with --dependence, the "
        "table of Table 1's arrows over several results folders.")
    parser.add_argument("campaign", type=Path, help="the campaign folder (with --dependence: "
                        "the folder holding one results folder per choice, each with its "
                        "results.csv)")
    parser.add_argument("--out", type=Path, default=None,
                        help="output folder (default: CAMPAIGN/analysis); with --dependence: "
                        "a Markdown file (default: standard output)")
    parser.add_argument("--no-epochs", action="store_true",
                        help="do not write the long epochs.csv (e.g. for a summary committed "
                        "to the repository: it is every epoch row of every run)")
    parser.add_argument("--dependence", action="store_true",
                        help="print the Markdown table: one row per results folder, Table 1's "
                        "arrows (IL, EVO, EVO+IL against Baseline) in the 9 cells")
    parser.add_argument("--end-value", default=END_VALUE, choices=(END_VALUE, SEASON_END_VALUE),
                        help="with --dependence: the results.csv column compared (default "
                        f"{END_VALUE}, the final gEndWindow iterations; {SEASON_END_VALUE}: "
                        "the last complete season)")
    parser.add_argument("--seeds", default=None, metavar="FIRST-LAST",
                        help="with --dependence: only these seeds of every folder (e.g. 1-10, "
                        "to set a 30-seed campaign beside 10-seed ones)")
    arguments = parser.parse_args(argv)
    if not arguments.dependence and (arguments.seeds is not None
                                     or arguments.end_value != END_VALUE):
        raise UsageError("--seeds and --end-value go with --dependence")
    if arguments.seeds is not None:
        first, dash, last = arguments.seeds.partition("-")
        if not (dash and first.isdigit() and last.isdigit() and int(first) <= int(last)):
            raise UsageError(f"--seeds: expected FIRST-LAST with FIRST <= LAST, got "
                             f"{one_line(arguments.seeds)}")
        arguments.seeds = (int(first), int(last))
    return arguments


def main(argv=None) -> int:
    return run_tool("analyze", _main, (InputError, UsageError), argv)


def _main(argv) -> int:
    arguments = parse_arguments(argv)
    if arguments.dependence:
        from .dependence import dependence_markdown

        text = dependence_markdown(arguments.campaign, arguments.end_value, arguments.seeds)
        if arguments.out is None:
            sys.stdout.write(text)
        else:
            write_text_atomically(arguments.out, text)
            print(f"analyze: wrote {arguments.out}")
        return 0
    out_dir = arguments.out or arguments.campaign / "analysis"
    campaign = load_campaign(arguments.campaign, skip=[out_dir])
    try:
        written = analyze(campaign, out_dir, epochs=not arguments.no_epochs)
    except OSError as error:
        raise InputError(f"cannot write the output in {out_dir}: {error}") from None
    used = sum(run.included for run in campaign.runs)
    print(f"analyze: {used} of {len(campaign.runs)} runs used; "
          f"{len(written)} files in {out_dir}; report: {out_dir / 'report.md'}")
    return 0


# every output file of the analysis; returns their paths
def analyze(campaign: Campaign, out_dir: Path, epochs: bool = True) -> list[Path]:
    (out_dir / "tables").mkdir(parents=True, exist_ok=True)
    (out_dir / "figures").mkdir(parents=True, exist_ok=True)
    written = [write_results(campaign, out_dir / "results.csv")]
    if epochs:
        written.append(write_epochs(campaign, out_dir / "epochs.csv"))
    # the tables, in both formats, and every comparison behind them
    tables = all_tables(campaign)
    for table in tables:
        for suffix, text in ((".md", table_markdown(table)), (".tex", table_latex(table))):
            path = out_dir / "tables" / f"{table.slug}{suffix}"
            write_text_atomically(path, text)
            written.append(path)
    write_text_atomically(out_dir / "tables" / "tables.tex", tables_document(tables))
    written.append(out_dir / "tables" / "tables.tex")
    written.append(write_comparisons(tables, out_dir / "comparisons.csv"))
    if campaign.design.gecco_roles() is not None:
        # Table 1 as data, from results.csv (as tools/analyze --dependence reads it)
        from .dependence import table1_columns, table1_rows

        rows = table1_rows(out_dir / "results.csv")
        written.append(_write_csv(out_dir / "table1.csv", table1_columns(rows), rows))
    figures = all_figures(campaign, out_dir / "figures")
    written += figures
    report = out_dir / "report.md"
    write_text_atomically(report, report_markdown(campaign, tables, figures, out_dir))
    return written + [report]


# results.csv's columns: experiment, the design's factors, seed, then what the runs say
def result_columns(campaign: Campaign) -> list[str]:
    results = sorted({key for run in campaign.runs for key in run.info.get("results", {})}
                     - {END_VALUE})
    return (["experiment"] + campaign.design.names
            + ["seed", "status", "excluded", END_VALUE, SEASON_END_VALUE] + results + [f for f in RUN_FIELDS if any(f in run.info for run in campaign.runs)])


# one row per run folder, used or not; no path, time or host, so the same runs give the
# same bytes
def result_rows(campaign: Campaign) -> list[dict]:
    rows = []
    for name in campaign.experiments():
        for run in campaign.runs_of(name):
            row = {"experiment": run.experiment, "seed": run.seed, "status": run.status,
                   "excluded": run.exclusion or "", **run.levels}
            results = run.info.get("results", {})
            row.update({key: value for key, value in results.items()})
            row[END_VALUE] = run.end_value if run.included else results.get(END_VALUE)
            row[SEASON_END_VALUE] = run.season_end_value if run.included else None
            row.update({f: run.info[f] for f in RUN_FIELDS if f in run.info})
            rows.append(row)
    return rows


def write_results(campaign: Campaign, path: Path) -> Path:
    return _write_csv(path, result_columns(campaign), result_rows(campaign))


def _cell(value) -> str:
    if value is None or (isinstance(value, float) and value != value):
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _write_csv(path: Path, columns, rows) -> Path:
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([_cell(row.get(column)) for column in columns])
    write_text_atomically(path, text.getvalue())
    return path


# every epoch row of every used run, with the factor columns in front (a factor named like
# an epoch column, such as a spec's `season`, is written factor_<name>)
def write_epochs(campaign: Campaign, path: Path) -> Path:
    factor_columns = ["experiment"] + [f"factor_{n}" if n in EPOCH_COLUMNS else n
                                       for n in campaign.design.names] + ["seed"]
    levels_of = dict(zip(factor_columns[1:-1], campaign.design.names))
    frames = []
    for name in campaign.experiments():
        for run in campaign.runs_of(name):
            if not run.included:
                continue
            frame = run.epochs.copy()
            for k, column in enumerate(factor_columns):
                value = {"experiment": run.experiment, "seed": run.seed}.get(
                    column, run.levels.get(levels_of.get(column), ""))
                frame.insert(k, column, value)
            frames.append(frame)
    if frames:
        epochs = pd.concat(frames, ignore_index=True, sort=False)
    else:
        epochs = pd.DataFrame(columns=factor_columns + list(EPOCH_COLUMNS))
    # integral columns print without a decimal point; undefined cells stay empty
    for column in epochs.columns[len(factor_columns):]:
        values = epochs[column]
        if values.notna().all() and (values == values.round()).all():
            epochs[column] = values.astype("int64")
    write_text_atomically(path, epochs.to_csv(index=False, float_format="%.10g",
                                              lineterminator="\n"))
    return path


def write_comparisons(tables, path: Path) -> Path:
    return _write_csv(path, COMPARISON_COLUMNS,
                      [record for table in tables for record in table.comparisons])


if __name__ == "__main__":
    sys.exit(main())
