"""swingwrapper (the Python module) against the command-line tool: the same meshes, bytes,
dicts and messages."""
import json
import os
import threading
import time

import numpy as np
import pytest

import swingwrapper as sww
from conftest import ASSETS, BUNNY, CORPUS, run_cli


def read_ply(path):
    """The binary PLY `swingwrapper decode` writes: (vertices float64, faces uint32)."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    nv = next(int(l.split()[2]) for l in header if l.startswith("element vertex"))
    nf = next(int(l.split()[2]) for l in header if l.startswith("element face"))
    assert "property double x" in header, "decode writes doubles"
    vertices = np.frombuffer(data, "<f8", 3 * nv, end).reshape(nv, 3)
    faces = np.frombuffer(data, np.dtype([("n", "u1"), ("v", "<i4", 3)]), nf, end + 24 * nv)
    assert (faces["n"] == 3).all()
    return vertices, faces["v"].astype(np.uint32)


def cli_encode(tmp_path, model, *args):
    out = tmp_path / "cli.swg"
    run_cli("encode", model, "-o", out, *args)
    return out.read_bytes()


MODELS = [ASSETS / "torus_g2.obj", ASSETS / "two_spheres.obj", ASSETS / "sphere_3holes.obj"]
SETTINGS = [
    ({"lossless": True}, ["--lossless"]),
    ({"lossless": True, "qbits": 9}, ["--lossless", "--qbits", "9"]),
    ({"size": 600, "mode": "simplify"}, ["--size", "600", "--mode", "simplify"]),
    ({"length": 0.25, "lift": "off", "angle_bits": 7}, ["--length", "0.25", "--lift", "off", "--angle-bits", "7"]),
]
# The sized search in auto mode (the slowest: both candidates, measured), on one-part models.
CASES = [(m, s) for m in MODELS for s in SETTINGS] + [
    (ASSETS / "torus_g2.obj", ({"size": 1500}, ["--size", "1500"])),
    (ASSETS / "sphere_3holes.obj", ({"size": 1500, "adapt": 0.5}, ["--size", "1500", "--adapt", "0.5"])),
]


@pytest.mark.parametrize("model,settings", CASES, ids=lambda x: x.stem if hasattr(x, "stem") else " ".join(x[1]))
def test_encode_writes_the_cli_bytes(cli, tmp_path, model, settings):
    kwargs, args = settings
    # `encode --lossless` keeps the file's vertices, --size and --length weld them (the loader's
    # default).
    v, f = sww.load(str(model), weld=not kwargs.get("lossless", False))
    try:
        ours = sww.encode(v, f, **kwargs)
    except ValueError as e:
        failed = cli("encode", model, "-o", tmp_path / "x.swg", *args, check=False)
        assert failed.returncode != 0, f"the module refused what the CLI encodes: {e}"
        assert str(e) in failed.stderr
        return
    assert ours == cli_encode(tmp_path, model, *args)


@pytest.mark.skipif(not BUNNY.exists(), reason="glmark2-data's bunny is not installed")
def test_encode_bunny_at_4000_bytes_as_the_cli(cli, tmp_path):
    v, f = sww.load(str(BUNNY))
    assert sww.encode(v, f, size=4000) == cli_encode(tmp_path, BUNNY, "--size", "4000")


def corpus():
    return sorted(CORPUS.glob("*.swg"))


@pytest.mark.parametrize("path", corpus(), ids=lambda p: p.name)
@pytest.mark.parametrize("sharpen", ["auto", "on", "off"])
def test_decode_equals_the_cli_bit_for_bit(cli, tmp_path, path, sharpen):
    out = tmp_path / "cli.ply"
    done = cli("decode", path, "-o", out, "--sharpen", sharpen, check=False)
    data = path.read_bytes()
    if done.returncode != 0:
        with pytest.raises(ValueError) as e:
            sww.decode(data, sharpen=sharpen)
        assert f"error: {path}: {e.value}" in done.stderr
        return
    v, f = sww.decode(data, sharpen=sharpen)
    cv, cf = read_ply(out)
    assert v.dtype == np.float64 and f.dtype == np.uint32
    assert v.shape == cv.shape and f.shape == cf.shape
    assert v.tobytes() == cv.tobytes(), "positions differ in some bit"
    assert np.array_equal(f, cf)


def without(d, *keys):
    return {k: v for k, v in d.items() if k not in keys}


@pytest.mark.parametrize("path", corpus(), ids=lambda p: p.name)
def test_info_is_the_cli_json(cli, path):
    done = cli("info", path, "--json", check=False)
    if done.returncode != 0:
        with pytest.raises(ValueError) as e:
            sww.info(path.read_bytes())
        assert f"error: {path}: {e.value}" in done.stderr
        return
    assert sww.info(path.read_bytes()) == without(json.loads(done.stdout), "input", "timings")


def test_measure_is_the_cli_json(cli, tmp_path):
    a, b = ASSETS / "torus_g2.obj", tmp_path / "b.obj"
    cli("decode", CORPUS / "torus_L03.swg", "-o", b)
    args = ["--samples", "20000", "--threads", "2"]
    expected = json.loads(cli("measure", a, b, "--json", *args).stdout)
    for got in (sww.measure(str(a), b, samples=20000, threads=2),
                sww.measure(sww.load(str(a)), sww.load(str(b)), samples=20000, threads=2)):
        assert without(got, "timings") == without(expected, "timings")
        assert set(got["timings"]) == set(expected["timings"])


@pytest.mark.parametrize("path", sorted((ASSETS / "broken").iterdir()), ids=lambda p: p.name)
def test_load_refuses_as_the_readers_do(cli, tmp_path, path):
    done = cli("encode", path, "-o", tmp_path / "x.swg", "--lossless", check=False)
    if done.returncode == 0:  # a file the readers take (with warnings)
        v, f = sww.load(str(path), weld=False)
        assert sww.encode(v, f, lossless=True) == (tmp_path / "x.swg").read_bytes()
        return
    with pytest.raises(ValueError) as e:
        sww.load(str(path), weld=False)
    assert f"swingwrapper: error: {e.value}" in done.stderr


def test_missing_file_and_repair(tmp_path):
    with pytest.raises(ValueError, match="missing.obj"):
        sww.load(str(tmp_path / "missing.obj"))
    with pytest.warns(UserWarning):
        v, f = sww.load(str(ASSETS / "broken/nonmanifold_edge.obj"), repair=True)
    assert len(f) > 0


def test_damaged_files_raise_the_decoders_message(cli, tmp_path):
    data = (CORPUS / "torus_L03.swg").read_bytes()
    for cut in (0, 5, len(data) // 2, len(data) - 1):
        path = tmp_path / "cut.swg"
        path.write_bytes(data[:cut])
        done = cli("decode", path, "-o", tmp_path / "x.ply", check=False)
        with pytest.raises(ValueError) as e:
            sww.decode(data[:cut])
        assert f"error: {path}: {e.value}" in done.stderr


def test_arrays_of_other_dtypes_give_the_same_bytes():
    v, f = sww.load(str(ASSETS / "torus_g2.obj"))
    expected = sww.encode(v, f, lossless=True)
    assert sww.encode(v, f, lossless=True, weld=True) == expected  # welded already
    assert sww.encode(v.astype(np.float32).astype(np.float64), f, lossless=True) == expected
    assert sww.encode(np.asfortranarray(v), f.astype(np.int64), lossless=True) == expected
    assert sww.encode(v.tolist(), f.tolist(), lossless=True) == expected
    assert sww.encode(v, f[:, :].copy(order="F").astype(np.uint16), lossless=True) == expected


def test_bad_arguments_raise():
    v, f = sww.load(str(ASSETS / "torus_g2.obj"))
    cases = [
        ({}, "give --size BYTES, --length L or --lossless"),
        ({"size": 1000, "length": 0.1}, "exclude each other"),
        ({"lossless": True, "qbits": 30}, "--qbits: expected 1 to 24"),
        ({"size": 1000, "mode": "fast"}, "--mode: expected auto, retile or simplify"),
        ({"length": 0.2, "lift": "2"}, "--lift: expected auto, off or a strength in"),
        ({"length": 0.2, "mode": "retile"}, "--mode requires --size"),
    ]
    for kwargs, message in cases:
        with pytest.raises(ValueError, match=message.replace("(", r"\(")):
            sww.encode(v, f, **kwargs)
    with pytest.raises(TypeError, match="unexpected keyword argument 'qbit'"):
        sww.encode(v, f, lossless=True, qbit=9)
    with pytest.raises(ValueError, match=r"vertices: expected an array of shape \(n, 3\)"):
        sww.encode(v[:, :2], f, lossless=True)
    with pytest.raises(ValueError, match="faces: expected integer indices"):
        sww.encode(v, f.astype(np.float64), lossless=True)
    with pytest.raises(ValueError, match="faces: negative vertex index"):
        sww.encode(v, -f.astype(np.int64), lossless=True)
    with pytest.raises(ValueError, match="face 0 references vertex"):
        sww.encode(v[:10], f, lossless=True)
    with pytest.raises(ValueError, match="--sharpen: expected auto, on or off"):
        sww.decode(b"", sharpen="maybe")


def test_decoded_arrays_own_their_memory():
    data = (CORPUS / "torus_L03.swg").read_bytes()
    v, f = sww.decode(data)
    assert v.flags.c_contiguous and f.flags.c_contiguous
    assert v.shape[1] == 3 and f.shape[1] == 3
    del data
    v2, f2 = sww.decode((CORPUS / "torus_L03.swg").read_bytes())
    assert np.array_equal(v, v2) and np.array_equal(f, f2)
    assert sww.decode(bytearray((CORPUS / "torus_L03.swg").read_bytes()))[0].shape == v.shape
    assert sww.decode(memoryview((CORPUS / "torus_L03.swg").read_bytes()))[0].shape == v.shape


def test_encode_releases_the_gil():
    v, f = sww.load(str(ASSETS / "two_spheres.obj"))
    ticks = 0
    worker = threading.Thread(target=lambda: sww.encode(v, f, length=0.1))
    start = time.perf_counter()
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    seconds = time.perf_counter() - start
    assert seconds < 0.05 or ticks > 10, f"the main thread ran {ticks} times in {seconds:.2f} s"


def test_round_trip_through_trimesh():
    trimesh = pytest.importorskip("trimesh")
    v, f = sww.load(str(ASSETS / "torus_g2.obj"))
    mesh = trimesh.Trimesh(*sww.decode(sww.encode(v, f, lossless=True, qbits=16)), process=False)
    assert len(mesh.faces) == len(f)
    assert mesh.is_watertight


def test_version_is_the_projects():
    text = open(os.path.join(os.path.dirname(__file__), "../../CMakeLists.txt")).read()
    assert f"VERSION {sww.__version__} " in text
