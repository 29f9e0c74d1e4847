"""The PEP 517 backend of `pip install .` (pyproject.toml): configures the project with CMake
and Ninja in <checkout>/build-python, builds the module target (sww_python) there, and writes a
wheel of python/swingwrapper/ with the built extension.

The build folder sits beside build/ at the same depth, and CCACHE_BASEDIR is the checkout (as
scripts/test.sh sets it), so that ccache sees the same relative command lines as the main
build's and the core's objects it already compiled are cache hits. Set SWW_PYTHON_BUILD_DIR to
build elsewhere, SWW_PYTHON_CMAKE_ARGS to pass more arguments to CMake.

Hooks: build_wheel, build_editable (a .pth to the build folder's package: rebuild with pip
after editing), build_sdist (the files git tracks), and their get_requires_* (nothing).
"""

import base64
import csv
import hashlib
import io
import os
import re
import shlex
import subprocess
import sys
import sysconfig
import tarfile
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAME = "swingwrapper"


def _version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(\s*SwingWrapper\s+VERSION\s+([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(SwingWrapper VERSION x.y.z)")
    return m.group(1)


def _tag():
    """The wheel's tag of this interpreter: cp311-cp311-linux_x86_64."""
    impl = f"cp{sys.version_info.major}{sys.version_info.minor}"
    abi = impl + getattr(sys, "abiflags", "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{impl}-{abi}-{platform}"


def _build_dir():
    return os.environ.get("SWW_PYTHON_BUILD_DIR") or os.path.join(ROOT, "build-python")


def _build():
    """Configures and builds the module; the folder holding the built package."""
    build = _build_dir()
    env = dict(os.environ)
    env.setdefault("CCACHE_BASEDIR", ROOT)
    configure = [
        "cmake", "-S", ROOT, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
        "-DSWW_BUILD_PYTHON=ON", "-DSWW_BUILD_WEB=OFF", "-DSWW_BUILD_VIEWER=OFF",
        "-DSWW_BUILD_TESTS=OFF", "-DSWW_BUILD_BENCHMARKS=OFF",
        f"-DPython_EXECUTABLE={sys.executable}",
    ] + shlex.split(os.environ.get("SWW_PYTHON_CMAKE_ARGS", ""))
    for command in (configure, ["cmake", "--build", build, "--target", "sww_python"]):
        print("build_backend:", " ".join(command), file=sys.stderr, flush=True)
        subprocess.run(command, check=True, env=env, stdout=sys.stderr)
    return os.path.join(build, "python")


def _metadata(version):
    readme = os.path.join(ROOT, "python", "README.md")
    text = open(readme, encoding="utf-8").read() if os.path.exists(readme) else ""
    return (
        "Metadata-Version: 2.1\n"
        f"Name: {NAME}\n"
        f"Version: {version}\n"
        "Summary: SwingWrapper mesh codec: retiling, lossless and simplified .swg files\n"
        "License: MIT\n"
        "Requires-Python: >=3.9\n"
        "Description-Content-Type: text/markdown\n"
        "\n" + text
    )


def _record_row(path, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return [path, f"sha256={digest}", str(len(data))]


def _write_wheel(wheel_directory, files, tag):
    """files: [(path in the wheel, bytes)]; adds the dist-info and returns the wheel's name."""
    version = _version()
    dist_info = f"{NAME}-{version}.dist-info"
    wheel_text = (
        "Wheel-Version: 1.0\n"
        "Generator: swingwrapper build_backend\n"
        "Root-Is-Purelib: false\n"
        f"Tag: {tag}\n"
    )
    files = list(files) + [
        (f"{dist_info}/METADATA", _metadata(version).encode()),
        (f"{dist_info}/WHEEL", wheel_text.encode()),
        (f"{dist_info}/top_level.txt", f"{NAME}\n".encode()),
    ]
    name = f"{NAME}-{version}-{tag}.whl"
    record = io.StringIO()
    writer = csv.writer(record, lineterminator="\n")
    with zipfile.ZipFile(os.path.join(wheel_directory, name), "w", zipfile.ZIP_DEFLATED) as z:
        for path, data in files:
            z.writestr(path, data)
            writer.writerow(_record_row(path, data))
        writer.writerow([f"{dist_info}/RECORD", "", ""])
        z.writestr(f"{dist_info}/RECORD", record.getvalue())
    return name


def _package_files(built):
    """The package: python/swingwrapper/*.py from the source, the extension from the build."""
    files = []
    source = os.path.join(ROOT, "python", NAME)
    for f in sorted(os.listdir(source)):
        if f.endswith(".py"):
            files.append((f"{NAME}/{f}", open(os.path.join(source, f), "rb").read()))
    for f in sorted(os.listdir(os.path.join(built, NAME))):
        if f.startswith("_swingwrapper") and f.endswith(".so"):
            files.append((f"{NAME}/{f}", open(os.path.join(built, NAME, f), "rb").read()))
    if not any(p.endswith(".so") for p, _ in files):
        raise RuntimeError(f"no extension module in {built}/{NAME}")
    return files


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_editable(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    return _write_wheel(wheel_directory, _package_files(_build()), _tag())


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    built = _build()
    return _write_wheel(wheel_directory, [(f"{NAME}.pth", (built + "\n").encode())], _tag())


def build_sdist(sdist_directory, config_settings=None):
    version = _version()
    base = f"{NAME}-{version}"
    tracked = subprocess.run(["git", "-C", ROOT, "ls-files", "-z"], check=True,
                             capture_output=True).stdout.decode().split("\0")
    name = f"{base}.tar.gz"
    with tarfile.open(os.path.join(sdist_directory, name), "w:gz") as tar:
        for path in filter(None, tracked):
            full = os.path.join(ROOT, path)
            if os.path.isfile(full):
                tar.add(full, arcname=f"{base}/{path}", recursive=False)
        info = tarfile.TarInfo(f"{base}/PKG-INFO")
        data = _metadata(version).encode()
        info.size = len(data)
        tar.addfile(info, io.BytesIO(data))
    return name
