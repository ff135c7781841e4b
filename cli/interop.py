"""``fuzzy-diag export`` and ``fuzzy-diag import``: fuzzylite FLL and MATLAB FIS files.

Registered on the main app by :func:`register`. A user's file is never overwritten
without ``--force``; every refusal names the file and the place.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Optional

import typer

import fuzzyspec
from fuzzyspec import interop
from fuzzyspec.output_files import check_target, write_text


class Format(str, Enum):
    fll = "fll"
    fis = "fis"


def read_text(path: Path, bad_input: type[Exception]) -> str:
    if path.exists() and not path.is_file():  # a folder, or a pipe that would block the read for ever
        raise bad_input(f"{path}: not a regular file")
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise bad_input(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise bad_input(f"{path}: cannot read it ({exc})") from None


def register(app: typer.Typer) -> None:
    """Add the ``export`` and ``import`` commands to ``app``."""
    from fuzzy_diag.cli.main import BadInput, friendly, resolve_rule_file

    @app.command("export")
    @friendly
    def export_command(
        file: str = typer.Argument(..., help="Rule file (path or builtin:NAME)."),
        to: Format = typer.Option(..., "--to", help="Target format: fll (fuzzylite) or fis (MATLAB)."),
        out: Optional[Path] = typer.Option(None, "-o", "--out", help="Output file (default: print to standard output)."),
        force: bool = typer.Option(False, "--force", help="Overwrite OUT if it exists."),
    ) -> None:
        """Write a rule file as fuzzylite FLL or MATLAB FIS; refuse, by rule, what the format cannot say."""
        source = resolve_rule_file(file)
        if out is not None:
            check_target(out, force=force, inputs=(source,))
        text = interop.export_text(fuzzyspec.load(source), to.value)
        if out is None:
            typer.echo(text, nl=False)
            return
        typer.echo(f"wrote {write_text(out, text, force=force, inputs=(source,))}", err=True)

    @app.command("import")
    @friendly
    def import_command(
        file: Path = typer.Argument(..., help="A .fll (fuzzylite) or .fis (MATLAB) file."),
        out: Optional[Path] = typer.Option(None, "-o", "--out", help="Rule file to write (default: FILE with .yaml)."),
        force: bool = typer.Option(False, "--force", help="Overwrite OUT if it exists."),
    ) -> None:
        """Read a fuzzylite FLL or MATLAB FIS file into a rule file (YAML)."""
        try:
            kind = interop.format_of(file)
        except ValueError as exc:
            raise BadInput(str(exc)) from None
        target = out or file.with_suffix(".yaml")
        if target.resolve() == file.resolve():
            raise BadInput(f"{target} is the input file; choose another -o")
        check_target(target, force=force, inputs=(file,))
        text = interop.import_text(read_text(file, BadInput), kind, str(file))
        typer.echo(f"wrote {write_text(target, text, force=force, inputs=(file,))}")
