"""SwingWrapper, the mesh codec, from Python.

    import swingwrapper as sww
    vertices, faces = sww.load("bunny.obj")          # float64 (n, 3), uint32 (m, 3)
    data = sww.encode(vertices, faces, size=4000)    # the bytes `swingwrapper encode` writes
    v2, f2 = sww.decode(data)                        # as `swingwrapper decode`
    print(sww.info(data)["triangles"], sww.measure((vertices, faces), (v2, f2))["symmetric"])

Errors are ValueError with the codec's message. See python/README.md.
"""

try:
    import numpy  # noqa: F401  (the module's arrays are NumPy arrays)
except ImportError:  # a venv without --system-site-packages: Debian's python3-numpy
    import os
    import sys

    _debian = "/usr/lib/python3/dist-packages"
    if not os.path.isdir(os.path.join(_debian, "numpy")):
        raise
    sys.path.append(_debian)
    import numpy  # noqa: F401

from ._swingwrapper import __version__, decode, encode, info, load, measure

__all__ = ["load", "encode", "decode", "info", "measure", "__version__"]
