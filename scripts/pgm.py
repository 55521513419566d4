"""Reading binary PGM (P5) images, such as the maps that `mrpb` writes, into numpy arrays.

Used by report.py and plot_scenarios.py; it is installed beside them, and a script finds it as
a module of its own folder (Python puts a script's folder first on sys.path).
"""
import numpy as np


def read_pgm(path):
    """The image's rows, top row first, as a (height, width) uint8 array. Header comments are
    skipped; 16-bit images (maxval > 255) and ASCII ones (P2) are refused."""
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # P5 width height maxval
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while end < len(data) and not data[end:end + 1].isspace():
            end += 1
        if end == pos:
            raise ValueError(f"{path}: truncated PGM header")
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P5" or int(fields[3]) > 255:
        raise ValueError(f"{path}: expected an 8-bit binary PGM (P5, maxval <= 255)")
    w, h = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:pos + 1 + w * h]
    if len(pixels) != w * h:
        raise ValueError(f"{path}: {len(pixels)} bytes of pixels, expected {w} x {h}")
    return np.frombuffer(pixels, dtype=np.uint8).reshape(h, w)
