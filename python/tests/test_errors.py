"""The exception tree (DESIGN.md section 4)."""

import pytest

import wheelrail as wr


def test_exception_tree():
    for cls in (wr.ProfileError, wr.FileFormatError, wr.OutOfRangeError, wr.TableError):
        assert issubclass(cls, wr.WheelRailError)
        assert issubclass(cls, ValueError)
    for cls in (wr.ConvergenceError, wr.SimulationError, wr.InternalError):
        assert issubclass(cls, wr.WheelRailError)
        assert issubclass(cls, RuntimeError)
    assert wr.__version__ == "0.1.0"


def test_internal_error_from_a_panic():
    # a Rust panic in any entry point is InternalError (a WheelRailError), never pyo3's
    # PanicException (a BaseException); the hidden _panic_for_test panics on purpose
    try:
        wr._core._panic_for_test()
    except wr.WheelRailError as e:
        assert type(e) is wr.InternalError
        assert str(e) == (
            "internal error in wheelrail (please report): deliberate panic from _panic_for_test"
        )
    else:  # pragma: no cover
        raise AssertionError("no error")
    assert "_panic_for_test" not in wr.__all__


def test_classes_created_once():
    # the Rust side raises the very classes the package exports (created once at import)
    try:
        wr.online_contact(
            wr.Wheelset(wr.WheelProfile.builtin("S1002")),
            wr.Track(wr.RailProfile.builtin("UIC60")),
            y=float("nan"),
        )
    except wr.OutOfRangeError as e:
        assert type(e) is wr._core.OutOfRangeError
        assert "y = NaN" in str(e)


def test_every_bad_option_string_raises_the_same_error():
    """Issue 12: every string option parses through one conversion, so a bad string always
    raises OutOfRangeError "unknown <option> '<value>'; valid values: ..."."""
    import numpy as np

    ws = wr.Wheelset(wr.WheelProfile.builtin("S1002"))
    tr = wr.Track(wr.RailProfile.builtin("UIC60"))
    geom = wr.ContactGeometry(ws, tr)
    table = wr.ContactTable.generate(ws, tr, y=np.linspace(-0.004, 0.004, 3),
                                     yaw=np.array([0.0]), progress=False)
    cfg = wr.scenarios.flange_climb()
    cases = [
        ("side", lambda: geom.wheel_section("middle")),
        ("side", lambda: table.jump_mask("middle")),
        ("side", lambda: cfg.section("middle", 0.0, 0.0, 0.0)),
        ("out_of_table", lambda: table.lookup(0.0, out_of_table="middle")),
        ("contact mode", lambda: wr.simulate(cfg, mode="middle", t_end=1e-3)),
        ("contact mode", lambda: wr.WheelsetContact(ws, tr, mode="middle")),
        ("switching", lambda: setattr(cfg, "switching", "middle")),
        ("seeding", lambda: wr.WheelsetContact(ws, tr, "online", seeding="middle")),
        ("table_exit", lambda: setattr(cfg, "table_exit", "middle")),
        ("grid", lambda: wr.fastsim(6e-3, 4e-3, 1e-3, 0, 0, 1e5, 0.3, grid="middle")),
        ("bound", lambda: wr.fastsim(6e-3, 4e-3, 1e-3, 0, 0, 1e5, 0.3, bound="middle")),
        ("flexibility", lambda: wr.fastsim(6e-3, 4e-3, 1e-3, 0, 0, 1e5, 0.3,
                                           flexibility="middle")),
        ("units", lambda: wr.WheelProfile.builtin("S1002").to_csv("/tmp/x.csv", units="middle")),
    ]
    for option, call in cases:
        with pytest.raises(wr.OutOfRangeError) as info:
            call()
        msg = str(info.value)
        assert msg.startswith(f'unknown {option} "middle"; valid values: '), (option, msg)
