# SPDX-License-Identifier: GPL-3.0-or-later
"""Tests of the Python module mesh_sequence_compression: round trips (lossless bit-exact,
lossy against the encoder's own figures), random access, the stream without connectivity,
errors raised as Python exceptions, PC2 and mesh files, the GIL, and one real sequence of the
shared data (skipped when it is absent)."""

import re
import threading
import time

import numpy as np
import pytest

import mesh_sequence_compression as msc
from sequences import data_dir, grid_mesh, tetrahedron_sequence, waving_grid


@pytest.fixture(scope="module")
def grid():
    return waving_grid()


@pytest.fixture(scope="module")
def lossy(grid):
    frames, triangles = grid
    data, stats = msc.encode(triangles, frames, 8.0, return_statistics=True)
    return data, stats


def canonical(triangles):
    """The oriented triangles whatever their order and first vertex."""
    t = np.asarray(triangles)
    first = np.argmin(t, axis=1)
    rolled = np.stack([np.roll(row, -k) for row, k in zip(t, first)])
    return rolled[np.lexsort(rolled.T[::-1])]


# ---------------------------------------------------------------- round trips

def test_lossless_round_trip_is_bit_exact(grid):
    frames, triangles = grid
    data = msc.encode(triangles, frames, lossless=True, clusters=4)
    assert isinstance(data, bytes)
    decoded = msc.decode(data)
    assert decoded.dtype == np.float64 and decoded.shape == frames.shape
    assert np.array_equal(decoded.astype(np.float32).view(np.uint32), frames.view(np.uint32))
    assert np.array_equal(decoded, frames.astype(np.float64))
    info = msc.info(data)
    assert info["lossless"] and info["residual_coder"] == "lossless-float32"


def test_lossy_round_trip_matches_the_encoders_figures(grid, lossy):
    frames, triangles = grid
    data, stats = lossy
    decoded = msc.decode(data)
    assert decoded.shape == frames.shape
    # the encoder reconstructs what the decoder does: its KG and RMSE are the decoded ones
    assert msc.kg_error(frames, decoded) == pytest.approx(stats["kg_error"], rel=1e-12)
    assert msc.rmse(frames, decoded) == pytest.approx(stats["rmse"], rel=1e-12)
    assert 0 < stats["kg_error"] < 1
    # every bit counted, within the encoder's bracket of the target
    assert len(data) == stats["bytes"]
    assert 8.0 * 0.97 <= stats["bpvf"] <= 8.0 * 1.01
    assert stats["bpvf"] == pytest.approx(8 * len(data) / (frames.shape[0] * frames.shape[1]))
    assert stats["target_bpvf"] == 8.0 and stats["minimum_bpvf"] < stats["bpvf"]
    assert sum(stats["sections"].values()) == len(data)


def test_quality_targets_max_error_and_kg(grid):
    frames, triangles = grid
    f64 = frames.astype(np.float64)
    lo, hi = f64[0].min(axis=0), f64[0].max(axis=0)
    diagonal = float(np.linalg.norm(hi - lo))
    for fraction in (1e-2, 1e-3):
        data, stats = msc.encode(triangles, frames, max_error=fraction, relative=True, clusters=4,
                                 return_statistics=True)
        decoded = msc.decode(data)
        # the distance of every decoded vertex, in double and rounded to float32, computed here
        worst = max(np.linalg.norm(decoded - f64, axis=2).max(),
                    np.linalg.norm(decoded.astype(np.float32).astype(np.float64) - f64, axis=2).max())
        assert worst <= fraction * diagonal
        assert stats["target"] == "max_vertex_error" and stats["target_bpvf"] is None
        assert stats["max_vertex_error"] == pytest.approx(worst, rel=1e-12)
        info = msc.info(data)
        assert info["target"] == "max_vertex_error" and info["format_version"] == 5
        assert info["target_value"] == pytest.approx(fraction * diagonal, rel=1e-12)
        assert info["achieved"] == stats["max_vertex_error"]
        # random access keeps the bound too
        part = msc.decode(data, 3, 7)
        assert np.linalg.norm(part - f64[3:7], axis=2).max() <= fraction * diagonal
    data, stats = msc.encode(triangles, frames, kg=0.05, clusters=4, return_statistics=True)
    kg = msc.kg_error(frames, msc.decode(data))
    assert 0.97 * 0.05 <= kg <= 0.05
    assert stats["target"] == "kg_error" and stats["achieved"] == pytest.approx(kg, rel=1e-12)
    assert msc.info(data)["target"] == "kg_error"
    # a target above what the minimum rate achieves: the minimum-rate stream, better than asked
    data, stats = msc.encode(triangles, frames, kg=0.5, clusters=4, return_statistics=True)
    assert stats["bpvf"] == stats["minimum_bpvf"] and stats["kg_error"] < 0.97 * 0.5
    with pytest.raises(ValueError, match="exclusive"):
        msc.encode(triangles, frames, kg=0.5, max_error=0.1)
    with pytest.raises(ValueError, match="needs max_error"):
        msc.encode(triangles, frames, relative=True)
    with pytest.raises(ValueError, match="max_vertex_error"):
        msc.encode(triangles, frames, max_error=-1.0, clusters=4)
    with pytest.raises(ValueError, match="lossless"):
        msc.encode(triangles, frames, kg=0.5, lossless=True, clusters=4)


def test_info_reports_the_header(grid, lossy):
    frames, triangles = grid
    data, stats = lossy
    info = msc.info(data)
    assert info["bytes"] == len(data)
    assert (info["frames"], info["vertices"], info["triangles"]) == (frames.shape[0], frames.shape[1], len(triangles))
    assert info["clusters"] == stats["clusters"]
    assert info["bpvf"] == pytest.approx(stats["bpvf"])
    assert info["target_bpvf"] == 8.0
    assert 4 <= info["reference_bits"] <= 24 and info["side_information_bits"] == 12  # frame 0's: chosen by rate
    assert info["connectivity"] and not info["lossless"]
    assert info["trajectory_basis"] and info["principal_axes"]
    assert list(info["sections"]) == list(stats["sections"])
    assert info["sections"] == stats["sections"]
    assert "connectivity_hash" not in info


def test_frame_timing_is_kept_in_the_stream(grid, lossy):
    frames, triangles = grid
    data, _ = lossy
    assert msc.info(data)["frame_timing"] == {"default": True, "start_frame": 0.0, "sample_rate": 1.0}
    plain = msc.encode(triangles, frames, 8.0, clusters=4)
    assert msc.encode(triangles, frames, 8.0, clusters=4, start_frame=0.0, sample_rate=1.0) == plain  # the default: no bytes
    pc2 = msc.encode(triangles, frames, 8.0, clusters=4, start_frame=101.0, sample_rate=0.5)
    info = msc.info(pc2)
    assert info["format_version"] == 6 and info["sections"]["frame_timing"] == 9
    assert info["frame_timing"] == {"default": False, "start_frame": 101.0, "sample_rate": 0.5}
    times = [0.1 * k * k for k in range(frames.shape[0])]
    mdd = msc.info(msc.encode(triangles, frames, 8.0, clusters=4, frame_times=times))["frame_timing"]
    assert mdd["frame_times"] == [float(np.float32(t)) for t in times]
    with pytest.raises(ValueError, match="exclusive"):
        msc.encode(triangles, frames, frame_times=times, start_frame=1.0)
    with pytest.raises(ValueError, match="frame times, the sequence"):
        msc.encode(triangles, frames, frame_times=times[1:])


def test_float64_frames_of_float32_values_give_the_same_stream(grid):
    frames, triangles = grid
    a = msc.encode(triangles, frames, 6.0, clusters=4)
    b = msc.encode(triangles.astype(np.int32), frames.astype(np.float64), 6.0, clusters=4)
    c = msc.encode(triangles.tolist(), np.asfortranarray(frames), 6.0, clusters=4)  # lists, other layout
    assert a == b == c


def test_options_reach_the_encoder(grid):
    frames, triangles = grid
    data = msc.encode(triangles, frames, 8.0, clusters=3, trajectory_basis=False, reference_bits=10,
                      side_information_bits=11, threads=1)
    info = msc.info(data)
    assert info["clusters"] == 3
    assert not info["trajectory_basis"] and not info["principal_axes"]  # the paper's scheme: the input's axes
    assert (info["reference_bits"], info["side_information_bits"]) == (10, 11)
    assert info["format_version"] == 2
    assert msc.encode(triangles, frames, 8.0, clusters=3, trajectory_basis=False, reference_bits=10,
                      side_information_bits=11, threads=2) == data  # the stream does not depend on threads
    assert not msc.info(msc.encode(triangles, frames, 8.0, clusters=3, principal_axes=False))["principal_axes"]


def test_random_access_equals_the_slice_of_the_full_decode(lossy):
    data, stats = lossy
    full = msc.decode(data)
    F = full.shape[0]
    for first, last in [(0, 1), (0, F), (5, 17), (F - 1, F), (13, 14)]:
        part = msc.decode(data, first, last)
        assert np.array_equal(part, full[first:last]), (first, last)
    assert np.array_equal(msc.decode(data, first=30), full[30:])
    assert np.array_equal(msc.decode(data, last=3), full[:3])


def test_decode_returns_the_connectivity(grid, lossy):
    frames, triangles = grid
    decoded, decoded_triangles = msc.decode(lossy[0], 2, 4, return_triangles=True)
    assert decoded.shape == (2,) + frames.shape[1:]
    assert decoded_triangles.shape == triangles.shape
    assert np.array_equal(canonical(decoded_triangles), canonical(triangles))


def test_stream_without_connectivity_needs_the_receivers_triangles(grid, lossy):
    frames, triangles = grid
    data = msc.encode(triangles, frames, 8.0, omit_connectivity=True)
    assert len(data) < len(lossy[0]) * 1.01
    info = msc.info(data)
    assert not info["connectivity"] and re.fullmatch("0x[0-9a-f]{16}", info["connectivity_hash"])
    with pytest.raises(ValueError, match="triangles="):
        msc.decode(data)
    decoded = msc.decode(data, triangles=triangles[::-1])  # any order of the same triangles
    assert msc.kg_error(frames, decoded) < 1
    with pytest.raises(ValueError, match="hash"):
        msc.decode(data, triangles=triangles[:, ::-1])  # the other orientation
    with pytest.raises(ValueError, match="carries its own connectivity"):
        msc.decode(lossy[0], triangles=triangles)


# ---------------------------------------------------------------- bad input

def test_bad_shapes_and_values_raise_value_error(grid):
    frames, triangles = grid
    with pytest.raises(ValueError, match=r"shape \(F, V, 3\), got shape \(40, 256, 2\)"):
        msc.encode(triangles, frames[:, :, :2])
    with pytest.raises(ValueError, match="shape"):
        msc.encode(triangles, frames[0])
    with pytest.raises(ValueError, match="at least one frame"):
        msc.encode(triangles, frames[:0])
    with pytest.raises(ValueError, match="dtype"):
        msc.encode(triangles.astype(np.float64), frames)
    with pytest.raises(ValueError, match="dtype"):
        msc.encode(triangles, frames.astype(np.complex64))
    with pytest.raises(ValueError, match=r"shape \(T, 3\)"):
        msc.encode(triangles[:, :2], frames)
    with pytest.raises(ValueError, match="must be"):
        msc.encode(triangles, "frames")
    bad = triangles.copy()
    bad[7, 1] = -1
    with pytest.raises(ValueError, match="negative vertex index"):
        msc.encode(bad, frames)
    bad[7, 1] = frames.shape[1]
    with pytest.raises(ValueError, match="refers to vertex 256"):
        msc.encode(bad, frames)
    nan = frames.copy()
    nan[3, 10, 1] = np.nan
    with pytest.raises(ValueError, match="frame 3, vertex 10 has a non-finite coordinate"):
        msc.encode(triangles, nan)
    with pytest.raises(ValueError, match="non-manifold|oriented"):
        msc.encode(np.concatenate([triangles, triangles[:1]]), frames)
    with pytest.raises(ValueError, match="single frame"):
        msc.encode(triangles, frames[:1])
    with pytest.raises(ValueError, match="positive"):
        msc.encode(triangles, frames, 0.0)
    with pytest.raises(ValueError, match="quantization bits"):
        msc.encode(triangles, frames, reference_bits=30)
    with pytest.raises(ValueError, match="threads"):
        msc.encode(triangles, frames, threads=0)
    with pytest.raises(ValueError, match="float32"):
        msc.encode(triangles, frames.astype(np.float64) + 1e-9, lossless=True)
    with pytest.raises(TypeError):
        msc.encode(triangles, frames, colour=True)  # an unknown keyword


def test_a_rate_below_the_minimum_says_the_minimum(grid, lossy):
    frames, triangles = grid
    minimum = lossy[1]["minimum_bpvf"]
    with pytest.raises(ValueError, match="minimum"):
        msc.encode(triangles, frames, 0.5 * minimum, clusters=1)


def test_damaged_streams_raise_corrupted_stream_error(lossy):
    data = lossy[0]
    assert issubclass(msc.CorruptedStreamError, ValueError)
    for garbage in [b"", b"garbage", bytes(1000), np.random.default_rng(1).bytes(5000)]:
        with pytest.raises(msc.CorruptedStreamError, match="compressed mesh sequence"):
            msc.decode(garbage)
        with pytest.raises(msc.CorruptedStreamError):
            msc.info(garbage)
    with pytest.raises(msc.CorruptedStreamError, match="truncated|length|size"):
        msc.decode(data[: len(data) // 2])
    # a bit flipped in the last section (residuals or basis): its CRC fails when it is decoded
    damaged = bytearray(data)
    damaged[-5] ^= 0x10
    msc.info(damaged)  # the header is intact
    with pytest.raises(msc.CorruptedStreamError, match="CRC|crc|corrupt"):
        msc.decode(damaged)


def test_bad_frame_ranges_raise_value_error(lossy):
    data = lossy[0]
    F = msc.info(data)["frames"]
    for first, last in [(5, 3), (4, 4), (0, F + 1), (F, F + 1)]:
        with pytest.raises(ValueError, match="range"):
            msc.decode(data, first, last)
    with pytest.raises(ValueError, match="non-negative"):
        msc.decode(data, -1)


def test_bytes_like_inputs(lossy):
    data = lossy[0]
    reference = msc.decode(data, 0, 2)
    for view in [bytearray(data), memoryview(data), np.frombuffer(data, dtype=np.uint8)]:
        assert np.array_equal(msc.decode(view, 0, 2), reference)
    with pytest.raises(ValueError, match="contiguous"):
        msc.decode(np.frombuffer(data + data, dtype=np.uint8)[::2])
    with pytest.raises(TypeError):
        msc.decode("not bytes")


# ---------------------------------------------------------------- metrics

def test_metrics_against_numpy():
    rng = np.random.default_rng(7)
    original = rng.normal(size=(6, 50, 3))
    decoded = original + 1e-3 * rng.normal(size=original.shape)
    centred = original - original.mean(axis=1, keepdims=True)
    kg = 100 * np.linalg.norm(original - decoded) / np.linalg.norm(centred)
    assert msc.kg_error(original, decoded) == pytest.approx(kg, rel=1e-12)
    assert msc.rmse(original, decoded) == pytest.approx(np.sqrt(((original - decoded) ** 2).sum(-1).mean()), rel=1e-12)
    assert msc.max_vertex_error(original, decoded) == pytest.approx(np.linalg.norm(original - decoded, axis=-1).max())
    assert msc.kg_error(original, original) == 0
    tetrahedron, _ = tetrahedron_sequence(4)
    assert msc.rmse(tetrahedron, tetrahedron + [0, 0.6, 0.8]) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="differ in shape"):
        msc.kg_error(original, decoded[:5])
    with pytest.raises(ValueError, match="single point"):
        msc.kg_error(np.ones((3, 4, 3)), np.ones((3, 4, 3)))


def test_tetrahedron_with_few_clusters(tmp_path):
    frames, triangles = tetrahedron_sequence(12)
    data = msc.encode(triangles, frames.astype(np.float32), lossless=True, clusters=1)
    assert np.array_equal(msc.decode(data), frames)
    with pytest.raises(ValueError, match="number of clusters"):
        msc.encode(triangles, frames)  # 30 clusters for 4 vertices


# ---------------------------------------------------------------- files

def test_pc2_round_trip_is_bit_exact(tmp_path):
    rng = np.random.default_rng(3)
    bits = rng.integers(0, 2**32, size=(5, 33, 3), dtype=np.uint64).astype(np.uint32)
    frames = bits.view(np.float32)
    frames[~np.isfinite(frames)] = -0.0  # every finite float32, signed zeros and subnormals included
    frames[0, 0] = [np.float32(1e-45), -np.float32(1e-45), np.finfo(np.float32).max]
    path = tmp_path / "frames.pc2"
    msc.write_pc2(path, frames)
    back = msc.read_pc2(path)
    assert back.dtype == np.float32 and back.shape == frames.shape
    assert np.array_equal(back.view(np.uint32), frames.view(np.uint32))
    assert path.read_bytes()[:12] == b"POINTCACHE2\0" and path.stat().st_size == 32 + frames.nbytes
    # a list of files is one sequence, concatenated; str paths too
    msc.write_pc2(str(tmp_path / "more.pc2"), frames[:2], start_frame=5.0, sample_rate=0.5)
    both = msc.read_pc2([path, str(tmp_path / "more.pc2")])
    assert np.array_equal(both.view(np.uint32), np.concatenate([frames, frames[:2]]).view(np.uint32))
    # float64 frames are rounded to nearest float32
    doubles = rng.normal(size=(2, 7, 3))
    msc.write_pc2(path, doubles)
    assert np.array_equal(msc.read_pc2(path), doubles.astype(np.float32))


def test_pc2_errors_and_atomic_write(tmp_path):
    path = tmp_path / "frames.pc2"
    frames = np.ones((2, 4, 3), dtype=np.float32)
    msc.write_pc2(path, frames)
    before = path.read_bytes()
    with pytest.raises(ValueError, match="outside the float32 range"):
        msc.write_pc2(path, np.full((2, 4, 3), 1e39))
    assert path.read_bytes() == before  # the failed write left the file as it was
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frames.pc2"]  # and no temporary
    with pytest.raises(OSError, match="no such file"):
        msc.read_pc2(tmp_path / "absent.pc2")
    with pytest.raises(OSError):
        msc.write_pc2(tmp_path / "no_folder" / "x.pc2", frames)
    (tmp_path / "long.pc2").write_bytes(before + b"\0" * 5)
    with pytest.raises(OSError, match="trailing bytes"):
        msc.read_pc2(tmp_path / "long.pc2")
    (tmp_path / "bad.pc2").write_bytes(b"not a point cache at all, really")
    with pytest.raises(OSError, match="not a PC2"):
        msc.read_pc2(tmp_path / "bad.pc2")
    with pytest.raises(TypeError):
        msc.read_pc2([1, 2])


def test_read_mesh(tmp_path):
    vertices, triangles = grid_mesh(4, 3)
    lines = ["v %r %r %r" % tuple(v) for v in vertices] + ["f %d %d %d" % tuple(t + 1) for t in triangles]
    (tmp_path / "grid.obj").write_text("\n".join(lines) + "\n")
    v, t = msc.read_mesh(tmp_path / "grid.obj")
    assert v.dtype == np.float64 and np.array_equal(v, vertices)
    assert t.dtype == np.int64 and np.array_equal(t, triangles)
    with pytest.raises(OSError, match="no such file"):
        msc.read_mesh(tmp_path / "absent.obj")
    (tmp_path / "quad.obj").write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    with pytest.raises(ValueError, match=r"quad\.obj:5: face 0 has 4 vertices; only triangle meshes"):
        msc.read_mesh(tmp_path / "quad.obj")


# ---------------------------------------------------------------- the GIL

def test_the_gil_is_released_while_encoding():
    frames, triangles = waving_grid(30, 30, 60)
    span = {}

    def encode():
        span["start"] = time.perf_counter()
        msc.encode(triangles, frames, 6.0, clusters=8, threads=1)
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=encode)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    start, end = span["start"], span["end"]
    inside = [t for t in ticks if start + 0.1 * (end - start) < t < end - 0.1 * (end - start)]
    # holding the GIL, the encoder would leave this thread no tick inside its call
    assert len(inside) > 100, (len(inside), end - start)


# ---------------------------------------------------------------- real data

def test_dance_at_2_bpvf():
    folder = data_dir()
    if folder is None:
        pytest.skip("shared data folder not found (set MESH_SEQUENCE_DATA_DIR)")
    dance = folder / "dance"
    vertices, triangles = msc.read_mesh(dance / "dance_frame0000.obj")
    frames = msc.read_pc2([dance / "dance_part1.pc2", dance / "dance_part2.pc2"])
    assert frames.shape[1:] == vertices.shape
    # 30 clusters given: the segmentation and the motion model, without the one-cluster trial
    # the encoder runs besides when their number is not given (a few seconds more)
    data, stats = msc.encode(triangles, frames, 2.0, clusters=30, return_statistics=True)
    decoded = msc.decode(data)
    kg = msc.kg_error(frames, decoded)
    assert kg == pytest.approx(stats["kg_error"], rel=1e-12)
    assert kg < 1
    assert stats["clusters"] == msc.info(data)["clusters"] == 30
    assert 2.0 * 0.97 <= stats["bpvf"] <= 2.0 * 1.01


def test_decode_to_pc2_writes_what_decode_returns(grid, tmp_path):
    frames, triangles = grid
    data = msc.encode(triangles, frames, 8.0, clusters=4, start_frame=2.0, sample_rate=0.5)
    path = tmp_path / "decoded.pc2"
    path.write_bytes(b"previous content")
    msc.decode_to_pc2(data, path)
    back = msc.read_pc2(path)
    assert back.shape == frames.shape
    # PC2 holds float32: the decoded float64 frames rounded to nearest
    assert np.array_equal(back, msc.decode(data).astype(np.float32))
    assert np.frombuffer(path.read_bytes()[20:28], dtype="<f4").tolist() == [2.0, 0.5]
    # the last byte of the residuals (in the last frame's chunk): an error once the frames before
    # are written, and the previous file stays, with no temporary
    info = msc.info(data)
    end = info["bytes"] - sum(info["sections"].values())
    for name, size in info["sections"].items():
        end += size
        if name == "residuals":
            break
    damaged = bytearray(data)
    damaged[end - 1] ^= 0xFF
    with pytest.raises(msc.CorruptedStreamError, match="residuals"):
        msc.decode_to_pc2(bytes(damaged), path)
    assert np.array_equal(msc.read_pc2(path), back)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["decoded.pc2"]
