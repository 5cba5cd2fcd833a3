"""The module's file jobs and block-structured meshes on generated prisms: sanitize, trace and
hexmesh(block_structured=...), each checked against the CLI's JSON keys where FLEXHEX_CLI is
set, and against what the job must have done (exact output, blocks, layout ids)."""

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import flexhex

PERTURB = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "perturb_hexex.py"


@pytest.fixture(scope="module")
def prism(tmp_path_factory):
    path = tmp_path_factory.mktemp("jobs") / "prism.hexex"
    flexhex.generate_prism(str(path), 5)
    return path


def perturbed(prism, tmp_path, noise):
    out = tmp_path / f"perturbed-{noise:g}.hexex"
    subprocess.run([sys.executable, str(PERTURB), str(prism), str(out), "--noise", str(noise),
                    "--seed", "3"], check=True)
    return out


def cli_json(*args):
    cli = os.environ.get("FLEXHEX_CLI")
    if not cli:
        pytest.skip("FLEXHEX_CLI not set")
    run = subprocess.run([cli, *map(str, args), "--json"], capture_output=True, text=True,
                         check=True)
    return json.loads(run.stdout)


def test_sanitize_exact_input_is_written_unchanged(prism, tmp_path):
    out = tmp_path / "same.hexex"
    r = flexhex.sanitize(str(prism), str(out))
    assert r["sanitized"] is False and r["residual_before"] == 0
    assert out.read_bytes() == prism.read_bytes()


def test_sanitize_perturbed_map_becomes_exact(prism, tmp_path):
    noisy = perturbed(prism, tmp_path, 1e-9)
    assert flexhex.info(str(prism))["exactly_seamless"] is True
    out = tmp_path / "exact.hexex"
    r = flexhex.sanitize(str(noisy), str(out))
    assert r["sanitized"] is True
    assert r["residual_before"] > 0 and r["residual_after"] == 0
    assert r["faces_snapped"] > 0 and r["tets"] == flexhex.info(str(prism))["tets"]
    after = flexhex.info(str(out))
    assert after["exactly_seamless"] is True and after["aligned"] is True
    # The same singular edges by index as the exact original.
    assert after["singular_edges"] == flexhex.info(str(prism))["singular_edges"]
    assert list(r) == list(cli_json("sanitize", noisy, "-o", tmp_path / "cli.hexex"))


def test_sanitize_refuses_far_from_seamless(prism, tmp_path):
    noisy = perturbed(prism, tmp_path, 1e-2)
    out = tmp_path / "never.hexex"
    with pytest.raises(flexhex.Error) as e:
        flexhex.sanitize(str(noisy), str(out))
    assert e.value.code == flexhex.ErrorCode.NOT_SEAMLESS
    assert "face" in e.value.message
    assert not out.exists()
    with pytest.raises(flexhex.Error) as e:
        flexhex.sanitize(str(noisy), str(out), max_residual=float("nan"))
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT


def test_trace_writes_walls_that_tmesh_reads(prism, tmp_path):
    out = tmp_path / "traced.hexex"
    r = flexhex.trace(str(prism), str(out))
    assert r["sanitized"] is False
    assert r["refined_tets"] >= r["input_tets"] > 0
    assert r["wall_facets"] > 0 and r["blocks"] > 0
    # The traced walls are in the file: its analysis counts the same blocks.
    assert flexhex.info(str(out))["blocks_from_walls"] == r["blocks"]
    assert list(r) == list(cli_json("trace", prism, "-o", tmp_path / "cli.hexex"))


def test_trace_sanitizes_first(prism, tmp_path):
    noisy = perturbed(prism, tmp_path, 1e-9)
    out = tmp_path / "traced.hexex"
    r = flexhex.trace(str(noisy), str(out))
    assert r["sanitized"] is True
    assert flexhex.info(str(out))["exactly_seamless"] is True
    with pytest.raises(flexhex.Error) as e:
        flexhex.trace(str(noisy), str(tmp_path / "refused.hexex"), sanitize=False)
    assert e.value.code in (flexhex.ErrorCode.NOT_SEAMLESS, flexhex.ErrorCode.NOT_ALIGNED)


@pytest.mark.parametrize("layout", [1, "coarsest"])
def test_block_structured(prism, tmp_path, layout):
    out = tmp_path / "fine.vtu"
    layout_out = tmp_path / "layout.vtk"
    m = flexhex.hexmesh(str(prism), target=2000, mode="flexible", block_structured=layout,
                        output=str(out), layout_output=str(layout_out))
    r = m.report
    assert m.valid and r["valid"] is True and r["block_structured"] is True
    assert r["layout_target"] == ("coarsest" if layout == "coarsest" else 1)
    assert r["hexes"] == m.hexes.shape[0] and (m.quality > 0).all()
    # Every hex's block is a layout hex, and every layout hex holds hexes.
    blocks = r["layout_blocks"]
    assert blocks > 0 and m.block.min() >= 0 and m.block.max() < blocks
    assert np.unique(m.block).size == blocks
    assert r["output"] == str(out) and out.stat().st_size > 0
    assert r["layout_output"] == str(layout_out) and layout_out.stat().st_size > 0


def test_block_structured_report_matches_cli(prism, tmp_path):
    from_python = flexhex.hexmesh(str(prism), target=2000, mode="flexible",
                                  block_structured=1).report
    from_cli = cli_json("hexmesh", prism, "--block-structured", 1, "--target", 2000, "--mode",
                        "flexible", "-o", tmp_path / "cli.vtk")
    assert list(from_cli) == list(from_python)
    for key in ("layout_blocks", "hexes", "sheets", "max_sheet_count", "valid"):
        assert from_cli[key] == from_python[key]


def test_block_structured_layout_rules(prism):
    # Both rule sets are honoured and reported; the default is the CLI's (refinable).
    for rules in ("refinable", "chord"):
        r = flexhex.hexmesh(str(prism), target=2000, mode="flexible", block_structured=1,
                            layout_rules=rules).report
        assert r["layout_rules"] == rules and r["valid"] is True
    assert flexhex.hexmesh(str(prism), target=2000, mode="flexible",
                           block_structured=1).report["layout_rules"] == "refinable"
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(str(prism), target=2000, block_structured=1, layout_rules="tangent")
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT


def test_block_structured_reports_the_untangler_like_hexmesh(prism):
    # The fine mesh's untangling is reported with the plain job's keys (caps, notes, phases),
    # so that a capped phase is never silent in either.
    plain = flexhex.hexmesh(str(prism), target=2000, mode="flexible").report["improve"]
    blocks = flexhex.hexmesh(str(prism), target=2000, mode="flexible",
                             block_structured=1).report["improve"]
    assert list(blocks) == list(plain)
    assert blocks["method"] == "global" and blocks["hit_cap"] is False
    assert isinstance(blocks["notes"], list) and isinstance(blocks["phases"], list)


def test_block_structured_bad_arguments(prism, tmp_path):
    for bad in ("abc", "1x", ""):
        with pytest.raises(flexhex.Error) as e:
            flexhex.hexmesh(str(prism), target=2000, block_structured=bad)
        assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT
    with pytest.raises(flexhex.Error):
        flexhex.hexmesh(str(prism), block_structured=1)  # no fine target
    with pytest.raises(flexhex.Error):
        flexhex.hexmesh(str(prism), target=2000, layout_output=str(tmp_path / "l.vtk"))


def test_block_structured_same_target_rungs(prism, tmp_path):
    # An unreachable min_quality refuses every attempt, so every same-target rung runs, in the
    # documented order (padded, the cuts in flexible mode, fixed), all at layout target 1;
    # without the ladder the last one is returned, invalid, and the CLI reports the same.
    kw = dict(target=2000, mode="flexible", block_structured=1, min_quality=0.999,
              layout_retries=0)
    r = flexhex.hexmesh(str(prism), layout_cuts=1, **kw).report
    attempts = r["layout_attempts"]
    kinds = [a["kind"] for a in attempts]
    assert kinds[:2] == ["requested", "stricter_mode"] and kinds[-1] == "stricter_mode"
    assert [a["mode"] for a in attempts][:2] == ["flexible", "padded"]
    assert attempts[-1]["mode"] == "fixed" and r["layout_mode"] == "fixed"
    # The valence-5 prism's flexible layout at 1 (5 blocks) collapses no arc, so there is
    # nothing to cut and the cut rung is skipped (measured).
    assert kinds == ["requested", "stricter_mode", "stricter_mode"]
    for a in attempts:
        assert a["layout_target"] == 1 and a["valid"] is False and a["refusal"] != ""
        assert (a["cut_rows"] > 0) == (a["kind"] == "cut")
        if a["kind"] == "cut":
            assert a["mode"] == "flexible"
    assert r["valid"] is False and r["layout_at_requested_target"] is True
    assert r["layout_cuts"] == 1 and r["layout_stricter_modes"] is True
    cli = os.environ.get("FLEXHEX_CLI")
    if cli:  # exit 5: the mesh is refused
        run = subprocess.run([cli, "hexmesh", str(prism), "--block-structured", "1", "--target",
                              "2000", "--mode", "flexible", "--min-quality", "0.999",
                              "--layout-retries", "0", "--layout-cuts", "1", "-o",
                              str(tmp_path / "cli.vtk"), "--json"], capture_output=True,
                             text=True)
        assert run.returncode == 5
        assert [a["kind"] for a in json.loads(run.stdout)["layout_attempts"]] == kinds
    # Rungs off: the requested attempt alone.
    off = flexhex.hexmesh(str(prism), layout_cuts=0, stricter_modes=False, **kw).report
    assert [a["kind"] for a in off["layout_attempts"]] == ["requested"]
    with pytest.raises(flexhex.Error) as e:
        flexhex.hexmesh(str(prism), layout_cuts=-1, **kw)
    assert e.value.code == flexhex.ErrorCode.INVALID_ARGUMENT
