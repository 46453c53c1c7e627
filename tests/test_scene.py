"""Buildings, reflecting surfaces and the Embree scene (tcse_sumo.scene)."""

from __future__ import annotations

import json
import logging
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
import shapely.geometry
from shapely.geometry import Polygon

from tcse_sumo.errors import ConfigError, DependencyError, GeometryError, InputFileError
from tcse_sumo.scene import (
    Building,
    BuildingsConfig,
    Scene,
    SurfaceSet,
    extract_surfaces,
    extrude_footprint,
    load_buildings,
    load_buildings_all,
    load_scene,
)

# a box [0, 1] x [0, 2] x [0, 3]
BOX_LO = np.array([0.0, 0.0, 0.0])
BOX_HI = np.array([1.0, 2.0, 3.0])


def box_mesh(lo=BOX_LO, hi=BOX_HI) -> trimesh.Trimesh:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    m = trimesh.creation.box(extents=hi - lo)
    m.apply_translation((lo + hi) / 2)
    return m


def write_poly(path: Path, body: str) -> Path:
    head = '<?xml version="1.0" encoding="UTF-8"?>\n'
    path.write_text(f"{head}<additional>\n{body}\n</additional>\n")
    return path


def z_extent(b: Building) -> tuple[float, float]:
    return float(b.mesh.bounds[0, 2]), float(b.mesh.bounds[1, 2])


def polygon_vector_area(poly: np.ndarray) -> np.ndarray:
    """0.5 sum(v_i x v_i+1): normal * area for a planar CCW ring."""
    return 0.5 * np.cross(poly, np.roll(poly, -1, axis=0)).sum(axis=0)


# -- config ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "field", ["default_height_m", "level_height_m", "min_triangle_area_m2",
              "coplanar_tolerance_deg"]
)
def test_config_rejects_nonpositive(field):
    with pytest.raises(ConfigError, match=field):
        BuildingsConfig(**{field: 0.0})


def test_config_sources_become_paths():
    cfg = BuildingsConfig(sources=("a.obj",))
    assert cfg.sources == (Path("a.obj"),)


# -- loaders: meshes ------------------------------------------------------------------------


@pytest.mark.parametrize("ext", ["obj", "ply", "stl", "off"])
def test_mesh_formats_one_box(tmp_path, ext):
    path = tmp_path / f"house.{ext}"
    box_mesh().export(path)
    (b,) = load_buildings(path, BuildingsConfig())
    assert b.id == "house_0"
    assert b.source == str(path)
    assert b.mesh.is_watertight
    np.testing.assert_allclose(b.mesh.bounds, [BOX_LO, BOX_HI], atol=1e-6)


def test_glb_is_converted_from_y_up(tmp_path):
    # a proper glTF is y-up: rotate our z-up box to y-up before writing
    m = box_mesh()
    m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    assert m.bounds[1, 1] == pytest.approx(3.0)  # height along glTF's y
    path = tmp_path / "house.glb"
    m.export(path)
    (b,) = load_buildings(path)
    np.testing.assert_allclose(b.mesh.bounds, [BOX_LO, BOX_HI], atol=1e-6)


def test_glb_scene_one_building_per_geometry(tmp_path):
    to_y_up = trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0])
    scene = trimesh.Scene()
    scene.add_geometry(box_mesh().apply_transform(to_y_up), geom_name="town_hall")
    scene.add_geometry(box_mesh([5, 0, 0], [6, 1, 1]).apply_transform(to_y_up),
                       geom_name="kiosk")
    path = tmp_path / "town.glb"
    scene.export(path)
    got = {b.id: b for b in load_buildings(path)}
    assert set(got) == {"town_hall", "kiosk"}
    np.testing.assert_allclose(got["town_hall"].mesh.bounds, [BOX_LO, BOX_HI], atol=1e-6)
    np.testing.assert_allclose(got["kiosk"].mesh.bounds, [[5, 0, 0], [6, 1, 1]], atol=1e-6)


def test_single_mesh_split_into_components(tmp_path):
    path = tmp_path / "block.obj"
    trimesh.util.concatenate([box_mesh(), box_mesh([3, 0, 0], [4, 1, 5])]).export(path)
    blds = load_buildings(path)
    assert [b.id for b in blds] == ["block_0", "block_1"]
    assert sorted(z_extent(b)[1] for b in blds) == pytest.approx([3.0, 5.0])


def test_degenerate_triangle_dropped_with_warning(tmp_path, caplog):
    m = box_mesh()
    v = np.vstack([m.vertices, [[0.5, 1.0, 3.0]]])  # a collinear triangle on the roof
    corner_a = np.flatnonzero(np.all(np.isclose(m.vertices, [0, 0, 3]), axis=1))[0]
    corner_b = np.flatnonzero(np.all(np.isclose(m.vertices, [1, 2, 3]), axis=1))[0]
    faces = np.vstack([m.faces, [[corner_a, len(v) - 1, corner_b]]])
    path = tmp_path / "degen.obj"
    trimesh.Trimesh(v, faces, process=False).export(path)
    with caplog.at_level(logging.WARNING, logger="tcse_sumo.scene"):
        (b,) = load_buildings(path)
    assert len(b.mesh.faces) == 12
    msgs = [r.getMessage() for r in caplog.records if "degenerate" in r.getMessage()]
    assert msgs and "1 degenerate" in msgs[0] and str(path) in msgs[0]


# -- loaders: SUMO polygons -----------------------------------------------------------------


POLY_BODY = """
  <poly id="h_attr" type="building" color="1,0,0" fill="1" layer="-1" height="12.5"
        shape="0.00,0.00 10.00,0.00 10.00,10.00 0.00,10.00 0.00,0.00"/>
  <poly id="h_param" type="building.yes" shape="20,0 30,0 30,10 20,10">
    <param key="height" value="7"/>
  </poly>
  <poly id="h_levels" type="building.residential" shape="40,0 50,0 50,10 40,10 40,0">
    <param key="building:levels" value="4"/>
  </poly>
  <poly id="h_default" type="building" shape="60,0,5 70,0,5 70,10,5 60,10,5"/>
  <poly id="park" type="leisure.park" shape="0,20 10,20 10,30 0,30"/>
  <poly id="road_area" type="highway" shape="0,40 10,40 10,50"/>
  <poi id="shop" type="shop" x="1" y="2"/>
"""


def test_poly_xml_heights_ids_and_filtering(tmp_path):
    path = write_poly(tmp_path / "city.poly.xml", POLY_BODY)
    got = {b.id: b for b in load_buildings(path, BuildingsConfig(default_height_m=9.0))}
    assert list(got) == ["h_attr", "h_param", "h_levels", "h_default"]
    assert z_extent(got["h_attr"]) == pytest.approx((0.0, 12.5))
    assert z_extent(got["h_param"]) == pytest.approx((0.0, 7.0))
    assert z_extent(got["h_levels"]) == pytest.approx((0.0, 12.0))  # 4 levels x 3 m
    assert z_extent(got["h_default"]) == pytest.approx((0.0, 9.0))  # shape z ignored
    for b in got.values():
        assert b.mesh.is_watertight
        assert b.mesh.volume == pytest.approx(100.0 * z_extent(b)[1])


def test_poly_xml_custom_property_names(tmp_path):
    path = write_poly(tmp_path / "c.poly.xml", """
      <poly id="a" type="building" shape="0,0 1,0 1,1 0,1"><param key="h" value="4"/></poly>
      <poly id="b" type="building" shape="2,0 3,0 3,1 2,1"><param key="lv" value="2"/></poly>""")
    cfg = BuildingsConfig(height_property="h", levels_property="lv", level_height_m=2.5)
    got = {b.id: z_extent(b)[1] for b in load_buildings(path, cfg)}
    assert got == pytest.approx({"a": 4.0, "b": 5.0})


def test_poly_xml_degenerate_footprint_skipped_with_warning(tmp_path, caplog):
    path = write_poly(tmp_path / "d.poly.xml", """
      <poly id="ok" type="building" shape="0,0 1,0 1,1 0,1"/>
      <poly id="line" type="building" shape="5,5 6,6 5,5"/>
      <poly id="flat" type="building" shape="0,9 1,9 2,9"/>""")
    with caplog.at_level(logging.WARNING, logger="tcse_sumo.scene"):
        blds = load_buildings(path)
    assert [b.id for b in blds] == ["ok"]
    text = caplog.text
    assert "'line'" in text and "'flat'" in text


def test_poly_xml_clockwise_and_self_intersecting_footprints(tmp_path):
    path = write_poly(tmp_path / "w.poly.xml", """
      <poly id="cw" type="building" shape="0,0 0,2 2,2 2,0"/>
      <poly id="bowtie" type="building" shape="10,0 12,2 12,0 10,2"/>""")
    got = {b.id: b for b in load_buildings(path, BuildingsConfig(default_height_m=1.0))}
    assert got["cw"].mesh.volume == pytest.approx(4.0)
    assert got["bowtie"].mesh.volume == pytest.approx(2.0)  # two triangles of area 1
    assert got["bowtie"].mesh.is_watertight


# -- loaders: GeoJSON -----------------------------------------------------------------------


def feature(geom_type, coords, props=None, fid=None):
    f = {"type": "Feature", "geometry": {"type": geom_type, "coordinates": coords},
         "properties": props or {}}
    if fid is not None:
        f["id"] = fid
    return f


def test_geojson_polygons_holes_multipolygons_and_ids(tmp_path):
    square = [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]
    hole = [[4, 4], [6, 4], [6, 6], [4, 6], [4, 4]]
    fc = {"type": "FeatureCollection", "features": [
        feature("Polygon", [square, hole], {"height": 6}, fid="courtyard"),
        feature("MultiPolygon", [[[[20, 0], [21, 0], [21, 1], [20, 1]]],
                                 [[[30, 0], [31, 0], [31, 1], [30, 1]]]],
                {"building:levels": 2, "name": "twins"}),
        feature("Point", [1, 2], {"id": "lamp"}),
        feature("LineString", [[0, 0], [1, 1]]),
        feature("Polygon", [[[40, 0], [42, 0], [42, 2], [40, 2]]], {"id": 17}),
        feature("Polygon", [[[50, 0], [52, 0], [52, 2], [50, 2]]]),
    ]}
    path = tmp_path / "blocks.geojson"
    path.write_text(json.dumps(fc))
    got = {b.id: b for b in load_buildings(path)}
    assert list(got) == ["courtyard", "twins", "17", "blocks_5"]
    assert got["courtyard"].mesh.volume == pytest.approx((100 - 4) * 6.0)
    assert got["courtyard"].mesh.is_watertight
    assert got["twins"].mesh.volume == pytest.approx(2 * 1 * 6.0)
    assert z_extent(got["17"]) == pytest.approx((0.0, 10.0))


def test_geojson_json_suffix(tmp_path):
    path = tmp_path / "b.json"
    path.write_text(json.dumps({"type": "FeatureCollection", "features": [
        feature("Polygon", [[[0, 0], [1, 0], [1, 1]]], {"height": "8 m"})]}))
    (b,) = load_buildings(path)
    assert z_extent(b) == pytest.approx((0.0, 8.0))


# -- loader errors name the file ------------------------------------------------------------


def _raises_for(path: Path, *fragments: str):
    with pytest.raises(InputFileError) as info:
        load_buildings(path)
    msg = str(info.value)
    assert msg.startswith(str(path)), msg
    for frag in fragments:
        assert frag in msg, msg
    return msg


def test_error_missing_file(tmp_path):
    _raises_for(tmp_path / "nope.obj", "not found")


def test_error_bad_xml(tmp_path):
    path = tmp_path / "bad.poly.xml"
    path.write_text("<additional><poly id='a' type='building'</additional>")
    _raises_for(path, "XML")


def test_error_bad_json(tmp_path):
    path = tmp_path / "bad.geojson"
    path.write_text('{"type": "FeatureCollection", "features": [')
    _raises_for(path, "JSON")


def test_error_no_building_polygon(tmp_path):
    path = write_poly(tmp_path / "parks.poly.xml",
                      '<poly id="p" type="leisure.park" shape="0,0 1,0 1,1"/>')
    _raises_for(path, "no polygon of type building")


def test_error_geojson_without_polygons(tmp_path):
    path = tmp_path / "pts.geojson"
    path.write_text(json.dumps({"type": "FeatureCollection",
                                "features": [feature("Point", [0, 0])]}))
    _raises_for(path, "no building")


def test_error_unsupported_extension(tmp_path):
    path = tmp_path / "city.dxf"
    path.write_text("0\nEOF\n")
    _raises_for(path, "unsupported", ".poly.xml", ".geojson", ".obj")


@pytest.mark.parametrize("attr", ['height="tall"', ""])
def test_error_non_numeric_height(tmp_path, attr):
    param = "" if attr else '<param key="building:levels" value="many"/>'
    body = f'<poly id="tower7" type="building" {attr} shape="0,0 1,0 1,1">{param}</poly>'
    path = write_poly(tmp_path / "h.poly.xml", body)
    _raises_for(path, "tower7", "tall" if attr else "many")


def test_error_unparsable_mesh(tmp_path):
    path = tmp_path / "broken.glb"
    path.write_bytes(b"glTF\x02\x00\x00\x00garbage")
    _raises_for(path)


def test_load_all_makes_duplicate_ids_unique(tmp_path):
    a = write_poly(tmp_path / "a.poly.xml", '<poly id="x" type="building" shape="0,0 1,0 1,1"/>')
    b = write_poly(tmp_path / "b.poly.xml", '<poly id="x" type="building" shape="5,0 6,0 6,1"/>')
    blds = load_buildings_all(BuildingsConfig(sources=(a, b)))
    assert [bb.id for bb in blds] == ["x", "x_1"]
    assert [bb.source for bb in blds] == [str(a), str(b)]


# -- reflecting surfaces --------------------------------------------------------------------


def check_surface_contract(s: SurfaceSet):
    assert len(s.ids) == len(set(s.ids)) == len(s)
    np.testing.assert_allclose(np.linalg.norm(s.normals, axis=1), 1.0)
    for k, poly in enumerate(s.polygons):
        assert poly.ndim == 2 and poly.shape[1] == 3 and len(poly) >= 3
        assert not np.allclose(poly[0], poly[-1])
        # every vertex on the plane
        np.testing.assert_allclose(poly @ s.normals[k] + s.offsets[k], 0.0, atol=1e-9)
        # counter-clockwise seen from the reflecting side, area = triangle area
        va = polygon_vector_area(poly)
        assert va @ s.normals[k] == pytest.approx(s.area_m2[k], rel=1e-9)
    # triangles belong to their surface's plane
    d = np.einsum("tkj,tj->tk", s.tri_vertices, s.normals[s.tri_surface])
    np.testing.assert_allclose(d + s.offsets[s.tri_surface, None], 0.0, atol=1e-9)
    assert np.all(np.bincount(s.tri_surface, minlength=len(s)) >= 1)
    assert np.all(np.diff(s.tri_surface) >= 0)


def test_box_surfaces(tmp_path):
    path = tmp_path / "box.obj"
    box_mesh().export(path)
    s = extract_surfaces(load_buildings(path))
    assert len(s) == 5  # 4 walls + roof, floor dropped
    check_surface_contract(s)
    assert s.ids[0].startswith("box_0/")
    centre = (BOX_LO + BOX_HI) / 2
    assert np.all(np.einsum("ij,ij->i", s.centroids - centre, s.normals) > 0)  # outward
    expected = {(0, 0, 1): 2.0, (1, 0, 0): 6.0, (-1, 0, 0): 6.0, (0, 1, 0): 3.0, (0, -1, 0): 3.0}
    got = {tuple(np.round(n).astype(int)): a for n, a in zip(s.normals, s.area_m2)}
    assert got == pytest.approx(expected)
    # same ids (and geometry) on a reload
    s2 = extract_surfaces(load_buildings(path))
    assert s2.ids == s.ids
    np.testing.assert_allclose(s2.normals, s.normals)
    assert json.loads(json.dumps(s.to_json()))[0].keys() == {"id", "polygon"}
    assert s.to_json()[1]["polygon"] == s.polygons[1].tolist()


def test_inward_wound_box_gets_outward_normals():
    m = box_mesh()
    m.invert()
    s = extract_surfaces([Building("inv", m, "mem")])
    centre = (BOX_LO + BOX_HI) / 2
    assert len(s) == 5
    assert np.all(np.einsum("ij,ij->i", s.centroids - centre, s.normals) > 0)


def test_u_shape_coplanar_unconnected_faces_are_distinct():
    u = Polygon([(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)])
    s = extract_surfaces([Building("u", extrude_footprint([u], 5.0), "mem")])
    check_surface_contract(s)
    ends = np.flatnonzero((s.normals[:, 1] > 0.999) & np.isclose(s.offsets, -3.0))
    assert len(ends) == 2  # the arm end faces: coplanar but not connected
    np.testing.assert_allclose(s.area_m2[ends], [5.0, 5.0])
    assert len(s) == 9  # roof + 8 walls
    # the U-shaped roof outline is the full, non-convex polygon
    roof = int(np.flatnonzero(s.normals[:, 2] > 0.999)[0])
    assert len(s.polygons[roof]) == 8
    assert s.area_m2[roof] == pytest.approx(7.0)


def test_coplanar_tolerance_merges_slightly_bent_wall():
    # two quads of a wall with a 0.2 deg kink: one surface at 0.5 deg, two at 0.1 deg
    a = np.radians(0.2)
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1],
                  [1 + np.cos(a), np.sin(a), 0], [1 + np.cos(a), np.sin(a), 1]], float)
    f = np.array([[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]])
    wall = Building("w", trimesh.Trimesh(v, f, process=False), "mem")
    assert len(extract_surfaces([wall], 0.5)) == 1
    assert len(extract_surfaces([wall], 0.1)) == 2


def test_open_wall_keeps_given_normal():
    v = np.array([[0, 0, 0], [4, 0, 0], [4, 0, 3], [0, 0, 3]], float)
    quad = trimesh.Trimesh(v, [[0, 1, 2], [0, 2, 3]], process=False)  # normal -y
    s = extract_surfaces([Building("wall", quad, "mem")])
    assert len(s) == 1
    np.testing.assert_allclose(s.normals[0], [0, -1, 0], atol=1e-12)
    check_surface_contract(s)
    flipped = quad.copy()
    flipped.invert()
    s_flipped = extract_surfaces([Building("wall", flipped, "mem")])
    np.testing.assert_allclose(s_flipped.normals, [[0, 1, 0]], atol=1e-12)


def test_sample_points_lie_on_their_surface():
    u = Polygon([(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)])
    s = extract_surfaces([Building("u", extrude_footprint([u], 5.0), "mem")])
    pts, idx = s.sample_points(0.5)
    assert pts.shape == (len(idx), 3)
    assert set(idx.tolist()) == set(range(len(s)))
    np.testing.assert_allclose(np.einsum("ij,ij->i", pts, s.normals[idx]) + s.offsets[idx], 0,
                               atol=1e-9)
    # inside the footprint's roof / walls: within the building's bounds, not at the floor
    assert np.all(pts[:, 2] > 0) and np.all(pts[:, 2] <= 5 + 1e-9)
    roof = int(np.flatnonzero(s.normals[:, 2] > 0.999)[0])
    roof_pts = pts[idx == roof]
    from shapely import contains_xy
    assert np.all(contains_xy(u, roof_pts[:, 0], roof_pts[:, 1]))
    coarse, _ = s.sample_points(5.0)
    assert len(coarse) < len(pts)


def test_sample_points_skip_courtyard_hole():
    ring = Polygon([(0, 0), (10, 0), (10, 10), (0, 10)], [[(3, 3), (7, 3), (7, 7), (3, 7)]])
    s = extract_surfaces([Building("c", extrude_footprint([ring], 4.0), "mem")])
    roof = int(np.flatnonzero(s.normals[:, 2] > 0.999)[0])
    assert s.area_m2[roof] == pytest.approx(84.0)
    np.testing.assert_allclose(abs(polygon_vector_area(s.polygons[roof])[2]), 100.0)
    pts, idx = s.sample_points(0.5)
    roof_pts = pts[idx == roof]
    in_hole = (np.abs(roof_pts[:, 0] - 5) < 2) & (np.abs(roof_pts[:, 1] - 5) < 2)
    assert len(roof_pts) > 100 and not in_hole.any()


def test_curved_facade_is_split_where_it_drifts_out_of_plane():
    # a wall strip of 60 quads, each turned 0.3 deg from the previous one (18 deg in total):
    # every neighbour pair is within 0.5 deg, but one plane cannot hold them all
    step = np.radians(0.3)
    heading = np.arange(61) * step
    xy = np.vstack([[0, 0], np.cumsum(np.column_stack([np.cos(heading[:-1]),
                                                       np.sin(heading[:-1])]), axis=0)])
    v = np.vstack([np.column_stack([xy, np.zeros(61)]), np.column_stack([xy, np.ones(61)])])
    i = np.arange(60)
    f = np.vstack([np.column_stack([i, i + 1, i + 62]), np.column_stack([i, i + 62, i + 61])])
    s = extract_surfaces([Building("arc", trimesh.Trimesh(v, f, process=False), "mem")], 0.5)
    assert 2 < len(s) < 60
    tri_n = np.cross(s.tri_vertices[:, 1] - s.tri_vertices[:, 0],
                     s.tri_vertices[:, 2] - s.tri_vertices[:, 0])
    tri_n /= np.linalg.norm(tri_n, axis=1, keepdims=True)
    cos = np.einsum("ij,ij->i", tri_n, s.normals[s.tri_surface])
    assert np.all(cos >= np.cos(np.radians(0.5)) - 1e-12)


def test_empty_surface_set():
    s = SurfaceSet.empty()
    assert len(s) == 0 and s.to_json() == []
    assert s.sample_points(1.0)[0].shape == (0, 3)
    assert len(extract_surfaces([])) == 0


# -- scene: occlusion -----------------------------------------------------------------------

FAR = np.array([4500.0, 3200.0, 0.0])  # network-like coordinates: exercises the origin shift


@pytest.fixture(scope="module")
def far_scene():
    boxes = [box_mesh(BOX_LO + FAR, BOX_HI + FAR), box_mesh(FAR + [3, 0, 0], FAR + [4, 1, 2])]
    return Scene([Building(f"b{i}", m, "mem") for i, m in enumerate(boxes)])


def test_occluded_basic_cases(far_scene):
    P = lambda *xyz: FAR + np.array(xyz, float)  # noqa: E731
    start = np.array([P(-1, 1, 1), P(-1, 5, 1), P(-1, 1, 1), P(0, 1, 1), P(0.5, 1, 1),
                      P(-1, 1, 1), P(0.5, -1, 2.99), P(0.5, -1, 3.01), P(1.5, 0.5, 1)])
    end = np.array([P(2, 1, 1), P(2, 5, 1), P(0, 1, 1), P(-1, 1, 1), P(0.5, 1, 1),
                    P(-1e-3, 1, 1), P(0.5, 3, 2.99), P(0.5, 3, 3.01), P(1.5, 0.5, 1)])
    expect = [True, False, False, False, False, False, True, False, False]
    # through | beside | ends on facade | starts on facade | zero length | stops short |
    # just below roof | just above roof | zero length outside
    np.testing.assert_array_equal(far_scene.occluded(start, end), expect)
    assert far_scene.occluded(start[0], end[0]).tolist() == [True]
    assert far_scene.occluded(start[:0], end[:0]).shape == (0,)


def test_occluded_ending_on_facade_from_inside_blocked_by_other_building(far_scene):
    # from the far side of building 1 to the facade x = 1 of building 0: passes through b1
    start = FAR + [[5.0, 0.5, 1.0]]
    end = FAR + [[1.0, 0.5, 1.0]]
    assert far_scene.occluded(start, end).tolist() == [True]


def test_empty_scene_never_occluded():
    scene = Scene([])
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(10, 3)), rng.normal(size=(10, 3))
    assert not scene.occluded(a, b).any()
    assert not scene.contains(a).any()
    assert len(scene.surfaces) == 0
    scene.check_transmitter([0, 0, 0])


def test_occluded_matches_trimesh_reference(far_scene):
    """Embree occlusion vs. trimesh's pure-numpy ray/triangle intersector on random segments."""
    from trimesh.ray.ray_triangle import RayMeshIntersector

    rng = np.random.default_rng(42)
    n = 200
    start = FAR + rng.uniform([-2, -2, 0], [6, 4, 4], size=(n, 3))
    end = FAR + rng.uniform([-2, -2, 0], [6, 4, 4], size=(n, 3))
    got = far_scene.occluded(start, end)

    mesh = far_scene.mesh
    local = trimesh.Trimesh(mesh.vertices - FAR, mesh.faces, process=False)
    delta = end - start
    length = np.linalg.norm(delta, axis=1)
    unit = delta / length[:, None]
    locs, ray_idx, _ = RayMeshIntersector(local).intersects_location(
        start - FAR, unit, multiple_hits=True
    )
    t = np.einsum("ij,ij->i", locs - (start - FAR)[ray_idx], unit[ray_idx])
    inside = (t > 1e-4) & (t < length[ray_idx] - 1e-4)
    expect = np.zeros(n, dtype=bool)
    expect[ray_idx[inside]] = True
    assert 20 < expect.sum() < n - 20  # both outcomes well represented
    np.testing.assert_array_equal(got, expect)


def test_occluded_is_fast_for_small_batches(far_scene):
    import time

    rng = np.random.default_rng(3)
    a = FAR + rng.uniform(-5, 5, size=(100, 3))
    b = FAR + rng.uniform(-5, 5, size=(100, 3))
    far_scene.occluded(a, b)
    t0 = time.perf_counter()
    for _ in range(200):
        far_scene.occluded(a, b)
    per_call = (time.perf_counter() - t0) / 200
    assert per_call < 2e-3, f"{per_call * 1e3:.2f} ms per call of 100 segments"


# -- scene: containment, transmitter check, loading -----------------------------------------


def test_contains_and_check_transmitter(far_scene):
    pts = FAR + np.array([[0.5, 1.0, 1.5], [3.5, 0.5, 1.0], [2.0, 0.5, 1.0], [0.5, 1.0, 3.5]])
    np.testing.assert_array_equal(far_scene.contains(pts), [True, True, False, False])
    far_scene.check_transmitter(pts[2])
    with pytest.raises(GeometryError, match=r"inside building 'b1'") as info:
        far_scene.check_transmitter(pts[1])
    assert "4503.500" in str(info.value)


def test_open_mesh_never_contains():
    v = np.array([[0, 0, 0], [4, 0, 0], [4, 0, 3], [0, 0, 3]], float)
    quad = trimesh.Trimesh(v, [[0, 1, 2], [0, 2, 3]], process=False)
    scene = Scene([Building("wall", quad, "mem")])
    assert not scene.contains([[2.0, 0.0, 1.0], [2.0, 0.1, 1.0]]).any()
    assert scene.occluded([[2, -1, 1]], [[2, 1, 1]]).tolist() == [True]


def test_load_scene_from_config(tmp_path):
    path = write_poly(tmp_path / "city.poly.xml", POLY_BODY)
    scene = load_scene(BuildingsConfig(sources=(path,)))
    assert [b.id for b in scene.buildings] == ["h_attr", "h_param", "h_levels", "h_default"]
    assert len(scene.surfaces) == 4 * 5
    np.testing.assert_allclose(scene.bounds, [[0, 0, 0], [70, 10, 12.5]])
    assert scene.occluded([[-1, 5, 1]], [[75, 5, 1]]).tolist() == [True]
    assert scene.occluded([[-1, 5, 13]], [[75, 5, 13]]).tolist() == [False]


def test_missing_embree_raises_dependency_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "embreex", None)
    monkeypatch.setitem(sys.modules, "embreex.rtcore_scene", None)
    msg = r"Embree \(embreex\) is required.*pip install embreex"
    with pytest.raises(DependencyError, match=msg):
        Scene([Building("b", box_mesh(), "mem")])


def test_surface_index_inside_matches_the_polygon_and_its_blocking():
    # an L-shaped building with a courtyard-free concave roof of several triangles
    foot = Polygon([(0, 0), (30, 0), (30, 10), (10, 10), (10, 25), (0, 25)])
    scene = Scene([Building(id="L", mesh=extrude_footprint([foot], 12.0), source="test")])
    index = scene.surface_index
    assert index is scene.surface_index  # built once, shared
    roof = int(np.flatnonzero(scene.surfaces.normals[:, 2] > 0.99)[0])
    assert index.tri_start[roof + 1] - index.tri_start[roof] >= 4
    rng = np.random.default_rng(0)
    pts = np.c_[rng.uniform(-5, 35, (4000, 2)), np.full(4000, 12.0)]
    expected = np.array([foot.contains(shapely.geometry.Point(p[:2])) for p in pts])
    surface = np.full(len(pts), roof)
    np.testing.assert_array_equal(index.inside(pts, surface), expected)
    np.testing.assert_array_equal(index.inside(pts, surface, max_rows=1), expected)
    # every surface's rectangle holds its triangles
    for s in range(len(scene.surfaces)):
        tri = index.tri_a[index.tri_start[s]:index.tri_start[s + 1]]
        assert np.all(np.linalg.norm(tri - index.sphere_centre[s], axis=1)
                      <= index.sphere_radius[s] + 1e-9)
    assert len(index.inside(np.zeros((0, 3)), np.zeros(0, dtype=int))) == 0


def test_mesh_facts_match_trimesh():
    """The vectorised per-building facts of Scene: watertight as trimesh says, for closed,
    open and box meshes side by side."""
    import trimesh

    from tcse_sumo.scene import Building, Scene

    box = trimesh.creation.box(extents=(4.0, 3.0, 10.0))
    open_box = trimesh.Trimesh(box.vertices, box.faces[:-2], process=False)  # a hole
    cyl = trimesh.creation.cylinder(radius=2.0, height=5.0, sections=12)
    meshes = [box, open_box, cyl]
    for i, m in enumerate(meshes):
        m.apply_translation([20.0 * i, 0.0, 5.0])
    scene = Scene([Building(id=f"b{i}", mesh=m, source="t") for i, m in enumerate(meshes)])
    np.testing.assert_array_equal(scene._watertight, [m.is_watertight for m in meshes])
    assert scene._watertight.tolist() == [True, False, True]
    assert scene.prism_base_z is None  # an open mesh is no prism
