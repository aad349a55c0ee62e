# SPDX-License-Identifier: GPL-3.0-or-later
"""Small animated meshes for the tests, in numpy: those of test/Mesh_sequence_compression
(grid_mesh.h, tetrahedron_sequence.h), and where the shared real data is."""

import os
import pathlib

import numpy as np


def grid_mesh(nx, ny):
    """nx x ny vertices, two triangles per cell; z is not affine in (x, y), so no patch is
    flat (grid_mesh.h). Returns (vertices (V, 3) float64, triangles (T, 3) int64)."""
    j, i = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    z = 0.5 * np.sin(0.9 * i) * np.cos(0.7 * j) + 0.05 * i * j
    vertices = np.stack([i, j, z], axis=-1).reshape(-1, 3).astype(np.float64)
    a = (np.arange(ny - 1)[:, None] * nx + np.arange(nx - 1)[None, :]).ravel()
    triangles = np.concatenate([np.stack([a, a + 1, a + nx + 1], 1), np.stack([a, a + nx + 1, a + nx], 1)])
    return vertices, triangles.astype(np.int64)


def waving_grid(nx=16, ny=16, frames=40):
    """The grid moving: a travelling wave in z, a drift in x and a slow turn about z; float32
    frames of shape (frames, nx * ny, 3), and the triangles."""
    vertices, triangles = grid_mesh(nx, ny)
    t = np.arange(frames, dtype=np.float64)[:, None]
    x, y, z = vertices[None, :, 0], vertices[None, :, 1], vertices[None, :, 2]
    z = z + 0.3 * np.sin(0.2 * t + 0.3 * x)
    angle = 0.01 * t
    xs = np.cos(angle) * x - np.sin(angle) * y + 0.05 * t
    ys = np.sin(angle) * x + np.cos(angle) * y
    return np.stack([xs, ys, z], axis=-1).astype(np.float32), triangles


def tetrahedron_sequence(frames):
    """A tetrahedron moving in `frames` frames (tetrahedron_sequence.h): float64 frames and the
    triangles."""
    triangles = np.array([[0, 1, 2], [0, 3, 1], [1, 3, 2], [0, 2, 3]], dtype=np.int64)
    s = np.arange(frames, dtype=np.float64)
    zero = np.zeros_like(s)
    one = np.ones_like(s)
    out = np.stack([np.stack([s, zero, zero], -1), np.stack([1 + s, zero, zero], -1),
                    np.stack([zero, one, s], -1), np.stack([zero, zero, 1 + 2 * s], -1)], axis=1)
    return out, triangles


def data_dir():
    """The folder of the shared real data, or None when it is absent: $MESH_SEQUENCE_DATA_DIR
    when set, else the build's MSC_DATA_DIR, else ../shared/data beside the repository (as
    test_support.h finds it)."""
    repository = pathlib.Path(__file__).resolve().parents[2]
    path = os.environ.get("MESH_SEQUENCE_DATA_DIR") or os.environ.get("MSC_DATA_DIR") \
        or str(repository.parent / "shared" / "data")
    return pathlib.Path(path) if os.path.isdir(path) else None
