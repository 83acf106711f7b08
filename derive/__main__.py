"""Command line of the build-time pipeline.

    python -m derive check [--json]     derive, verify against the paper, print the verdicts
    python -m derive generate [--out D] the same, then write every generated file into D

Exit status: 0 when every equation has its expected verdict, 1 when a
derivation disagrees with what the project expects, 2 on bad input (a
printed equation that does not parse, a template that does not render).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .codegen.render import RenderError
from .paper.latex import LatexError

ROOT = Path(__file__).resolve().parents[1]


def _verify():
    from .paper.checks import verdicts
    return verdicts()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check", help="derive and verify; print the verdict table")
    c.add_argument("--json", action="store_true", help="print the verdicts as JSON")
    c.add_argument("--printed", type=Path, help="read the printed equations from this file instead of "
                   "derive/paper/printed_equations.tex")
    g = sub.add_parser("generate", help="derive, verify and write generated/")
    g.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder (default: generated/)")
    args = ap.parse_args(argv)
    try:
        if getattr(args, "printed", None):
            from .paper.transcription import use_printed_file
            use_printed_file(args.printed)
        verdicts = _verify()
        from .paper import report
        if args.command == "check":
            print(report.dumps(verdicts) if args.json else report.table(verdicts), end="\n" if not args.json else "")
        else:
            from .generate import generate
            print(report.table(verdicts))
            written = generate(args.out, verdicts)
            print(f"wrote {len(written)} files under {args.out}")
    except (LatexError, RenderError) as exc:
        print(f"python -m derive: {exc}", file=sys.stderr)
        return 2
    return 0 if all(v.agrees for v in verdicts) else 1


if __name__ == "__main__":
    sys.exit(main())
