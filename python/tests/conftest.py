"""Where the tests find the command-line tool, the corpus and the meshes (set by ctest's
python.Module; by hand: SWW_CLI=build/bin/swingwrapper PYTHONPATH=build/python pytest python/tests)."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("SWW_CLI", str(ROOT / "build/bin/swingwrapper"))
CORPUS = pathlib.Path(os.environ.get("SWW_CORPUS_DIR", ROOT / "tests/fuzz_corpus/fuzz_decode_swg"))
ASSETS = pathlib.Path(os.environ.get("SWW_ASSETS_DIR", ROOT / "assets"))
BUNNY = pathlib.Path("/usr/share/glmark2/models/bunny.obj")


def run_cli(*args, check=True):
    """`swingwrapper ARGS`: the finished process (stdout, stderr as text)."""
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture(scope="session")
def cli():
    if not os.path.exists(CLI):
        pytest.skip(f"{CLI}: no command-line tool to compare with (set SWW_CLI)")
    return run_cli
