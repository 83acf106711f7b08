"""twst check: the verdict for each of the paper's eqs. (1)-(31)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from ..core import description
from .common import UsageError


def _source_checkout() -> Path | None:
    """A twst source tree to re-derive from: $TWST_SOURCE (which must be one),
    or the current folder."""
    given = os.environ.get("TWST_SOURCE")
    if given and not (Path(given) / "derive" / "__main__.py").is_file():
        raise UsageError(f"TWST_SOURCE={given}: not a twst source checkout (no derive/__main__.py)")
    for candidate in (given, os.getcwd()):
        if candidate and (Path(candidate) / "derive" / "__main__.py").is_file():
            return Path(candidate)
    return None


def _have_build_tools() -> bool:
    import importlib.util
    return all(importlib.util.find_spec(m) is not None for m in ("sympy", "jinja2", "casadi"))


def run(args) -> int:
    src = None if args.recorded else _source_checkout()
    if src is not None and _have_build_tools():
        cmd = [sys.executable, "-m", "derive", "check"] + (["--json"] if args.json else [])
        return subprocess.run(cmd, cwd=src).returncode
    if args.derive:
        raise UsageError("--derive needs a twst source checkout (run from it or set TWST_SOURCE) "
                         "with the build requirements (pip install -r requirements/derive.txt)")
    record = description.verification()
    if args.json:
        print(json.dumps({"equations": record["equations"]}, indent=2, ensure_ascii=False))
    else:
        print(f"verdicts recorded by `make derive` (source hash {record['source_hash']}); "
              "run from a source checkout to re-derive")
        for e in record["equations"]:
            detail = e["detail"] if len(e["detail"]) <= 110 else e["detail"][:107] + "..."
            print(f"({e['id']:>2})  {e['status']:<13} {detail}")
    return 1 if record.get("mismatches") else 0


def add(sub) -> None:
    c = sub.add_parser("check", help="verify the derived equations against the paper's eqs. (1)-(31)")
    c.add_argument("--json", action="store_true", help="print {\"equations\": [{id, status, detail}, ...]}")
    g = c.add_mutually_exclusive_group()
    g.add_argument("--derive", action="store_true", help="insist on re-deriving (needs a source checkout)")
    g.add_argument("--recorded", action="store_true", help="print the verdicts recorded at build time")
    c.set_defaults(func=run)
