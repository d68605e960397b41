"""``afc-studio design PROJECT`` in-process: exit codes, JSON figures and the table."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from afc_studio.cli import main
from afc_studio.design.preliminary import preliminary_design
from afc_studio.project import load_project, save_project

REQUIRED = ("capacity_t_h", "resistance_loaded_N_per_m", "resistance_unloaded_N_per_m",
            "bend_angle_rad_per_m", "F0_kN", "Fu_kN", "power_demand_kW", "drive_power_kW",
            "power_ratio_K", "friction_bend_mu",
            "length_m", "slack_point", "max_static_tension_kN", "chain_safety_factor", "selection")


def test_design_json(example_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "design.json"
    assert main(["design", str(example_path), "--json", str(out)]) == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    assert set(REQUIRED) <= set(data)
    assert set(data["checks"][0]) == {"name", "value", "unit", "limit", "passed", "margin", "detail",
                                     "applicable"}
    result = preliminary_design(load_project(example_path))
    assert data["power_demand_kW"] == pytest.approx(result.power_demand_W / 1e3)
    assert data["drive_power_kW"] == pytest.approx([p / 1e3 for p in result.drive_power_W])
    assert sum(data["drive_power_kW"]) == pytest.approx(data["power_demand_kW"])
    assert data["slack_point"] in ("head", "tail", "both")
    assert data["max_static_tension_kN"] == pytest.approx(data["tensions_kN"]["entering_head"]
                                                          + data["pretension_kN"])
    selection = data["selection"]
    for part in ("motor", "coupler", "gearbox", "sprocket"):
        for drive in ("head", "tail"):
            assert selection[drive][part]["item"] and selection[drive][part]["reason"]
    assert selection["chain"]["record"]["breaking_force_kN"] >= (
        data["required_chain_safety_factor"] * data["max_static_tension_kN"])


def test_design_table_and_overrides(example_path: Path, tmp_path: Path,
                                    capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["design", str(example_path), "--choose", "motor=YBSS2-1000G"]) == 0
    out = capsys.readouterr().out
    assert "power demand P" in out and "kW" in out and "kN" in out and "t/h" in out
    assert "head.motor     YBSS2-1000G (override)" in out
    out_json = tmp_path / "d.json"
    args = ["design", str(example_path), "--choose", "head.motor=YBSS2-1000G", "--json", str(out_json)]
    assert main(args) == 0
    data = json.loads(out_json.read_text(encoding="utf-8"))
    assert data["selection"]["head"]["motor"]["overridden"] is True
    assert data["selection"]["tail"]["motor"]["overridden"] is False


@pytest.mark.parametrize("extra, message", [
    (["--choose", "motor"], "write PART=NAME"),
    (["--choose", "wheel=X"], "override 'wheel': not a component"),
    (["--choose", "chain=X"], "chain = 'X': not in the catalog's chains"),
])
def test_bad_choices_exit_2(example_path: Path, extra: list[str], message: str,
                            capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["design", str(example_path), *extra]) == 2
    assert message in capsys.readouterr().err


def test_bad_projects_exit_2(example_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["design", str(tmp_path / "missing.afc")]) == 2
    assert "cannot read the file" in capsys.readouterr().err
    project = load_project(example_path)
    project.conveyor.installation_angle_deg = 25.0
    steep = tmp_path / "steep.afc"
    save_project(project, steep)
    assert main(["design", str(steep)]) == 2
    assert "installation_angle_deg" in capsys.readouterr().err


def test_corrupt_catalog_exits_1(example_path: Path, isolated_user_data: Path,
                                 capsys: pytest.CaptureFixture[str]) -> None:
    isolated_user_data.mkdir(parents=True, exist_ok=True)
    (isolated_user_data / "catalog.sqlite").write_bytes(b"\x00" * 10 + b"junk" * 50)
    assert main(["design", str(example_path)]) == 1
    assert "catalog.sqlite: not an SQLite database" in capsys.readouterr().err


def test_design_for_another_layout_keys_the_selection_by_drive(example_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "2+1.json"
    assert main(["design", str(example_path), "--layout", "2+1", "--json", str(out)]) == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    selection = data["selection"]
    assert selection["layout"] == "2+1" and "head" not in selection
    for drive in ("head1", "head2", "tail"):
        assert selection[drive]["motor"]["item"] and selection[drive]["motor"]["need"]["unit"] == "kW"
    # The project's own design (1+1) beside the design of the selected 2+1 train.
    assert data["layout"] == "1+1" and data["drive_names"] == ["head", "tail"]
    chosen = data["selected_design"]
    assert chosen["layout"] == "2+1" and chosen["drive_names"] == ["head1", "head2", "tail"]
    assert chosen["chain_mass_per_m_kg"] == selection["chain"]["record"]["mass_per_m_kg"]
    assert sum(chosen["drive_power_kW"]) == pytest.approx(chosen["power_demand_kW"])
    assert "Head2 drive installed / demanded power" in {c["name"] for c in data["selected_checks"]}
    proposal = data["proposed_layout"]
    assert proposal["layout"] == "1+1" and [o["layout"] for o in proposal["options"]] == [
        "1+0", "1+1", "2+1", "2+2"]


def test_design_prints_the_proposal_and_the_oversize_warnings(example_path: Path, tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    from catalog_ladder import small_face

    small = tmp_path / "small.afc"
    save_project(small_face(example_path), small)
    assert main(["design", str(small), "--choose", "motor=YBSS2-1000G", "--voltage", "1140"]) == 0
    out = capsys.readouterr().out
    assert "per drive head / tail (1+1)" in out
    assert "WARNING head.motor: oversized: rated power 1000 kW is" in out and "chosen by the user" in out
    assert "proposed layout 1+0: at most" in out
    assert "selected power train (1+1, 1140 V), designed with its chain of" in out
    assert main(["design", str(small), "--layout", "1+0", "--json", str(tmp_path / "one.json")]) == 0
    data = json.loads((tmp_path / "one.json").read_text(encoding="utf-8"))
    assert list(data["selection"]) == ["complete", "layout", "warnings", "chain", "chain_grade", "head"]
    assert data["selected_design"]["power_ratio_K"] is None


def test_bad_layouts_and_voltages_exit_2(example_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as parsing:
        main(["design", str(example_path), "--layout", "3+1"])
    assert parsing.value.code == 2 and "argument --layout: invalid choice: '3+1'" in capsys.readouterr().err
    assert main(["design", str(example_path), "--voltage", "999"]) == 2
    assert ("supply_voltage_V = 999 V: the catalog has no 50 Hz motor at that line voltage"
            in capsys.readouterr().err)


def test_design_prints_the_reasons_worded_in_english(example_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    """The reasons are phrases (templates and values) now; the table prints them word for word
    as the sentences it printed before."""
    chain = ("lightest chain (172.9 kg/m) that is strong enough: breaking force 4433 kN / maximum "
             "static tension 772 kN = safety factor 5.75 ≥ required 5 (2 strands share it equally, "
             "386 kN each against 2217 kN per strand); fatigue S-N curve of 'grade C': Δσ_ref 100 MPa "
             "at 120000 cycles, m = 3, limit 20 MPa")
    gearbox = ("smallest that gives the target chain speed ± 10 %, with every drive's no-load chain "
               "speed within 1 % of the others': ratio 28.39 with pitch radius 0.2829 m "
               "gives 1.554 m/s at 1489 r/min, +1.1 % from the target 1.537 m/s; rated output 200 kN·m ≥ "
               "motor torque × ratio × η = 177 kN·m")
    coupler = "valve-regulated, smallest that fits: rated 619–1033 kW at 1489 r/min covers the 1000 kW motor"
    sprocket = ("takes the 42x146 twin C, 6 teeth; pitch radius 0.2829 m gives the chain speed closest "
                "to 1.537 m/s")
    assert main(["design", str(example_path)]) == 0
    lines = [line.strip() for line in capsys.readouterr().out.splitlines()]
    assert {chain, gearbox, coupler, sprocket} <= set(lines)
    forced = ["--choose", "chain=26x92 single C", "--choose", "head.motor=YBS-30/660",
              "--choose", "gearbox=PKPL-65Z", "--choose", "tail.sprocket=42x146-T6"]
    assert main(["design", str(example_path), *forced]) == 0
    lines = [line.strip() for line in capsys.readouterr().out.splitlines()]
    assert ("chosen by the user; rated 30 kW < 1.15 × 627 kW = 721 kW, 660 V 50 Hz (the supply is "
            "3300 V 50 Hz) — does not fit") in lines
    assert "chosen by the user; does not take the 26x92 single C; pitch radius 0.2829 m" in lines
    weak = ("chosen by the user; breaking force 850 kN / maximum static tension 625 kN = safety factor 1.36 "
            "< required 5 (single strand) — too weak; fatigue")
    oversized = ("— oversized: rated output torque 200 kN·m is 37.26 × the 5.367 kN·m needed "
                 "(more than 2 ×); chosen by the user")
    assert any(line.startswith(weak) for line in lines)
    assert any(line.endswith(oversized) for line in lines)
