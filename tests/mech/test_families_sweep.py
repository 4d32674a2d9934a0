"""Sweeps: grids, the results store, resume, timeouts, Dask (2 processes), a killed worker.

Expected structures are hand-derived: a four-bar with a = c, b = d is a parallelogram
linkage (two modes, parallelogram and anti-parallelogram); a generic Grashof four-bar
(s + l < p + q) has one algebraic mode with two real circuits, a non-Grashof one a single
circuit.
"""

import json
import os
import signal
from fractions import Fraction

import pytest
import sympy as sp

from mechanisms.errors import ParameterError
from mechanisms.families.grid import MAX_POINTS, Grid, parse_axis
from mechanisms.families.runner import need_extra, sweep
from mechanisms.cli import main

distributed = pytest.importorskip("distributed")     # the [sweep] extra is part of [test]

FB = {"ground": 4, "crank": 2, "coupler": 4, "rocker": 2}


def test_axes_are_exact_rationals():
    name, values = parse_axis("a1=0:1:4")
    assert name == "a1" and values == (0, sp.Rational(1, 3), sp.Rational(2, 3), 1)
    assert parse_axis("L1=30,35,81/2")[1] == (30, 35, sp.Rational(81, 2))
    assert parse_axis("x=1/3:1/3:1")[1] == (sp.Rational(1, 3),)


@pytest.mark.parametrize("item, words", [
    ("a1=5:1:3", "empty or inverted"), ("a1=1:1:3", "empty or inverted"),
    ("a1=1:2:0", "empty"), ("a1=1:2", "lo:hi:n"), ("a1=", "--vary expects"),
    ("a1=1,,2", "empty value"), ("a1=1,x", "exact number"), ("a1=1,1", "twice")])
def test_bad_axes(item, words):
    with pytest.raises(ParameterError, match=words):
        parse_axis(item)


def test_grid_bad_parameters_and_limit():
    with pytest.raises(ParameterError, match="unknown parameter 'zz'"):
        Grid.build({"zz": "1:2:2"}, {}, FB)
    with pytest.raises(ParameterError, match="both fixed"):
        Grid.build({"crank": "1:2:2"}, {"crank": 3}, FB)
    with pytest.raises(ParameterError, match="--yes"):
        Grid.build({"crank": f"1:2:{MAX_POINTS + 1}"}, {}, FB)
    assert len(Grid.build({"crank": f"1:2:{MAX_POINTS + 1}"}, {}, FB, confirm=True)) > MAX_POINTS


def test_random_samples_reproducible_and_in_box():
    a = Grid.build({"crank": "1:2:2", "coupler": "3,7/2"}, {}, FB, sample=20, seed=3)
    b = Grid.build({"crank": "1:2:2", "coupler": "3,7/2"}, {}, FB, sample=20, seed=3)
    c = Grid.build({"crank": "1:2:2", "coupler": "3,7/2"}, {}, FB, sample=20, seed=4)
    assert a.points() == b.points() != c.points() and len(a) == 20
    for _, p in a.points():
        assert 1 <= p["crank"] <= 2 and 3 <= p["coupler"] <= sp.Rational(7, 2)
        assert p["ground"] == 4 and isinstance(p["crank"], sp.Rational)


def test_missing_extra_says_how_to_install():
    with pytest.raises(ParameterError, match=r"pip install 'trigfactor\[sweep\]'"):
        need_extra("a_module_that_is_not_installed")


@pytest.fixture(scope="module")
def client():
    import dask
    from distributed import Client, LocalCluster
    with dask.config.set({"distributed.scheduler.allowed-failures": 1,
                          "distributed.worker.daemon": False}):
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                               dashboard_address=":0", silence_logs=40)
        cl = Client(cluster)
    yield cl
    cl.close()
    cluster.close()


def _lines(path):
    with open(os.path.join(path, "results.jsonl")) as fh:
        return [json.loads(x) for x in fh if x.strip()]


def test_sweep_on_dask_resume_and_api(client, tmp_path):
    out = str(tmp_path / "sw")
    # crank 2 -> parallelogram (a = c = 4, b = d = 2); crank 1: s + l = 1 + 4 < 2 + 4,
    # Grashof: two circuits; crank 3: s + l = 2 + 4 = 6 < 3 + 4, Grashof: two circuits
    res = sweep("four-bar", {"crank": "1:3:3"}, {"coupler": 4, "rocker": 2}, out=out,
                executor=client, progress=False)
    assert (res.computed, res.resumed, res.failed) == (3, 0, 0)
    recs = _lines(out)
    assert [r["index"] for r in recs] == [0, 1, 2]
    assert [r["parameters"]["crank"] for r in recs] == ["1", "2", "3"]
    assert recs[0]["parameters"] == {"ground": "4", "crank": "1", "coupler": "4", "rocker": "2"}
    assert [r["modes"] for r in recs] == [[1], [1, 1], [1]]
    assert {n for _, n, _ in recs[1]["signature"][:2]} == {"parallelogram",
                                                          "anti-parallelogram"}
    assert recs[0]["signature"][-1] == ["circuits", 2]
    for r in recs:
        assert {"parameters", "status", "signature", "modes", "seconds"} <= set(r)
    again = sweep("four-bar", {"crank": "1:3:3"}, {"coupler": 4, "rocker": 2}, out=out,
                  executor=client, progress=False)
    assert (again.computed, again.resumed) == (0, 3) and len(_lines(out)) == 3
    df = again.to_dataframe()
    assert list(df["crank"]) == ["1", "2", "3"] and list(df["status"]) == ["ok"] * 3
    sigs = again.signatures()
    assert sum(s["count"] for s in sigs) == 3 and len(sigs) == 2
    summary = json.load(open(os.path.join(out, "summary.json")))
    assert summary["points"] == 3 and summary["resumed"] == 3
    again.plot(str(tmp_path / "strip.png"))
    from PIL import Image
    assert Image.open(tmp_path / "strip.png").size[0] > 300


def test_timeout_then_retry_failed(client, tmp_path):
    out = str(tmp_path / "to")
    res = sweep("four-bar", {"crank": "3"}, {}, out=out, executor=client, timeout=0.001,
                progress=False)
    assert res.records[0]["status"] == "timeout" and res.failed == 1
    res = sweep("four-bar", {"crank": "3"}, {}, out=out, executor=client, progress=False)
    assert (res.computed, res.resumed) == (0, 1)            # failures kept without the flag
    res = sweep("four-bar", {"crank": "3"}, {}, out=out, executor=client, progress=False,
                retry_failed=True)
    assert res.computed == 1 and res.records[0]["status"] == "ok"
    assert len(_lines(out)) == 1                              # finalised: last record kept


def test_points_that_cannot_be_assembled_are_answers_not_failures(client, tmp_path):
    # ground 9 with crank = coupler = rocker = 1: 1 + 1 + 1 < 9, no configuration at all;
    # crank 4: s + l = 1 + 9 > 4 + 1 as well -- both refused by the plug-in
    out = str(tmp_path / "inv")
    fixed = {"ground": 9, "coupler": 1, "rocker": 1}
    res = sweep("four-bar", {"crank": "1,4"}, fixed, out=out, executor=client, progress=False)
    assert [r["invalid"] for r in res.records] == [True, True]
    assert (res.failed, res.invalid) == (0, 2)
    assert res.summary()["failed"] == 0 and res.summary()["invalid"] == 2
    again = sweep("four-bar", {"crank": "1,4"}, fixed, out=out, executor=client,
                  progress=False, retry_failed=True)
    assert (again.computed, again.resumed, again.invalid) == (0, 2, 2)


def test_killed_worker_every_point_once(client, tmp_path):
    out = str(tmp_path / "kill")
    pids = client.run(os.getpid)
    killed = []

    def kill_one(rec):
        if not killed:          # a point has finished: the others are in flight or queued
            pid = next(iter(pids.values()))
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    res = sweep("four-bar", {"crank": "1,3/2,5/2,3"}, {}, out=out, executor=client,
                progress=False, on_record=kill_one)
    assert killed
    recs = _lines(out)
    assert sorted(r["index"] for r in recs) == list(range(4))
    assert len({r["key"] for r in recs}) == 4
    assert all(r["status"] == "ok" for r in recs), [r["message"] for r in recs]
    assert res.failed == 0


def test_cli_bad_input_one_line_nothing_overwritten(client, tmp_path, capsys):
    out = str(tmp_path / "cli")
    assert main(["sweep", "four-bar", "--vary", "crank=2", "--out", out, "--scheduler",
                 client.scheduler.address, "--no-progress", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert {"points", "computed", "resumed", "failed", "signatures"} <= set(doc)
    assert doc["points"] == 1 and doc["signatures"][0]["count"] == 1
    before = {f: open(os.path.join(out, f), "rb").read() for f in sorted(os.listdir(out))}
    cases = [
        (["--vary", "crank=3"], "another grid"),
        (["--vary", "crank=2", "--set", "rocker=3"], "another grid"),
        (["--vary", "zz=1:2:2"], "unknown parameter"),
        (["--vary", "crank=1:2:2", "--set", "crank=2"], "both fixed"),
        (["--vary", "crank=3:1:2"], "inverted"),
        (["--vary", f"crank=1:2:{MAX_POINTS + 1}"], "--yes"),
    ]
    for extra, words in cases:
        assert main(["sweep", "four-bar", *extra, "--out", out, "--no-progress"]) == 1
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0], err
    assert main(["sweep", "rr-parallelogram", "--vary", "leg=2", "--out", out]) == 1
    assert "another linkage" in capsys.readouterr().err
    after = {f: open(os.path.join(out, f), "rb").read() for f in sorted(os.listdir(out))}
    assert after == before


def test_unreachable_scheduler_is_one_line(tmp_path, capsys):
    import time
    t0 = time.monotonic()
    assert main(["sweep", "four-bar", "--vary", "crank=2", "--scheduler",
                 "tcp://127.0.0.1:9", "--out", str(tmp_path / "s")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot reach the Dask scheduler" in err[0]
    assert time.monotonic() - t0 < 30


# ------------------------------------------------------------- points never fork the worker

import threading                                                   # noqa: E402

from mechanisms.families.worker import LinkageSource, run_point   # noqa: E402
from mechanisms.linkages.four_bar import FourBar                   # noqa: E402

_BUILD_LOCK = threading.Lock()


class LockedFourBar(FourBar):
    """A four-bar whose build takes a module lock, as library code takes its own locks."""

    def build(self, **params):
        with _BUILD_LOCK:
            pass
        return super().build(**params)


def test_points_do_not_inherit_the_worker_s_locks():
    # A child forked from the worker while another thread holds a lock inherits it held
    # and blocks on it forever (how a sweep doctest hung CI).  The points run in children
    # of a fresh single-threaded server instead, so a lock held here cannot reach them.
    src = LinkageSource("plugin", "locked-four-bar", plugin=LockedFourBar())
    holder_ready, release = threading.Event(), threading.Event()

    def hold():
        with _BUILD_LOCK:
            holder_ready.set()
            release.wait(60)
    holder = threading.Thread(target=hold)
    holder.start()
    holder_ready.wait(10)
    try:
        recs = [run_point(src, k, {n: str(v) for n, v in FB.items()}, timeout=30)
                for k in range(2)]                          # the server's own point, a child
    finally:
        release.set()
        holder.join()
    assert [r["status"] for r in recs] == ["ok", "ok"], recs
    assert recs[0]["modes"] == recs[1]["modes"] == [1, 1]
