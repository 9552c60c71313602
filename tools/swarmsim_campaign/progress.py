"""The one-line progress display: runs done/total, robot-steps/s, ETA.

Drawn (with carriage returns) only when the stream is a terminal; messages
such as failures are printed in full either way.
"""

from __future__ import annotations

import sys
import time

REDRAW_SECONDS = 0.5


def format_duration(seconds: float) -> str:
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    minutes, seconds = divmod(rest, 60)
    if hours:
        return f"{hours}h{minutes:02d}m"
    if minutes:
        return f"{minutes}m{seconds:02d}s"
    return f"{seconds}s"


def format_rate(per_second: float) -> str:
    for threshold, suffix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if per_second >= threshold:
            return f"{per_second / threshold:.3g}{suffix}"
    return f"{per_second:.0f}"


class ProgressLine:
    def __init__(self, stream=None, on_terminal: bool | None = None):
        self.stream = stream if stream is not None else sys.stderr
        self.on_terminal = self.stream.isatty() if on_terminal is None else on_terminal
        self.done = self.total = self.failed = self.finished_now = 0
        self.robot_steps = 0
        self.started = time.monotonic()
        self.last_drawn = 0.0
        self.line_width = 0

    def start(self, done: int, total: int) -> None:
        self.done, self.total = done, total
        self.started = time.monotonic()

    def run_finished(self, ok: bool, robot_steps: int) -> None:
        self.finished_now += 1
        if ok:
            self.done += 1
            self.robot_steps += robot_steps
        else:
            self.failed += 1

    def text(self, running: int, remaining: int) -> str:
        """e.g. `runs 12/144 done, 2 running, 1 failed | 3.1M robot-steps/s | ETA 4m10s`."""
        elapsed = max(time.monotonic() - self.started, 1e-9)
        parts = [f"runs {self.done}/{self.total} done, {running} running"]
        if self.failed:
            parts[0] += f", {self.failed} failed"
        if self.robot_steps:
            parts.append(f"{format_rate(self.robot_steps / elapsed)} robot-steps/s")
        if self.finished_now:
            parts.append(f"ETA {format_duration(elapsed / self.finished_now * remaining)}")
        return " | ".join(parts)

    def update(self, running: int, remaining: int) -> None:
        now = time.monotonic()
        if not self.on_terminal or now - self.last_drawn < REDRAW_SECONDS:
            return
        self.last_drawn = now
        self._draw(self.text(running, remaining))

    def message(self, text: str) -> None:
        self._clear()
        print(text, file=self.stream, flush=True)

    def finish(self) -> None:
        self._clear()

    def _draw(self, text: str) -> None:
        padding = " " * max(0, self.line_width - len(text))
        self.stream.write("\r" + text + padding)
        self.stream.flush()
        self.line_width = len(text)

    def _clear(self) -> None:
        if self.on_terminal and self.line_width:
            self.stream.write("\r" + " " * self.line_width + "\r")
            self.stream.flush()
            self.line_width = 0
