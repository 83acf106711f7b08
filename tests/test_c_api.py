"""The generated C as another tool links it: tests/c/test_api.c compiled with
the library under AddressSanitizer and UBSan, and linked through the
pkg-config file that `make build` writes."""
import os
import shutil
import subprocess

import pytest

from conftest import ROOT

CC = shutil.which("cc") or shutil.which("gcc")
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]


def _run(exe, **env):
    r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120, env=dict(os.environ, **env))
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip().endswith(" 0 failed"), r.stdout
    return r.stdout


def test_c_caller_under_sanitizers(tmp_path):
    exe = tmp_path / "test_api"
    subprocess.run([CC, *STRICT, "-g", "-O1", "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                    "-fno-omit-frame-pointer", f"-I{ROOT / 'generated' / 'c'}", str(ROOT / "tests" / "c" / "test_api.c"),
                    str(ROOT / "generated" / "c" / "twst.c"), "-lm", "-o", str(exe)], check=True)
    out = _run(exe, ASAN_OPTIONS="detect_leaks=1:abort_on_error=1", UBSAN_OPTIONS="print_stacktrace=1")
    assert int(out.split()[-4]) >= 40  # "N passed, 0 failed"


def test_link_with_one_line_from_pkg_config(tmp_path):
    pc = ROOT / "build" / "twst.pc"
    if not pc.exists():
        pytest.fail("build/twst.pc missing: run `make build` (make test does)")
    if not shutil.which("pkg-config"):
        # read the two lines pkg-config would print
        text = pc.read_text()
        prefix = text.split("prefix=")[1].split("\n")[0]
        flags = [f"-I{prefix}/include", f"-L{prefix}", "-ltwst", "-lm"]
    else:
        flags = subprocess.run(["pkg-config", "--cflags", "--libs", str(pc)], capture_output=True, text=True,
                               check=True).stdout.split()
    exe = tmp_path / "linked"
    subprocess.run([CC, *STRICT, str(ROOT / "tests" / "c" / "test_api.c"), *flags, "-o", str(exe)], check=True)
    _run(exe, LD_LIBRARY_PATH=str(ROOT / "build"))


def test_readme_c_caller_compiles_and_runs(tmp_path):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    code = text.split("```c\n", 1)[1].split("```", 1)[0]
    src = tmp_path / "caller.c"
    src.write_text(code)
    exe = tmp_path / "caller"
    subprocess.run([CC, *STRICT, f"-I{ROOT / 'build' / 'include'}", str(src), str(ROOT / "build" / "libtwst.a"),
                    "-lm", "-o", str(exe)], check=True)
    r = subprocess.run([str(exe)], capture_output=True, text=True, check=True)
    assert "body heave per unit rear-left bump" in r.stdout
