"""The install rules: `cmake --install` into a scratch prefix puts the package under
PREFIX/lib/python3.X/dist-packages, and /usr/bin/python3 imports it from there (with
PYTHONPATH, as docs/python.md says for a non-system prefix) and compiles a spec."""

import os
import subprocess
import sys

import pytest

BUILD = os.environ.get("TLTL_BUILD_DIR")
CMAKE = os.environ.get("TLTL_CMAKE", "cmake")


@pytest.mark.skipif(not BUILD, reason="run from ctest (TLTL_BUILD_DIR names the build)")
def test_install_into_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([CMAKE, "--install", BUILD, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / \
        "dist-packages"
    assert (site / "tltl" / "__init__.py").is_file()
    code = ("import sys, numpy as np, tltl; assert tltl.__file__.startswith(sys.argv[1]); "
            "s = tltl.compile('state x\\nformula f = G (x < 1)\\n', cache_dir=sys.argv[2]); "
            "print(s.f(np.zeros((3, 1))))")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", code, str(site), str(tmp_path / "cache")],
                         env=env, capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "1.0"
