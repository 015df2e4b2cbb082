#!/usr/bin/env python3
"""Writes every .ply mesh of a folder rescaled by a factor of its own, for checking that a method
ignores scale on a collection in mixed units:
    rescale_meshes.py DATA_DIR OUT_DIR [--seed S] [--decades D]
Each factor is 10^u, u uniform in [-D/2, D/2] (default D = 2: from 0.1 to 10), drawn from a
generator seeded with S (default 1) and the file's name, so a shape's factor does not depend on
which other files the folder holds. The faces are copied byte for byte; only x, y and z of each
vertex change. OUT_DIR/factors.csv lists name,factor. Existing meshes are rewritten."""
import argparse
import hashlib
import os
import sys

import numpy as np

PLY_TYPES = {"char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
             "float": "f4", "double": "f8", "int8": "i1", "uint8": "u1", "int16": "i2", "uint16": "u2",
             "int32": "i4", "uint32": "u4", "float32": "f4", "float64": "f8"}


def read_header(data, path):
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        sys.exit(f"rescale_meshes.py: '{path}' is not a PLY file; give a folder of .ply meshes")
    lines = data[:end].decode("ascii").splitlines()
    body = end + len("end_header\n")
    fmt, vertices, properties, in_vertex = None, 0, [], False
    for line in lines:
        words = line.split()
        if words[:1] == ["format"]:
            fmt = words[1]
        elif words[:1] == ["element"]:
            in_vertex = words[1] == "vertex"
            if in_vertex:
                vertices = int(words[2])
        elif words[:1] == ["property"] and in_vertex:
            if words[1] == "list":
                sys.exit(f"rescale_meshes.py: '{path}' has a list property in its vertices; not supported")
            properties.append((words[2], words[1]))
    return fmt, vertices, properties, body


def rescale(path, out_path, factor):
    data = open(path, "rb").read()
    fmt, count, properties, body = read_header(data, path)
    names = [name for name, _ in properties]
    if not {"x", "y", "z"} <= set(names):
        sys.exit(f"rescale_meshes.py: '{path}' has no x y z vertex properties")
    if fmt == "ascii":
        lines = data[body:].split(b"\n")
        columns = [names.index(c) for c in "xyz"]
        for i in range(count):
            values = lines[i].split()
            for c in columns:
                values[c] = repr(float(values[c]) * factor).encode()
            lines[i] = b" ".join(values)
        out = data[:body] + b"\n".join(lines)
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        dtype = np.dtype([(name, order + PLY_TYPES[kind]) for name, kind in properties])
        vertices = np.frombuffer(data, dtype=dtype, count=count, offset=body).copy()
        for c in "xyz":
            vertices[c] = vertices[c] * factor
        out = data[:body] + vertices.tobytes() + data[body + count * dtype.itemsize:]
    temporary = out_path + ".tmp"
    with open(temporary, "wb") as f:
        f.write(out)
    os.replace(temporary, out_path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("data_dir")
    parser.add_argument("out_dir")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--decades", type=float, default=2.0)
    args = parser.parse_args()
    meshes = sorted(f for f in os.listdir(args.data_dir) if f.endswith(".ply"))
    if not meshes:
        sys.exit(f"rescale_meshes.py: '{args.data_dir}' holds no .ply meshes")
    os.makedirs(args.out_dir, exist_ok=True)
    rows = ["name,factor"]
    for name in meshes:
        digest = hashlib.sha256(f"{args.seed}:{name}".encode()).digest()
        u = np.random.default_rng(int.from_bytes(digest[:8], "little")).uniform(-0.5, 0.5) * args.decades
        factor = 10.0 ** u
        rescale(os.path.join(args.data_dir, name), os.path.join(args.out_dir, name), factor)
        rows.append(f"{name[:-4]},{factor:.6g}")
    with open(os.path.join(args.out_dir, "factors.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
