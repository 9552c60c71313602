"""The exit contract shared by tools/campaign, tools/analyze and tools/calibrate.

Exit codes: 0 done, 2 bad input (one line on stderr naming what and where), 1 an internal
error (one line), 130 when interrupted by SIGINT or SIGTERM, as swarmsim itself.
tools/campaign adds its own: 1 some run failed, 3 the campaign is busy.
"""

import os
import signal
import sys

EXIT_OK, EXIT_INTERNAL, EXIT_BAD_INPUT = 0, 1, 2
# SIGINT or SIGTERM, either one: the README's one promise for every command
EXIT_INTERRUPTED = 130


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived; a BaseException so that no `except Exception` swallows it."""

    def __init__(self, signal_number: int):
        super().__init__(signal.Signals(signal_number).name)
        self.signal_number = signal_number


def one_line(text) -> str:
    """User text made safe for one terminal line: printable ASCII as is, the rest escaped."""
    out = []
    for char in str(text):
        code = ord(char)
        if char == "\n":
            out.append("\\n")
        elif char == "\r":
            out.append("\\r")
        elif char == "\t":
            out.append("\\t")
        elif code < 0x20 or code == 0x7F:
            out.append(f"\\x{code:02x}")
        else:
            out.append(char)  # printable, including non-ASCII letters (δE, ×)
    return "".join(out)


def _raise_interrupted(signal_number, _frame):
    raise Interrupted(signal_number)


class early_interrupts:
    """Around a tool's own imports (before run_tool installs its handlers): SIGINT or SIGTERM
    while the tool is still loading exits 130 with the same one line, not a traceback or a
    death by the signal. `with early_interrupts("calibrate"): from ... import main`."""

    def __init__(self, name: str):
        self.name = name

    def __enter__(self):
        for signal_number in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signal_number, _raise_interrupted)
        return self

    def __exit__(self, kind, value, _traceback):
        if kind is not None and issubclass(kind, Interrupted):
            print(f"{self.name}: interrupted by {value}", file=sys.stderr)
            sys.exit(EXIT_INTERRUPTED)
        return False


def run_tool(name: str, main, bad_input: tuple, argv=None, error_prefix="error: ") -> int:
    """Calls main(argv) under the contract: BAD_INPUT exceptions are exit 2, anything else
    unexpected is exit 1, SIGINT/SIGTERM are 130; each with one stderr line."""
    previous = {s: signal.signal(s, _raise_interrupted) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        return main(argv)
    except bad_input as error:
        print(f"{name}: {error_prefix}{one_line(error)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Interrupted as interruption:
        print(f"{name}: interrupted by {interruption}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        # the reader of our output went away (e.g. `| head`): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except Exception as error:  # noqa: BLE001 - the contract: one line, exit 1
        print(f"{name}: internal error: {type(error).__name__}: {one_line(error)}",
              file=sys.stderr)
        return EXIT_INTERNAL
    finally:
        for signal_number, handler in previous.items():
            signal.signal(signal_number, handler)


def write_text_atomically(path, text: str) -> None:
    """Writes text to a temporary file beside path, fsyncs it and renames it into place."""
    from pathlib import Path

    path = Path(path)
    temporary = path.with_name(f".{path.name}.tmp.{os.getpid()}")
    try:
        with open(temporary, "w", encoding="utf-8", newline="") as out:
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        os.replace(temporary, path)
    finally:
        if temporary.exists():
            temporary.unlink()


class UsageError(Exception):
    """A bad command line (exit 2)."""


def one_line_parser(parser_class):
    """An argparse parser class whose usage errors raise UsageError (one line, exit 2 through
    run_tool) instead of printing the usage block; --help still prints it all."""

    class OneLineParser(parser_class):
        def error(self, message):
            raise UsageError(f"{message} (see --help)")

    return OneLineParser
