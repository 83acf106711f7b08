"""The installed runtime stands on its own: no SymPy, no derive/."""
import subprocess
import sys

from conftest import ROOT


def test_runtime_never_imports_sympy(tmp_path):
    code = ("import sys, twst, twst.cli; import numpy as np; "
            "twst.TWST6.frf(np.array([180,9,40,120,3e4,4e4,2e5,1500,1800,1.0,0.6,0.55]), [1.0]); "
            "assert 'sympy' not in sys.modules and 'derive' not in sys.modules, 'sympy imported'")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_runtime_sources_do_not_mention_sympy():
    for path in (ROOT / "twst").rglob("*.py"):
        assert "import sympy" not in path.read_text() and "from sympy" not in path.read_text(), path
