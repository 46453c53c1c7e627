"""Geo-referenced building inputs: lon/lat GeoJSON and ``<poly geo="1">`` projected with the SUMO
network's projection (checked against sumolib's ``convertLonLat2XY``), and their errors."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sumolib

from tcse_sumo import cli
from tcse_sumo.errors import ConfigError, InputFileError
from tcse_sumo.pipeline import build_scene
from tcse_sumo.scenario import load_scenario
from tcse_sumo.scene import BuildingsConfig, load_buildings, load_buildings_all
from tcse_sumo.scene.loaders import geojson_frame
from tcse_sumo.scene.projection import NetProjection
from tcse_sumo.traffic.binaries import binary, sumo_env

# three footprints in Munich (lon, lat), counter-clockwise, the last one with a hole
FOOTPRINTS = {
    "A": [[(11.58100, 48.13750), (11.58150, 48.13750), (11.58150, 48.13780), (11.58100, 48.13780)]],
    "B": [[(11.58200, 48.13800), (11.58260, 48.13805), (11.58240, 48.13850)]],
    "C": [[(11.58300, 48.13900), (11.58380, 48.13900), (11.58380, 48.13950), (11.58300, 48.13950)],
          [(11.58320, 48.13920), (11.58320, 48.13930), (11.58340, 48.13930), (11.58340, 48.13920)]],
}
HEIGHTS = {"A": 12.0, "B": 20.0, "C": 9.0}


def _netconvert(folder: Path, name: str, *extra: str) -> Path:
    nodes = folder / "n.nod.xml"
    nodes.write_text('<nodes>\n  <node id="a" x="11.5800" y="48.1370"/>\n'
                     '  <node id="b" x="11.5840" y="48.1370"/>\n'
                     '  <node id="c" x="11.5840" y="48.1395"/>\n</nodes>\n')
    edges = folder / "n.edg.xml"
    edges.write_text('<edges>\n  <edge id="ab" from="a" to="b" numLanes="1"/>\n'
                     '  <edge id="bc" from="b" to="c" numLanes="1"/>\n</edges>\n')
    out = folder / name
    proc = subprocess.run([str(binary("netconvert")), "-n", str(nodes), "-e", str(edges),
                           "--proj.utm", "-o", str(out), *extra],
                          capture_output=True, text=True, env=sumo_env(), timeout=120)
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.fixture(scope="module")
def nets(tmp_path_factory) -> dict[str, Path]:
    """A UTM-projected net (normalised: small coordinates) and the same with raw UTM
    coordinates (netOffset 0: x ~ 6.9e5, y ~ 5.3e6)."""
    folder = tmp_path_factory.mktemp("geo")
    return {"utm": _netconvert(folder, "utm.net.xml"),
            "raw": _netconvert(folder, "raw.net.xml", "--offset.disable-normalization")}


def _write_geojson(path: Path, footprints=FOOTPRINTS, crs: str | None = None) -> Path:
    doc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "id": bid, "properties": {"height": HEIGHTS.get(bid, 10.0)},
         "geometry": {"type": "Polygon",
                      "coordinates": [[list(p) for p in ring + ring[:1]] for ring in rings]}}
        for bid, rings in footprints.items()]}
    if crs is not None:
        doc["crs"] = {"type": "name", "properties": {"name": crs}}
    path.write_text(json.dumps(doc))
    return path


def _write_poly(path: Path) -> Path:
    lines = ["<additional>"]
    for bid, rings in FOOTPRINTS.items():
        if len(rings) > 1:
            continue  # a SUMO polygon has no holes
        shape = " ".join(f"{lon:.6f},{lat:.6f}" for lon, lat in rings[0])
        lines.append(f'  <poly id="{bid}" type="building" geo="1" shape="{shape}">'
                     f'<param key="height" value="{HEIGHTS[bid]}"/></poly>')
    path.write_text("\n".join(lines + ["</additional>"]) + "\n")
    return path


def _ground_xy(mesh) -> np.ndarray:
    v = np.asarray(mesh.vertices)
    return np.unique(v[v[:, 2] == 0.0][:, :2], axis=0)


def _expected_xy(net: sumolib.net.Net, rings) -> np.ndarray:
    return np.unique(np.array([net.convertLonLat2XY(lon, lat) for ring in rings
                               for lon, lat in ring]), axis=0)


# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("which", ["utm", "raw"])
def test_lonlat_geojson_matches_sumolib(nets, tmp_path, which):
    net_path = nets[which]
    net = sumolib.net.readNet(str(net_path), withInternal=False)
    projection = NetProjection.from_net(net_path)
    assert projection.usable and "+proj=utm" in projection.proj_parameter
    buildings = load_buildings(_write_geojson(tmp_path / "b.geojson"), projection=projection)
    assert [b.id for b in buildings] == list(FOOTPRINTS)
    for b in buildings:
        expected = _expected_xy(net, FOOTPRINTS[b.id])
        got = _ground_xy(b.mesh)
        assert got.dtype == np.float64 and got.shape == expected.shape
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
        assert b.mesh.bounds[1, 2] == HEIGHTS[b.id] and b.mesh.is_watertight
    if which == "raw":  # large coordinates survive exactly
        assert buildings[0].mesh.vertices[:, 0].min() > 6e5
        assert buildings[0].mesh.vertices[:, 1].min() > 5e6


@pytest.mark.parametrize("which", ["utm", "raw"])
def test_geo_poly_equals_lonlat_geojson(nets, tmp_path, which):
    projection = NetProjection.from_net(nets[which])
    poly = load_buildings(_write_poly(tmp_path / "b.poly.xml"), projection=projection)
    gj = load_buildings(_write_geojson(tmp_path / "b.geojson"), projection=projection)
    assert [b.id for b in poly] == ["A", "B"]
    for p, g in zip(poly, gj):
        assert p.id == g.id
        np.testing.assert_allclose(np.sort(p.mesh.vertices, axis=0),
                                   np.sort(g.mesh.vertices, axis=0), rtol=0, atol=1e-6)
        assert p.mesh.volume == pytest.approx(g.mesh.volume, rel=1e-9)


@pytest.mark.parametrize("crs", ["urn:ogc:def:crs:OGC:1.3:CRS84", "EPSG:4326"])
def test_crs_member_names_lonlat(nets, tmp_path, crs):
    projection = NetProjection.from_net(nets["utm"])
    path = _write_geojson(tmp_path / "b.geojson", crs=crs)
    auto = load_buildings(_write_geojson(tmp_path / "auto.geojson"), projection=projection)
    named = load_buildings(path, projection=projection)
    for a, b in zip(auto, named):
        np.testing.assert_array_equal(a.mesh.vertices, b.mesh.vertices)


def test_unsupported_crs_is_an_error(tmp_path):
    path = _write_geojson(tmp_path / "b.geojson", crs="EPSG:32632")
    with pytest.raises(InputFileError, match=r"b\.geojson: unsupported crs 'EPSG:32632'"):
        load_buildings(path)


def test_metric_geojson_unchanged(nets, tmp_path):
    # footprints in metres, all inside lon/lat ranges (|x| < 180, |y| < 90): still metres
    metric = {bid: [[(20.0 + 2e4 * (lon - 11.58), 10.0 + 2e4 * (lat - 48.137))
                     for lon, lat in ring] for ring in rings] for bid, rings in FOOTPRINTS.items()}
    points = np.vstack([np.vstack(rings) for rings in metric.values()])
    assert np.abs(points[:, 0]).max() < 180.0 and np.abs(points[:, 1]).max() < 90.0  # lon/lat-like
    path = _write_geojson(tmp_path / "m.geojson", metric)
    plain = load_buildings(path)
    projected = load_buildings(path, projection=NetProjection.from_net(nets["utm"]))
    for a, b, rings in zip(plain, projected, metric.values()):
        np.testing.assert_array_equal(a.mesh.vertices, b.mesh.vertices)
        np.testing.assert_allclose(_ground_xy(a.mesh), np.unique(np.vstack(rings), axis=0),
                                   atol=1e-9)


def test_frame_rule(tmp_path):
    config = BuildingsConfig()
    data = json.loads(_write_geojson(tmp_path / "b.geojson").read_text())
    assert geojson_frame(Path("b"), data, data["features"], config) == "lonlat"
    forced = BuildingsConfig(geojson_coordinates="network")
    assert geojson_frame(Path("b"), data, data["features"], forced) == "network"
    # one footprint 2 units across: metres, whatever the others
    big = dict(FOOTPRINTS, D=[[(0.0, 0.0), (2.0, 0.0), (2.0, 1.0)]])
    data = json.loads(_write_geojson(tmp_path / "c.geojson", big).read_text())
    assert geojson_frame(Path("c"), data, data["features"], config) == "network"
    # outside lon/lat ranges: metres
    far = {"A": [[(500.0, 0.0), (500.5, 0.0), (500.5, 0.5)]]}
    data = json.loads(_write_geojson(tmp_path / "d.geojson", far).read_text())
    assert geojson_frame(Path("d"), data, data["features"], config) == "network"
    with pytest.raises(ConfigError, match="geojson_coordinates"):
        BuildingsConfig(geojson_coordinates="utm")


def test_geo_without_net_is_an_error(tmp_path):
    gj = _write_geojson(tmp_path / "b.geojson")
    with pytest.raises(InputFileError, match=r"b\.geojson: coordinates in lon/lat need the SUMO "
                                             r"network's projection, and no network is given"):
        load_buildings(gj)
    poly = _write_poly(tmp_path / "b.poly.xml")
    with pytest.raises(InputFileError, match=r'b\.poly\.xml: polygons with geo="1"'):
        load_buildings_all(BuildingsConfig(sources=(poly,)))


def test_net_without_projection_is_an_error(tmp_path):
    shipped = Path(__file__).resolve().parent.parent / "networks" / "paper_road" / "paper_road.net.xml"
    projection = NetProjection.from_net(shipped)
    assert not projection.usable and projection.proj_parameter == "!"
    with pytest.raises(InputFileError, match=r"b\.geojson: .*paper_road\.net\.xml has no geo "
                                             r"projection \(projParameter='!'\)"):
        load_buildings(_write_geojson(tmp_path / "b.geojson"), projection=projection)
    # an unreadable network: the problem is reported when (and only when) it is needed
    missing = NetProjection.of_sumo(tmp_path / "nope.net.xml")
    assert not missing.usable
    with pytest.raises(InputFileError, match=r"b\.geojson: .*nope\.net\.xml: network file not"):
        load_buildings(_write_geojson(tmp_path / "b.geojson"), projection=missing)


def test_bad_lonlat_value(nets, tmp_path):
    path = tmp_path / "b.poly.xml"
    path.write_text('<additional><poly id="x" type="building" geo="1" '
                    'shape="11.58,48.1 11.59,48.1 11.59,95.0"/></additional>')
    with pytest.raises(InputFileError, match=r"b\.poly\.xml: .*95\.0.* not a longitude, latitude"):
        load_buildings(path, projection=NetProjection.from_net(nets["utm"]))


# -- through a scenario -----------------------------------------------------------------------


def _scenario(tmp_path: Path, net: Path | None, sources: list[Path], sumocfg: bool = False) -> Path:
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="ab bc"/></vehicle></routes>\n')
    if sumocfg:
        cfg = tmp_path / "s.sumocfg"
        cfg.write_text(f'<configuration><input><net-file value="{net}"/>'
                       f'<route-files value="{routes}"/></input></configuration>\n')
        sumo = f'config = "{cfg}"'
    else:
        sumo = f'net = "{net}"\nroutes = ["{routes}"]'
    toml = tmp_path / "geo.toml"
    toml.write_text(f"[sumo]\n{sumo}\n\n[buildings]\nsources = {json.dumps([str(s) for s in sources])}\n"
                    "\n[base_station]\nposition = [150.0, 100.0, 10.0]\n")
    return toml


@pytest.mark.parametrize("sumocfg", [False, True])
def test_build_scene_projects_with_the_scenario_net(nets, tmp_path, sumocfg):
    gj = _write_geojson(tmp_path / "b.geojson")
    config = load_scenario(_scenario(tmp_path, nets["utm"], [gj], sumocfg=sumocfg))
    scene = build_scene(config)
    net = sumolib.net.readNet(str(nets["utm"]), withInternal=False)
    assert [b.id for b in scene.buildings] == list(FOOTPRINTS)
    for b in scene.buildings:
        np.testing.assert_allclose(_ground_xy(b.mesh), _expected_xy(net, FOOTPRINTS[b.id]),
                                   rtol=0, atol=1e-6)


def test_cli_geo_without_projection_exit_2(tmp_path, capsys):
    shipped = Path(__file__).resolve().parent.parent / "networks" / "paper_road" / "paper_road.net.xml"
    gj = _write_geojson(tmp_path / "b.geojson")
    toml = _scenario(tmp_path, shipped, [gj])
    capsys.readouterr()
    code = cli.main(["paths", "--scenario", str(toml), "--rx", "1,2,1.5", "--no-cache"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err
    assert str(gj) in err and "projParameter='!'" in err
    # the same file given directly, without a network
    capsys.readouterr()
    code = cli.main(["paths", "--buildings", str(gj), "--tx", "1,2,3", "--rx", "4,5,6"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and str(gj) in err and "no network" in err


def test_cli_paths_with_net_option(nets, tmp_path, capsys):
    gj = _write_geojson(tmp_path / "b.geojson")
    net = sumolib.net.readNet(str(nets["utm"]), withInternal=False)
    ax, ay = net.convertLonLat2XY(11.58125, 48.13765)  # centre of building A
    capsys.readouterr()
    code = cli.main(["paths", "--buildings", str(gj), "--net", str(nets["utm"]), "--no-cache",
                     "--tx", f"{ax + 30},{ay},5", "--rx", f"{ax},{ay},3"])
    err = capsys.readouterr().err
    assert code == 2 and "inside building 'A'" in err

