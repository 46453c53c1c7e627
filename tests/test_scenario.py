"""Scenario files: loading, strict validation, overrides and the scenario search path."""

from __future__ import annotations

import dataclasses
import tomllib

import pytest

from tcse_sumo.errors import ConfigError, InputFileError
from tcse_sumo.scenario import (
    SHIPPED_DIR,
    ScenarioConfig,
    list_scenarios,
    load_scenario,
    scenario_dirs,
    with_overrides,
)

TABLES = ("scenario", "sumo", "buildings", "base_station", "time", "vehicles", "radio", "noise",
          "clutter", "gnss", "cosim", "output")


def _shipped(name: str = "paper_road") -> dict:
    with open(SHIPPED_DIR / f"{name}.toml", "rb") as fh:
        return tomllib.load(fh)


def _build(data: dict) -> ScenarioConfig:
    return ScenarioConfig.from_dict(data, SHIPPED_DIR, where="test.toml")


@pytest.mark.parametrize("name", ["paper_road", "paper_road_all10", "urban_grid"])
def test_shipped_scenarios_load(name):
    config = load_scenario(name)
    assert config.name == name
    assert config.path == (SHIPPED_DIR / f"{name}.toml").resolve()
    assert config.sumo.config is not None and config.sumo.config.is_absolute()
    assert config.sumo.config.is_file()
    assert config.buildings.sources and all(p.is_absolute() and p.is_file()
                                            for p in config.buildings.sources)
    data = _shipped(name)
    assert config.base_station.position == tuple(data["base_station"]["position"])
    assert config.time.slot_s == data["time"]["slot_s"]
    assert config.noise.sigma_toa_m == data["noise"]["sigma_toa_m"]
    assert config.clutter.toa_max_m == data["clutter"]["toa_max_m"]
    info = config.run_info()
    assert info.base_station == config.base_station.position
    assert info.noise == config.noise and info.clutter == config.clutter
    # by path too, and to_dict -> from_dict round-trips
    assert load_scenario(SHIPPED_DIR / f"{name}.toml") == config
    again = ScenarioConfig.from_dict(config.to_dict(), SHIPPED_DIR, where="roundtrip")
    assert dataclasses.replace(again, path=config.path) == config


def test_paper_road_matches_the_paper():
    config = load_scenario("paper_road")
    assert config.base_station.position == (50.0, 0.0, 8.0)
    assert config.clutter.toa_max_m == 50.0
    assert config.noise.sigma_toa_m == 0.2 and config.noise.sigma_aoa_deg == 1.0
    assert config.radio.max_order == 1 and config.radio.ground
    assert config.gnss.mode == "entry"


def test_shipped_scenarios_are_listed():
    listed = {name: (path, desc) for name, path, desc in list_scenarios()}
    assert {"paper_road", "paper_road_all10", "urban_grid"} <= set(listed)
    assert listed["paper_road"][0] == SHIPPED_DIR / "paper_road.toml"
    assert listed["paper_road"][1] == _shipped()["scenario"]["description"]


@pytest.mark.parametrize("table", TABLES)
def test_unknown_key_in_any_table(table):
    data = _shipped()
    data.setdefault(table, {})["bogus_key"] = 1
    with pytest.raises(ConfigError) as exc:
        _build(data)
    msg = str(exc.value)
    assert "bogus_key" in msg and table in msg and "test.toml" in msg


def test_unknown_table():
    data = _shipped()
    data["antennas"] = {"count": 2}
    with pytest.raises(ConfigError, match="antennas"):
        _build(data)


def test_unknown_key_in_file_names_file_table_key(tmp_path):
    text = (SHIPPED_DIR / "paper_road.toml").read_text()
    path = tmp_path / "bad.toml"
    path.write_text(text.replace("[noise]", "[noise]\nsigma_doppler = 1.0", 1))
    with pytest.raises(ConfigError) as exc:
        load_scenario(path)
    msg = str(exc.value)
    assert str(path) in msg and "noise" in msg and "sigma_doppler" in msg


@pytest.mark.parametrize("table, key, value", [
    ("noise", "sigma_toa_m", "0.2"),
    ("time", "slot_s", "fast"),
    ("scenario", "seed", 1.5),
    ("scenario", "duration_s", "60"),
    ("radio", "max_order", "2"),
    ("radio", "ground", "yes"),
    ("clutter", "false_alarm_mean", [1.0]),
    ("base_station", "position", "50,0,8"),
    ("cosim", "chunk_steps", 2.5),
    ("gnss", "until_s", "soon"),
    ("buildings", "sources", "one.geojson"),
])
def test_wrong_type_names_the_field(table, key, value):
    data = _shipped()
    data.setdefault(table, {})[key] = value
    with pytest.raises(ConfigError) as exc:
        _build(data)
    assert f"{table}.{key}" in str(exc.value)


@pytest.mark.parametrize("table, key, value", [
    ("noise", "sigma_toa_m", -0.1),
    ("time", "slot_s", 0.0),
    ("clutter", "detection_probability", 1.5),
    ("clutter", "false_alarm_mean", -1.0),
    ("clutter", "toa_max_m", 0.0),
    ("scenario", "duration_s", -5.0),
    ("scenario", "seed", -1),
    ("base_station", "position", [50.0, 0.0]),
    ("base_station", "position", [50.0, 0.0, float("nan")]),
    ("gnss", "mode", "sometimes"),
    ("cosim", "chunk_steps", 0),
    ("output", "format", "xlsx"),
    ("output", "flush_rows", 0),
    ("vehicles", "antenna_height_m", 0.0),
])
def test_bad_value_names_the_field(table, key, value):
    data = _shipped()
    data.setdefault(table, {})[key] = value
    with pytest.raises(ConfigError) as exc:
        _build(data)
    assert key in str(exc.value)


@pytest.mark.parametrize("table", ["sumo", "base_station"])
def test_required_tables(table):
    data = _shipped()
    del data[table]
    with pytest.raises(ConfigError, match=table):
        _build(data)


def test_optional_tables_take_defaults():
    data = {"sumo": _shipped()["sumo"], "base_station": {"position": [1, 2, 3]}}
    config = _build(data)
    assert config.base_station.position == (1.0, 2.0, 3.0)
    assert config.time.slot_s == 0.1 and config.cosim.chunk_steps >= 1
    assert config.buildings.sources == ()
    assert config.gnss.mode == "entry"


def test_relative_paths_are_relative_to_the_toml(tmp_path):
    sub = tmp_path / "deep" / "dir"
    sub.mkdir(parents=True)
    (sub / "net.sumocfg").write_text("<configuration/>")
    path = sub / "mine.toml"
    path.write_text('[sumo]\nconfig = "net.sumocfg"\n[buildings]\nsources = ["../b.geojson"]\n'
                    '[base_station]\nposition = [0, 0, 5]\n')
    config = load_scenario(path)
    assert config.sumo.config == (sub / "net.sumocfg").resolve()
    assert config.buildings.sources == ((tmp_path / "deep" / "b.geojson").resolve(),)
    assert config.name == "mine"  # no [scenario].name: the file stem


def test_unknown_name_lists_available():
    with pytest.raises(InputFileError) as exc:
        load_scenario("no_such_scenario")
    assert "paper_road" in str(exc.value) and "urban_grid" in str(exc.value)


def test_invalid_toml(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("[sumo\nconfig = 1\n")
    with pytest.raises(InputFileError, match="broken.toml"):
        load_scenario(path)


# ---------------------------------------------------------------------------------------------
# overrides
# ---------------------------------------------------------------------------------------------


def test_with_overrides_replaces_and_keeps_the_original():
    config = load_scenario("paper_road")
    new = with_overrides(config, {"clutter.false_alarm_mean": 1.5, "gnss.mode": "none",
                                  "cosim.chunk_steps": 3, "scenario.seed": 42})
    assert new.clutter.false_alarm_mean == 1.5 and new.gnss.mode == "none"
    assert new.cosim.chunk_steps == 3 and new.scenario.seed == 42
    assert new.path == config.path and new.name == config.name
    assert new.sumo == config.sumo and new.buildings == config.buildings
    assert config.clutter.false_alarm_mean == 0.0 and config.gnss.mode == "entry"
    # nothing else changed
    assert dataclasses.replace(new, clutter=config.clutter, gnss=config.gnss, cosim=config.cosim,
                               scenario=config.scenario) == config
    # an integer for a float field is accepted (TOML-like coercion)
    assert with_overrides(config, {"noise.sigma_toa_m": 1}).noise.sigma_toa_m == 1.0


@pytest.mark.parametrize("overrides, needle", [
    ({"noise.sigma_toa_m": -1.0}, "sigma_toa_m"),
    ({"noise.sigma_toa_m": "big"}, "sigma_toa_m"),
    ({"clutter.detection_probability": 2.0}, "detection_probability"),
    ({"noise.bogus": 1.0}, "bogus"),
    ({"nosuchtable.x": 1.0}, "nosuchtable"),
    ({"noise": 1.0}, "noise"),
    ({"gnss.mode": "always"}, "mode"),
    ({"cosim.chunk_steps": 0}, "chunk_steps"),
])
def test_with_overrides_validates(overrides, needle):
    config = load_scenario("paper_road")
    with pytest.raises(ConfigError, match=needle):
        with_overrides(config, overrides)


def test_with_overrides_can_fill_an_absent_table():
    data = {"sumo": _shipped()["sumo"], "base_station": {"position": [1, 2, 3]}}
    config = _build(data)
    new = with_overrides(config, {"gnss.until_s": 5.0})
    assert new.gnss.until_s == 5.0


# ---------------------------------------------------------------------------------------------
# the scenario search path
# ---------------------------------------------------------------------------------------------


def _write_scenario(folder, stem, description):
    sumocfg = (SHIPPED_DIR.parent / "networks" / "paper_road" / "paper_road.sumocfg").as_posix()
    (folder / f"{stem}.toml").write_text(
        f'[scenario]\ndescription = "{description}"\n[sumo]\nconfig = "{sumocfg}"\n'
        '[base_station]\nposition = [1.0, 2.0, 3.0]\n')


def test_list_scenarios_honours_environment(tmp_path, monkeypatch):
    one, two = tmp_path / "one", tmp_path / "two"
    one.mkdir()
    two.mkdir()
    _write_scenario(one, "my_scn", "mine")
    _write_scenario(one, "paper_road", "shadowed paper road")  # an env folder comes first
    _write_scenario(two, "other_scn", "from folder two")
    (two / "broken.toml").write_text("this is = = not toml")  # skipped, not fatal
    monkeypatch.setenv("TCSE_SUMO_SCENARIOS", f"{one}{__import__('os').pathsep}{two}")
    assert scenario_dirs() == [one, two, SHIPPED_DIR]
    listed = {name: (path, desc) for name, path, desc in list_scenarios()}
    assert listed["my_scn"] == (one / "my_scn.toml", "mine")
    assert listed["other_scn"] == (two / "other_scn.toml", "from folder two")
    assert listed["paper_road"] == (one / "paper_road.toml", "shadowed paper road")
    assert "urban_grid" in listed and "broken" not in listed
    config = load_scenario("my_scn")
    assert config.name == "my_scn" and config.base_station.position == (1.0, 2.0, 3.0)
    assert load_scenario("paper_road").base_station.position == (1.0, 2.0, 3.0)
    monkeypatch.delenv("TCSE_SUMO_SCENARIOS")
    assert scenario_dirs() == [SHIPPED_DIR]
    assert "my_scn" not in {n for n, _, _ in list_scenarios()}
    assert load_scenario("paper_road").base_station.position == (50.0, 0.0, 8.0)


def test_list_scenarios_skips_a_toml_with_a_non_table_scenario(tmp_path, monkeypatch):
    (tmp_path / "weird.toml").write_text('scenario = "not a table"\n')
    monkeypatch.setenv("TCSE_SUMO_SCENARIOS", str(tmp_path))
    names = {n for n, _, _ in list_scenarios()}
    assert "paper_road" in names
