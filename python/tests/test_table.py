"""ContactTable from Python: lookups, numpy fields, HDF5 files read by h5py alone, errors.

Tables come from ``wheelrail._synthetic_table``, the closed-form synthetic model of
``wheelrail_core::table::synthetic`` (test support, not physics): the left wheel's contact
jumps from the tread (contact angle ~0.03 rad) to the flange (~1.15 rad) at
y = 6 mm + 0.05 yaw, the right wheel's at y = -(6 mm - 0.05 yaw).
"""

import json
import math
import os
import subprocess
import sys
import textwrap

import h5py
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wheelrail as wr

Y = np.linspace(-0.012, 0.012, 49)
YAW = np.linspace(-0.02, 0.02, 9)


@pytest.fixture(scope="module")
def table():
    return wr._synthetic_table(Y, YAW)


def test_shape_axes_and_meta(table):
    assert table.shape == (49, 9)
    assert table.cell_shape == (48, 8)
    np.testing.assert_array_equal(table.y, Y)
    np.testing.assert_array_equal(table.yaw, YAW)
    meta = table.meta
    assert json.loads(meta["model_json"])["model"] == "synthetic"
    assert meta["created_by"] == "wheelrail-core " + wr.__version__
    assert meta["jump_threshold"] == 1e-3
    assert table.model_json == meta["model_json"]
    assert "ContactTable(shape=(49, 9)" in repr(table)


def test_lookup_reproduces_the_nodes(table):
    z = table.field("z")
    s = table.field("s_wheel", "left")
    normal = table.field("normal", "right")
    has2 = table.field("has_second", "left")
    gap = table.field("second_gap", "left")
    assert z.shape == (49, 9) and normal.shape == (49, 9, 3) and has2.dtype == bool
    for i in range(0, 49, 4):
        for j in range(9):
            r = table.lookup(y=Y[i], yaw=YAW[j])
            assert r.z == z[i, j]
            assert r.left.s_wheel == s[i, j]
            np.testing.assert_allclose(r.right.normal, normal[i, j], rtol=0, atol=1e-15)
            if has2[i, j]:
                assert r.left.second_gap == gap[i, j]
            else:
                assert r.left.second_gap == math.inf and np.isinf(gap[i, j])
            node = table.node(i, j)
            assert node.z == z[i, j] and node.jump is None and node.clamped is None


def test_missing_second_point_is_none_not_nan(table):
    r = table.lookup(y=0.0, yaw=0.0)  # both wheels on the tread, no second point
    for p in (r.right, r.left):
        assert p.second is None
        assert p.s_wheel_2 is None and p.s_rail_2 is None and p.contact_angle_2 is None
        assert p.second_gap == math.inf
        assert p.penetration == 0.0
    r = table.lookup(y=0.0068, yaw=0.0)  # left on the flange, tread candidate 0.32 mm away
    p = r.left
    assert p.contact_angle > 1.0 and p.side == "left"
    assert p.second is not None and p.second.contact_angle < 0.1
    assert p.second_gap == pytest.approx(0.4 * 0.0008, rel=1e-12)
    assert p.second.penetration == -p.second_gap
    assert p.s_wheel_2 == p.second.s_wheel
    assert p.curvatures == (p.curvature_wheel, p.curvature_rail)
    assert p.x == p.x_rail
    assert "second_gap=" in repr(p) and "RigidContact(" in repr(r)


def test_jump_cells_give_one_branch_and_are_flagged(table):
    mask = table.jump_mask("left")
    assert mask.shape == (48, 8) and mask.dtype == bool and mask.any()
    codes = table.jump_codes("left")
    np.testing.assert_array_equal(codes != 0, mask)
    i, j = np.argwhere(mask)[0]
    y = 0.5 * (Y[i] + Y[i + 1]) + 1e-6
    yaw = 0.5 * (YAW[j] + YAW[j + 1])
    r = table.lookup(y=y, yaw=yaw)
    assert r.jump[1] is True
    angle = r.left.contact_angle
    assert angle < 0.1 or angle > 1.0, "a blend of tread (~0.03) and flange (~1.15)"


def test_out_of_table_policies(table):
    r = table.lookup(y=0.02, yaw=0.0)
    assert r.clamped is True and r.y == 0.012
    assert table.lookup(y=0.012, yaw=0.0).clamped is False
    with pytest.raises(wr.OutOfRangeError, match=r"y = 0.02 is outside the contact table range"):
        table.lookup(y=0.02, yaw=0.0, out_of_table="error")
    with pytest.raises(wr.OutOfRangeError, match="yaw"):
        table.lookup(y=0.0, yaw=0.5, out_of_table="error")
    with pytest.raises(wr.OutOfRangeError, match='unknown out_of_table "extrapolate"'):
        table.lookup(y=0.0, out_of_table="extrapolate")
    with pytest.raises(wr.OutOfRangeError, match="finite"):
        table.lookup(y=float("nan"))
    with pytest.raises(wr.OutOfRangeError, match='unknown side "middle"; valid values: "right", "left"'):
        table.jump_mask("middle")
    with pytest.raises(wr.TableError, match="valid"):
        table.field("s_wheel")  # a per-wheel field needs a side


def test_lookup_arrays_match_scalar_lookups(table):
    rng = np.random.default_rng(1)
    y = rng.uniform(-0.013, 0.013, size=(20, 3))
    yaw = rng.uniform(-0.021, 0.021, size=(20, 3))
    d = table.lookup_arrays(y, yaw)
    assert d["z"].shape == (20, 3)
    assert d["s_wheel"].shape == (20, 3, 2) and d["normal"].shape == (20, 3, 2, 3)
    assert d["jump"].dtype == bool and d["clamped"].any()
    for key, v in d.items():
        if v.dtype.kind == "f":
            assert not np.isnan(v).any(), key
    for idx in np.ndindex(20, 3):
        r = table.lookup(y=y[idx], yaw=yaw[idx])
        assert d["z"][idx] == r.z and d["y"][idx] == r.y and d["clamped"][idx] == r.clamped
        for k, p in enumerate((r.right, r.left)):
            assert d["s_wheel"][idx + (k,)] == p.s_wheel
            np.testing.assert_array_equal(d["position"][idx + (k,)], p.position)
            assert d["second_gap"][idx + (k,)] == p.second_gap
            assert d["jump"][idx + (k,)] == r.jump[k]
            if p.second is None:
                assert not d["has_second"][idx + (k,)] and d["s_wheel_2"][idx + (k,)] == 0.0
            else:
                assert d["contact_angle_2"][idx + (k,)] == p.contact_angle_2


def test_lookup_arrays_broadcast_and_errors(table):
    d = table.lookup_arrays([0.0, 0.001, 0.002])  # yaw defaults to 0
    assert d["yaw"].tolist() == [0.0, 0.0, 0.0]
    d = table.lookup_arrays(0.001, np.array([-0.01, 0.0, 0.01]))
    assert d["y"].tolist() == [0.001] * 3 and d["z"].shape == (3,)
    d = table.lookup_arrays(0.001, 0.0)
    assert d["z"].shape == () and d["s_wheel"].shape == (2,)
    with pytest.raises(ValueError, match="same shape"):
        table.lookup_arrays([0.0, 0.001], [0.0, 0.0, 0.0])
    with pytest.raises(wr.OutOfRangeError):
        table.lookup_arrays([0.0, 0.5], out_of_table="error")


@settings(max_examples=200, deadline=None)
@given(st.floats(-0.015, 0.015), st.floats(-0.025, 0.025))
def test_normals_are_unit_and_points_are_finite(y, yaw):
    t = _TABLE
    r = t.lookup(y=y, yaw=yaw)
    for p in (r.right, r.left):
        assert abs(np.linalg.norm(p.normal) - 1.0) < 1e-15
        assert np.isfinite(p.position).all() and math.isfinite(p.contact_angle)
        if p.second is not None:
            assert abs(np.linalg.norm(p.second.normal) - 1.0) < 1e-15
            assert 0.0 <= p.second_gap < 0.0013


_TABLE = wr._synthetic_table(Y, YAW)


# ----------------------------------------------------------------------------- HDF5 files

_WRITER = """
import json, sys
import numpy as np
import wheelrail as wr
t = wr._synthetic_table(np.linspace(-0.012, 0.012, 49), np.linspace(-0.02, 0.02, 9))
t.save(sys.argv[1])
fields = {"z": t.field("z").tolist(), "y": t.y.tolist(), "yaw": t.yaw.tolist()}
for side in ("right", "left"):
    for name in ("s_wheel", "contact_angle", "second_gap", "position", "normal_2"):
        fields[side + "/" + name] = t.field(name, side).tolist()
    fields[side + "/jump"] = t.jump_codes(side).tolist()
fields["model_json"] = t.model_json
print(json.dumps(fields))
"""

_READER = """
import importlib.abc, json, sys

class _NoWheelrail(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "wheelrail" or name.startswith("wheelrail."):
            raise ImportError("wheelrail must not be imported by the h5py reader")
        return None

sys.meta_path.insert(0, _NoWheelrail())
import h5py
import numpy as np

out = {}
with h5py.File(sys.argv[1], "r") as f:
    out["attrs"] = {k: (v if isinstance(v, str) else v.item()) for k, v in f.attrs.items()}
    out["units"] = {k: f[k].attrs["units"] for k in ("y", "yaw", "z", "right/contact_angle",
                                                    "left/normal", "left/curvature_rail_2")}
    out["z"] = f["z"][()].tolist()
    out["y"] = f["y"][()].tolist()
    out["yaw"] = f["yaw"][()].tolist()
    for side in ("right", "left"):
        for name in ("s_wheel", "contact_angle", "second_gap", "position", "normal_2"):
            out[side + "/" + name] = f[side][name][()].tolist()
        out[side + "/jump"] = f[side]["jump"][()].tolist()
        out[side + "/has_second.dtype"] = str(f[side]["has_second"].dtype)
assert "wheelrail" not in sys.modules, "h5py pulled in wheelrail"
out["wheelrail_imported"] = "wheelrail" in sys.modules
print(json.dumps(out))
"""


def _run(code, *args):
    res = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code), *args],
        capture_output=True,
        text=True,
        check=False,
    )
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout)


def test_h5py_reads_a_table_without_wheelrail(tmp_path):
    # Written in one interpreter that imports wheelrail; read in a clean interpreter where
    # importing wheelrail is blocked (this test process has imported wheelrail already).
    path = str(tmp_path / "synthetic.h5")
    want = _run(_WRITER, path)
    got = _run(_READER, path)
    assert got["wheelrail_imported"] is False
    attrs = got["attrs"]
    assert attrs["format"] == "wheelrail-contact-table"
    assert attrs["format_version"] == 1
    assert attrs["created_by"].startswith("wheelrail-core ")
    assert json.loads(attrs["model_json"]) == json.loads(want["model_json"])
    assert attrs["jump_threshold"] == 1e-3 and "SI units" in attrs["conventions"]
    assert got["units"] == {
        "y": "m",
        "yaw": "rad",
        "z": "m",
        "right/contact_angle": "rad",
        "left/normal": "1",
        "left/curvature_rail_2": "1/m",
    }
    assert got["right/has_second.dtype"] == "uint8"
    for key, value in want.items():
        if key != "model_json":
            # JSON floats round-trip exactly, so this is a bit-for-bit comparison
            assert got[key] == value, key


def test_python_round_trip_is_exact(tmp_path, table):
    path = tmp_path / "t.h5"
    table.save(path)
    back = wr.ContactTable.load(str(path))
    assert back.shape == table.shape and back.meta == table.meta
    for side in ("right", "left"):
        for name in ("s_wheel", "position", "second_gap", "has_second", "contact_angle_2"):
            np.testing.assert_array_equal(back.field(name, side), table.field(name, side))
        np.testing.assert_array_equal(back.jump_codes(side), table.jump_codes(side))
    r1, r2 = table.lookup(0.0063, 0.004), back.lookup(0.0063, 0.004)
    assert (r1.z, r1.left.s_wheel, r1.left.second_gap) == (r2.z, r2.left.s_wheel, r2.left.second_gap)


def test_a_copy_written_by_h5py_loads(tmp_path, table):
    # The format can be produced by other tools: copy every dataset and attribute with h5py.
    src, dst = tmp_path / "src.h5", tmp_path / "dst.h5"
    table.save(src)
    with h5py.File(src, "r") as a, h5py.File(dst, "w") as b:
        for k, v in a.attrs.items():
            b.attrs[k] = v
        for name in ("y", "yaw", "z", "roll", "right", "left"):
            a.copy(name, b)
    back = wr.ContactTable.load(dst)
    np.testing.assert_array_equal(back.field("normal", "left"), table.field("normal", "left"))


def test_corrupt_files_raise_file_format_error(tmp_path, table):
    path = tmp_path / "t.h5"
    table.save(path)
    data = path.read_bytes()
    cut = tmp_path / "cut.h5"
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(wr.FileFormatError, match="truncated or corrupt") as e:
        wr.ContactTable.load(cut)
    assert str(cut) in str(e.value)

    missing = tmp_path / "missing.h5"
    missing.write_bytes(data)
    with h5py.File(missing, "a") as f:
        del f["left/contact_angle"]
    with pytest.raises(wr.FileFormatError, match=r"dataset 'left/contact_angle' is missing"):
        wr.ContactTable.load(missing)

    nan = tmp_path / "nan.h5"
    nan.write_bytes(data)
    with h5py.File(nan, "a") as f:
        f["right/s_rail"][3, 4] = np.nan
    with pytest.raises(wr.FileFormatError, match=r"'right/s_rail' holds NaN at \[3, 4\]"):
        wr.ContactTable.load(nan)

    foreign = tmp_path / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f["y"] = np.arange(3.0)
    with pytest.raises(wr.FileFormatError, match="not a wheelrail contact table"):
        wr.ContactTable.load(foreign)

    with pytest.raises(OSError):
        wr.ContactTable.load(tmp_path / "does-not-exist.h5")
    assert os.path.exists(path)


def test_verify_checks_a_table_against_its_geometry():
    """Issue 11: a table is checked against the geometry it is used with (stored model,
    points on the profiles, five nodes recomputed by the rigid solver)."""
    ws = wr.Wheelset(wr.WheelProfile.builtin("S1002"), nominal_radius=0.46, flange_back_spacing=1.360)
    rail = wr.RailProfile.builtin("UIC60")
    tr = wr.Track(rail, gauge=1.435, cant=1 / 40)
    geom = wr.ContactGeometry(ws, tr)
    t = wr.ContactTable.generate(ws, tr, y=np.linspace(-0.006, 0.006, 7), yaw=np.array([0.0]), progress=False)
    t.verify(geom)
    other = wr.ContactGeometry(ws, wr.Track(rail, gauge=1.437, cant=1 / 40))
    with pytest.raises(wr.TableError, match="model_json"):
        t.verify(other)
    # the synthetic table belongs to no real geometry
    with pytest.raises(wr.TableError):
        wr._synthetic_table(Y, YAW).verify(geom)
