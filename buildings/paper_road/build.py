"""Generate the reflecting buildings of the ``paper_road`` scenario (paper Section VII, Fig. 5).

Ten box buildings, five on each side of the 100 m road (y = 0, x in [0, 100]), their road-facing
facades 10-25 m from the centreline, rotated within +-25 degrees, 10-25 m high. The layout is
chosen by a seeded random search that maximises the share of vehicle positions (both lanes,
every metre) that see at least 4 paths (LoS, ground and first-order facade reflections) from
the base station at (50, 0, 8) m, subject to no two triangles of virtual transmitters being
congruent within 1 m (the "no ternary isomorphism" assumption of Sec. V-A).

    python buildings/paper_road/build.py [--candidates 400] [--seed 7]

writes ``paper_road.geojson`` (footprints + heights, network frame) and ``layout.json`` (the
achieved path-count distribution) next to this file.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path

import numpy as np
from shapely.geometry import Polygon, box as shapely_box
from shapely import affinity

HERE = Path(__file__).resolve().parent
BS = np.array([50.0, 0.0, 8.0])
LANES_Y = (-1.6, 1.6)
ANTENNA_Z = 1.5


def sample_layout(rng: np.random.Generator) -> list[dict]:
    """Ten buildings: footprint polygon (list of xy), height, id."""
    out = []
    for side, name in ((1.0, "N"), (-1.0, "S")):
        slots = np.linspace(12.0, 88.0, 6)
        footprints: list[Polygon] = []
        for k in range(5):
            for _ in range(50):
                cx = rng.uniform(slots[k], slots[k + 1])
                width = rng.uniform(12.0, 28.0)
                dist = rng.uniform(10.0, 25.0)
                depth = rng.uniform(6.0, 10.0)
                angle = rng.uniform(-25.0, 25.0)
                height = rng.uniform(10.0, 25.0)
                # facade (road side) at y = side * dist, the body extends away from the road
                y0, y1 = sorted((side * dist, side * (dist + depth)))
                fp = shapely_box(cx - width / 2, y0, cx + width / 2, y1)
                pivot = (cx, side * dist)
                fp = affinity.rotate(fp, angle, origin=pivot)
                if min(abs(y) for _, y in fp.exterior.coords) < 9.0:
                    continue
                if any(fp.buffer(1.0).intersects(o) for o in footprints):
                    continue
                footprints.append(fp)
                coords = [list(map(float, c)) for c in fp.exterior.coords]
                out.append({"id": f"{name}{k + 1}", "footprint": coords, "height": float(height)})
                break
            else:
                return []
    return out


def to_geojson(layout: list[dict]) -> dict:
    return {
        "type": "FeatureCollection",
        "features": [
            {
                "type": "Feature",
                "id": b["id"],
                "properties": {"height": round(b["height"], 3)},
                "geometry": {"type": "Polygon",
                             "coordinates": [[[round(x, 4), round(y, 4)] for x, y in b["footprint"]]]},
            }
            for b in layout
        ],
    }


def evaluate(layout: list[dict], tmp: Path) -> tuple[float, float, dict[int, int]]:
    """(share of positions with >= 4 paths, congruence margin [m], path-count histogram)."""
    from tcse_sumo.raytrace import ImageSourceTracer, RadioConfig
    from tcse_sumo.scene import BuildingsConfig, load_scene

    tmp.write_text(json.dumps(to_geojson(layout)))
    scene = load_scene(BuildingsConfig(sources=(tmp,)))
    tracer = ImageSourceTracer(scene, BS, RadioConfig(max_order=1, ground=True))
    xs = np.arange(0.0, 100.0 + 1e-9, 1.0)
    rx = np.array([[x, y, ANTENNA_Z] for y in LANES_Y for x in xs])
    paths = tracer.trace(rx)
    counts = np.bincount(paths.rx_index, minlength=len(rx))
    share = float(np.mean(counts >= 4))
    vts = np.unique(np.round(paths.vt, 6), axis=0)
    margin = congruence_margin(vts)
    hist = {int(k): int(v) for k, v in zip(*np.unique(counts, return_counts=True))}
    return share, margin, hist


def congruence_margin(points: np.ndarray) -> float:
    """Smallest max-difference of sorted side lengths between two triangles of ``points`` [m]."""
    tri = np.array(list(itertools.combinations(range(len(points)), 3)))
    if len(tri) < 2:
        return float("inf")
    p = points[tri]
    sides = np.sort(
        np.stack([np.linalg.norm(p[:, 0] - p[:, 1], axis=1), np.linalg.norm(p[:, 1] - p[:, 2], axis=1),
                  np.linalg.norm(p[:, 2] - p[:, 0], axis=1)], axis=1), axis=1)
    diff = np.abs(sides[:, None, :] - sides[None, :, :]).max(axis=2)
    diff[np.arange(len(tri)), np.arange(len(tri))] = np.inf
    return float(diff.min())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--candidates", type=int, default=400)
    ap.add_argument("--seed", type=int, default=7)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    tmp = HERE / "_candidate.geojson"
    best = None
    try:
        for i in range(args.candidates):
            layout = sample_layout(rng)
            if not layout:
                continue
            share, margin, hist = evaluate(layout, tmp)
            if margin < 1.0:
                continue
            if best is None or share > best[0]:
                best = (share, margin, hist, layout)
                print(f"candidate {i}: {100 * share:.1f}% of positions with >= 4 paths, "
                      f"congruence margin {margin:.2f} m")
    finally:
        tmp.unlink(missing_ok=True)
    if best is None:
        raise SystemExit("no valid layout found")
    share, margin, hist, layout = best
    (HERE / "paper_road.geojson").write_text(json.dumps(to_geojson(layout), indent=1) + "\n")
    total = sum(hist.values())
    summary = {
        "seed": args.seed,
        "candidates": args.candidates,
        "share_positions_ge4_paths": share,
        "congruence_margin_m": margin,
        "paths_per_position": {str(k): v for k, v in sorted(hist.items())},
        "paths_per_position_share": {str(k): round(v / total, 4) for k, v in sorted(hist.items())},
        "positions": "x = 0..100 m every 1 m on both lanes (y = -1.6, +1.6), z = 1.5 m; "
                     "LoS + ground + first-order reflections",
    }
    (HERE / "layout.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
