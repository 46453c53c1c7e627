"""Generate the reflecting buildings of the ``paper_road`` scenario (paper Section VII, Fig. 5).

Ten box buildings, five on each side of the 100 m road (y = 0, x in [0, 100]), their road-facing
facades 10-25 m from the centreline, rotated within +-25 degrees, 10-25 m high. The layout is
chosen by a seeded random search that maximises the share of vehicle positions (both lanes,
every metre) that see at least 4 paths (LoS, ground and first-order facade reflections) from
the base station at (50, 0, 8) m, subject to no two triangles of virtual transmitters being
congruent within 1 m (the "no ternary isomorphism" assumption of Sec. V-A).

    python buildings/paper_road/build.py [--candidates 400] [--seed 7]
        [--min-reflecting-positions N] [--out TAG]

writes ``paper_road.geojson`` (footprints + heights, network frame) and ``layout.json`` (the
achieved path-count distribution) next to this file; with ``--out TAG``
``paper_road_TAG.geojson`` and ``layout_TAG.json`` instead.

``--min-reflecting-positions N`` (default 0: no constraint) keeps only layouts in which every
building gives a first-order facade reflection at >= N of the sampled positions. Vehicles drive
x in [0, 100], so a facade parallel to the road reflects only around x in ~[25, 75]: without the
constraint the end buildings may never reflect. The shipped layouts:

    python buildings/paper_road/build.py --candidates 1500 --seed 7             # paper_road
    python buildings/paper_road/build.py --candidates 1500 --seed 7 \
        --min-reflecting-positions 10 --out all10                               # paper_road_all10

With the constraint the buildings are drawn one by one and a draw is drawn again when, with
the buildings placed before it, some building (it, or one it shadows) reflects at fewer than N
positions or the congruence margin of the VTs so far is under 1 m (both only get worse with
more buildings); without it the draws are exactly those of the original search.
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
MIN_MARGIN_M = 1.0


def positions() -> np.ndarray:
    """The sampled vehicle antenna positions: x = 0..100 m every 1 m on both lanes (202)."""
    xs = np.arange(0.0, 100.0 + 1e-9, 1.0)
    return np.array([[x, y, ANTENNA_Z] for y in LANES_Y for x in xs])


def sample_layout(rng: np.random.Generator, accept=None) -> list[dict]:
    """Ten buildings: footprint polygon (list of xy), height, id.

    ``accept`` (optional): called with the buildings placed so far plus a drawn one; a draw it
    rejects is drawn again (at most 50 draws per building, as for overlaps).
    Without it the draws are those of the original search (the shipped ``paper_road``)."""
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
                coords = [list(map(float, c)) for c in fp.exterior.coords]
                building = {"id": f"{name}{k + 1}", "footprint": coords, "height": float(height)}
                if accept is not None and not accept(out + [building]):
                    continue
                footprints.append(fp)
                out.append(building)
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


def trace_positions(geojson: Path):
    """The order-1 paths (LoS, ground, facade reflections) from the base station to
    :func:`positions` in the buildings of ``geojson`` (a ``PathTable``)."""
    from tcse_sumo.raytrace import ImageSourceTracer, RadioConfig
    from tcse_sumo.scene import BuildingsConfig, load_scene

    scene = load_scene(BuildingsConfig(sources=(geojson,)))
    tracer = ImageSourceTracer(scene, BS, RadioConfig(max_order=1, ground=True))
    return tracer.trace(positions())


def reflecting_positions(paths, building_ids) -> dict[str, int]:
    """Building id -> the number of receivers (rows of ``positions()``) with at least one
    first-order reflection off one of its surfaces (ids ``<building>/<k>``); 0 for a building
    that never reflects."""
    from tcse_sumo.raytrace import KIND_CODES

    first = paths.kind == KIND_CODES["reflection"]
    building = np.array([str(s).split("/", 1)[0] for s in paths.surfaces[first]], dtype=object)
    rx = paths.rx_index[first]
    return {b: int(np.unique(rx[building == b]).size) for b in building_ids}


def evaluate(layout: list[dict], tmp: Path) -> tuple[float, float, dict[int, int], dict[str, int]]:
    """(share of positions with >= 4 paths, congruence margin [m], path-count histogram,
    building id -> positions with a first-order reflection off it)."""
    tmp.write_text(json.dumps(to_geojson(layout)))
    paths = trace_positions(tmp)
    counts = np.bincount(paths.rx_index, minlength=len(positions()))
    share = float(np.mean(counts >= 4))
    vts = np.unique(np.round(paths.vt, 6), axis=0)
    margin = congruence_margin(vts)
    hist = {int(k): int(v) for k, v in zip(*np.unique(counts, return_counts=True))}
    return share, margin, hist, reflecting_positions(paths, [b["id"] for b in layout])


def acceptable(margin: float, reflecting: dict[str, int], min_reflecting: int = 0,
               min_margin: float = MIN_MARGIN_M) -> bool:
    """Whether a candidate meets the constraints: congruence margin >= ``min_margin`` and every
    building reflecting at >= ``min_reflecting`` positions."""
    return margin >= min_margin and all(n >= min_reflecting for n in reflecting.values())


def reflect_check(tmp: Path, min_reflecting: int, min_margin: float = MIN_MARGIN_M):
    """The ``accept`` of :func:`sample_layout` for ``--min-reflecting-positions``: with the
    buildings placed so far and the drawn one, every one of them reflects at >= ``min_reflecting``
    positions (shadowing included: a nearer neighbour can hide a facade) and the virtual
    transmitters so far keep the congruence margin >= ``min_margin``. Both only get worse as
    buildings are added (more VTs, more triangles; more shadowing), so a draw that fails is
    hopeless and is drawn again; :func:`evaluate` judges the whole layout at the end."""
    def accept(buildings: list[dict]) -> bool:
        tmp.write_text(json.dumps(to_geojson(buildings)))
        paths = trace_positions(tmp)
        counts = reflecting_positions(paths, [b["id"] for b in buildings])
        if any(n < min_reflecting for n in counts.values()):
            return False
        return congruence_margin(np.unique(np.round(paths.vt, 6), axis=0)) >= min_margin
    return accept


def search(candidates: int, seed: int, tmp: Path, min_reflecting: int = 0,
           log=print) -> tuple | None:
    """The best acceptable candidate of ``candidates`` seeded draws:
    ``(share, margin, hist, reflecting, layout, index)``, or None."""
    rng = np.random.default_rng(seed)
    accept = reflect_check(tmp, min_reflecting) if min_reflecting > 0 else None
    best = None
    try:
        for i in range(candidates):
            layout = sample_layout(rng, accept)
            if not layout:
                continue
            share, margin, hist, reflecting = evaluate(layout, tmp)
            if not acceptable(margin, reflecting, min_reflecting):
                continue
            if best is None or share > best[0]:
                best = (share, margin, hist, reflecting, layout, i)
                if log:
                    log(f"candidate {i}: {100 * share:.1f}% of positions with >= 4 paths, "
                        f"congruence margin {margin:.2f} m, fewest reflecting positions of a "
                        f"building {min(reflecting.values())}")
    finally:
        tmp.unlink(missing_ok=True)
    return best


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
    ap.add_argument("--min-reflecting-positions", type=int, default=0, metavar="N",
                    help="every building must give a first-order reflection at >= N of the "
                         "202 positions (default 0: no constraint)")
    ap.add_argument("--out", default="", metavar="TAG",
                    help="write paper_road_TAG.geojson and layout_TAG.json (default: "
                         "paper_road.geojson and layout.json)")
    args = ap.parse_args()
    suffix = f"_{args.out}" if args.out else ""
    best = search(args.candidates, args.seed, HERE / f"_candidate{suffix}.geojson",
                  args.min_reflecting_positions)
    if best is None:
        raise SystemExit("no valid layout found")
    share, margin, hist, reflecting, layout, index = best
    (HERE / f"paper_road{suffix}.geojson").write_text(
        json.dumps(to_geojson(layout), indent=1) + "\n")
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
    if args.min_reflecting_positions:  # (the original layout.json has neither key)
        summary["min_reflecting_positions"] = args.min_reflecting_positions
        summary["candidate_index"] = index
        summary["reflecting_positions_per_building"] = reflecting
    (HERE / f"layout{suffix}.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
