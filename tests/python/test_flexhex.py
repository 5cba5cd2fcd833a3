"""The Python module on a generated prism: the whole job in all three modes, the analysis,
errors, and the arrays through meshio. Run by ctest (python.bindings) with
PYTHONPATH=build/python."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

import flexhex

TARGET = 1000


@pytest.fixture(scope="module")
def prism(tmp_path_factory):
    path = tmp_path_factory.mktemp("prism") / "prism.hexex"
    flexhex.generate_prism(str(path), 3)
    return str(path)


@pytest.fixture(scope="module")
def meshes(prism):
    return {mode: flexhex.hexmesh(prism, target=TARGET, mode=mode)
            for mode in ("fixed", "flexible", "padded")}


@pytest.mark.parametrize("mode", ["fixed", "flexible", "padded"])
def test_hexmesh_arrays(meshes, mode):
    m = meshes[mode]
    assert m.valid
    assert m.vertices.dtype == np.float64 and m.vertices.ndim == 2
    assert m.vertices.shape[1] == 3 and m.vertices.shape[0] > 0
    assert m.hexes.dtype == np.int64 and m.hexes.ndim == 2 and m.hexes.shape[1] == 8
    assert m.quality.dtype == np.float64 and m.quality.shape == (m.hexes.shape[0],)
    assert m.block.shape == (m.hexes.shape[0],)
    assert m.hexes.min() >= 0 and m.hexes.max() < m.vertices.shape[0]
    # Every vertex is used, and no hex repeats a corner.
    assert np.unique(m.hexes).size == m.vertices.shape[0]
    assert all(np.unique(h).size == 8 for h in m.hexes)
    assert (m.quality > 0).all()
    assert np.isfinite(m.vertices).all()


@pytest.mark.parametrize("mode", ["fixed", "flexible", "padded"])
def test_hexmesh_report(meshes, prism, mode):
    m = meshes[mode]
    r = m.report
    assert r["file"] == prism
    assert r["output"] is None
    assert r["mode"] == mode
    assert r["objective_kind"] == "arc"
    assert r["target"] == TARGET
    assert r["hexes"] == m.hexes.shape[0]
    assert r["vertices"] == m.vertices.shape[0]
    assert r["verified"] is True and r["valid"] is True
    assert math.isclose(r["quality"]["min_scaled_jacobian"], m.quality.min(), rel_tol=1e-12)
    assert r["quality"]["non_positive"] == 0
    cert = r["jacobian_certificate"]
    assert cert["certified"] == m.hexes.shape[0]
    assert cert["negative"] == 0 and cert["uncertified"] == 0
    assert set(r["seconds"]) >= {"prepare", "quantize", "place", "improve", "certify", "total"}
    # The target is a hex count: the mesh is within a factor of two of it.
    assert TARGET / 2 < r["hexes"] < 2 * TARGET


def test_fixed_keeps_the_valence3_edge(meshes):
    # The prism's one interior singular chain has valence 3: fixed mode keeps it.
    valences = meshes["fixed"].report["interior_edge_valence"]
    assert valences.get("3", 0) > 0


def test_report_matches_cli(prism, tmp_path):
    # The module and `flexhex hexmesh --json` share one report builder: the same keys.
    cli = os.environ.get("FLEXHEX_CLI")
    if not cli:
        pytest.skip("FLEXHEX_CLI not set")
    out = tmp_path / "m.vtk"
    run = subprocess.run([cli, "hexmesh", prism, "--target", str(TARGET), "--mode", "flexible",
                          "-o", str(out), "--json"], capture_output=True, text=True, check=True)
    from_cli = json.loads(run.stdout)
    from_python = flexhex.hexmesh(prism, target=TARGET, mode="flexible", output=str(out)).report
    assert list(from_cli) == list(from_python)
    for key in ("hexes", "vertices", "objective", "interior_edge_valence", "output"):
        assert from_cli[key] == from_python[key]


def test_output_written(prism, tmp_path):
    out = tmp_path / "mesh.vtu"
    m = flexhex.hexmesh(prism, target=TARGET, mode="flexible", output=str(out))
    assert m.report["output"] == str(out)
    assert out.stat().st_size > 0


def test_info(prism):
    i = flexhex.info(prism)
    assert isinstance(i, dict)
    assert i["file"] == prism
    assert i["tets"] > 0 and i["vertices"] > 0
    assert i["singular_edges"]["interior"] == {"-1": i["singular_edges"]["interior"]["-1"]}
    assert i["singular_edges"]["interior"]["-1"] > 0
    assert i["blocks_from_walls"] == 3
    assert i["aligned"] is True and i["exactly_seamless"] is True


def test_missing_file():
    with pytest.raises(flexhex.Error) as e:
        flexhex.info("/nonexistent/missing.hexex")
    assert e.value.code == flexhex.ErrorCode.IO
    assert "missing.hexex" in str(e.value)
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh("/nonexistent/missing.hexex", target=TARGET)
    assert e.value.code == flexhex.ErrorCode.IO


def test_parse_error_carries_line(tmp_path):
    bad = tmp_path / "bad.hexex"
    bad.write_text("2\n0 0 0\n1 1\n")
    with pytest.raises(flexhex.Error) as e:
        flexhex.info(str(bad))
    assert e.value.code == flexhex.ErrorCode.PARSE
    assert e.value.file == str(bad) and e.value.line > 0


def test_bad_options(prism):
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(prism, target=TARGET, mode="sideways")
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT
    with pytest.raises(flexhex.Error):
        flexhex.hexmesh(prism)  # neither target nor coarsest
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(prism, target=float("nan"))
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT
    with pytest.raises(flexhex.Error):
        flexhex.hexmesh(prism, target=1e13)  # above max_hexes: refused before reading
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(prism, coarsest=True, mode="flexible", cluster_branches=-5)
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(prism, target=TARGET, relax=-1)
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT


def test_branch_and_relax_report(prism):
    # The keys of `quantize --json`, in the hexmesh report too; the prism's lazy loop adds no
    # row, so no relax trial or cluster branch can run (the refusals above show that the
    # keywords reach the options).
    r = flexhex.hexmesh(prism, coarsest=True, mode="flexible", cluster_branches=0, relax=1)
    assert r.report["cluster_branches"] == 0
    assert r.report["cluster_branches_kept"] == 0
    assert r.report["relax_trials"] == 0
    assert r.report["relax_dropped"] == 0


def test_arc_candidate_keyword(prism):
    # The feature objective runs the arc candidate unless told not to; the arc objective never.
    on = flexhex.hexmesh(prism, target=TARGET, objective="feature")
    off = flexhex.hexmesh(prism, target=TARGET, objective="feature", arc_candidate=False)
    arc = flexhex.hexmesh(prism, target=TARGET)
    assert on.report["arc_candidate"]["run"] and not off.report["arc_candidate"]["run"]
    assert not arc.report["arc_candidate"]["run"]
    assert on.report["feature_objective"] <= off.report["feature_objective"] + 1e-9


def test_meshability_retries_keyword(prism):
    # At min_quality 0.5 the prism's one-hex flexible layout is refused; the retries cut its
    # collapse and mesh a finer layout at the same target (tests/unit/test_pipeline.cpp).
    off = flexhex.hexmesh(prism, target=0.01, mode="flexible", min_quality=0.5,
                          meshability_retries=0)
    on = flexhex.hexmesh(prism, target=0.01, mode="flexible", min_quality=0.5)
    assert not off.valid and off.report["meshability_retries"]["runs"] == []
    assert on.valid and on.report["meshability_retries"]["kept"]
    assert on.report["meshability_retries"]["runs"][-1]["valid"]
    assert on.report["hexes"] > off.report["hexes"]
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(prism, target=TARGET, meshability_retries=-1)
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT


def test_generate_prism_valence(tmp_path):
    path = tmp_path / "p5.hexex"
    flexhex.generate_prism(str(path), 5)
    assert flexhex.info(str(path))["singular_edges"]["interior"].get("+1", 0) > 0
    with pytest.raises(flexhex.Error) as e:
        flexhex.generate_prism(str(tmp_path / "p9.hexex"), 9)
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT


def test_meshio_roundtrip(meshes, tmp_path):
    meshio = pytest.importorskip("meshio")
    m = meshes["flexible"]
    mesh = meshio.Mesh(m.vertices, [("hexahedron", m.hexes)],
                       cell_data={"scaled_jacobian": [m.quality]})
    out = tmp_path / "flexible.vtu"
    mesh.write(out)
    back = meshio.read(out)
    np.testing.assert_allclose(back.points, m.vertices)
    np.testing.assert_array_equal(back.cells_dict["hexahedron"], m.hexes)
    np.testing.assert_allclose(back.cell_data["scaled_jacobian"][0], m.quality)


def test_gil_released_during_the_job(prism):
    # While one thread is inside the C++ job, another thread keeps running Python code: its
    # ticks fall inside the job's time window. With the GIL held there would be none (the
    # margins leave room for the moments before and after the C++ call).
    import threading
    import time

    window = {}
    ticks = []

    def job():
        window["start"] = time.perf_counter()
        flexhex.hexmesh(prism, target=20 * TARGET, mode="flexible")
        window["end"] = time.perf_counter()

    worker = threading.Thread(target=job)
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    start, end = window["start"] + 0.02, window["end"] - 0.02
    if end - start < 0.1:
        pytest.skip(f"the job took only {window['end'] - window['start']:.3f} s")
    inside = [t for t in ticks if start < t < end]
    assert len(inside) > 10, (len(inside), end - start)
