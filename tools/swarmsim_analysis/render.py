"""Writes table models (tables.py) as Markdown and as LaTeX (booktabs)."""

from .tables import Cell, Table

SIGNIFICANT = 0.05


def format_value(value: float) -> str:
    return f"{value:.3f}"


def format_p(p_value: float) -> str:
    return f"{p_value:.2e}" if p_value < 1e-3 else f"{p_value:.3g}"


class _Notes:
    """Reasons for n/a cells, numbered in order of first use within one table."""

    def __init__(self):
        self.reasons: list[str] = []

    def number(self, reason: str) -> int:
        if reason not in self.reasons:
            self.reasons.append(reason)
        return self.reasons.index(reason) + 1


# the text of one cell, with the format's bold, arrows and escaping
def _cell_text(cell: Cell, notes: _Notes, fmt) -> str:
    if cell.blank:
        return ""
    if cell.label is not None:
        return fmt.escape(cell.label)
    parts = []
    comparison = cell.comparison
    if cell.median is not None:
        parts.append(format_value(cell.median))
        if comparison is not None:
            parts[-1] += " " + fmt.arrow(comparison.arrow)
    elif comparison is not None:
        parts.append(f"{format_value(comparison.median_a)} vs {format_value(comparison.median_b)}")
    if comparison is not None:
        p_text = format_p(comparison.p_value)
        if comparison.p_value < SIGNIFICANT:
            p_text = fmt.bold(p_text)
        detail = f"{p_text} {comparison.test_abbreviation} {fmt.direction(comparison.direction)}"
        if cell.median is None:
            detail += " " + fmt.arrow(comparison.arrow)
        parts.append(detail)
    if cell.unavailable is not None:
        parts.append(f"n/a {fmt.note_mark(notes.number(cell.unavailable))}")
    return fmt.join(parts)


# label cells repeat only when they change
def _label_texts(table: Table, notes: _Notes, fmt) -> list[list[str]]:
    rows, previous = [], None
    for row in table.rows:
        texts = [_cell_text(cell, notes, fmt) for cell in row]
        labels = texts[:table.group_columns - 1]
        shown = list(texts)
        if previous is not None:
            for k in range(len(labels)):
                if labels[:k + 1] == previous[:k + 1]:
                    shown[k] = ""
        previous = labels
        rows.append(shown)
    return rows


class _Markdown:
    @staticmethod
    def escape(text: str) -> str:
        return text.replace("|", "\\|")

    @staticmethod
    def bold(text: str) -> str:
        return f"**{text}**"

    @staticmethod
    def arrow(arrow: str) -> str:
        return arrow

    @staticmethod
    def direction(direction: str) -> str:
        return direction

    @staticmethod
    def note_mark(number: int) -> str:
        return f"[{number}]"

    @staticmethod
    def join(parts: list[str]) -> str:
        return " · ".join(parts)


def table_markdown(table: Table) -> str:
    notes = _Notes()
    rows = _label_texts(table, notes, _Markdown)
    lines = [f"**Table {table.number}. {table.title}.** {table.caption}", "",
             "| " + " | ".join(_Markdown.escape(h) for h in table.header) + " |",
             "|" + "|".join(":--" if i < table.group_columns else "--:"
                            for i in range(len(table.header))) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    if notes.reasons:
        lines += ["", "n/a: " + "; ".join(f"[{i}] {reason}"
                                          for i, reason in enumerate(notes.reasons, start=1))]
    return "\n".join(lines) + "\n"


LATEX_SPECIALS = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                  "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
                  "^": r"\textasciicircum{}", "−": "$-$", "–": "--", "×": r"$\times$",
                  "≥": r"$\geq$", "≤": r"$\leq$", "↑": r"$\uparrow$", "↓": r"$\downarrow$",
                  "↔": r"$\leftrightarrow$", "<": "$<$", ">": "$>$"}


class _Latex:
    @staticmethod
    def escape(text: str) -> str:
        return "".join(LATEX_SPECIALS.get(char, char) for char in text)

    @staticmethod
    def bold(text: str) -> str:
        return rf"\textbf{{{text}}}"

    @staticmethod
    def arrow(arrow: str) -> str:
        if arrow == "↔":
            return r"$\leftrightarrow$"
        symbol = r"\uparrow" if arrow[0] == "↑" else r"\downarrow"
        return "$" + symbol * len(arrow) + "$"

    @staticmethod
    def direction(direction: str) -> str:
        return f"${direction}$"

    @staticmethod
    def note_mark(number: int) -> str:
        return rf"\textsuperscript{{{number}}}"

    @staticmethod
    def join(parts: list[str]) -> str:
        if len(parts) == 1:
            return parts[0]
        return r"\shortstack{" + r"\\ ".join(parts) + "}"


# a table float; needs \usepackage{booktabs}
def table_latex(table: Table) -> str:
    notes = _Notes()
    rows = _label_texts(table, notes, _Latex)
    columns = "l" * table.group_columns + "c" * (len(table.header) - table.group_columns)
    lines = [r"\begin{table}[htbp]", r"\centering", r"\scriptsize",
             rf"\caption{{{_Latex.escape(table.title + '. ' + table.caption)}}}",
             rf"\label{{tab:{table.slug}}}", rf"\begin{{tabular}}{{{columns}}}", r"\toprule",
             " & ".join(_Latex.escape(h) for h in table.header) + r" \\", r"\midrule"]
    for k, row in enumerate(rows):
        if k > 0 and row[0] != "":
            lines.append(r"\midrule")
        lines.append(" & ".join(row) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    if notes.reasons:
        lines.append(r"\par\smallskip n/a: " + "; ".join(
            rf"\textsuperscript{{{i}}}{_Latex.escape(reason)}"
            for i, reason in enumerate(notes.reasons, start=1)))
    lines.append(r"\end{table}")
    return "\n".join(lines) + "\n"


# a document that compiles on its own and shows every table
def tables_document(tables: list[Table]) -> str:
    body = "\n".join(table_latex(table) for table in tables)
    return ("\\documentclass{article}\n\\usepackage[margin=1.5cm,landscape]{geometry}\n"
            "\\usepackage{booktabs}\n\\begin{document}\n" + body + "\\end{document}\n")
