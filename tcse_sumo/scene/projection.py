"""The geo projection of a SUMO network: lon/lat (WGS84) -> the network's Cartesian frame.

A SUMO network written by netconvert carries its projection in one element near the top::

    <location netOffset="-651234.56,-5498765.43" convBoundary="..." origBoundary="..."
              projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

Network coordinates are ``proj(lon, lat) + netOffset``: this is exactly what
``sumolib.net.Net.convertLonLat2XY`` computes (the same ``pyproj.Proj(projparams=...)`` object,
float64 throughout). :meth:`NetProjection.from_net` reads only the ``<location>`` element
(streaming, stopping there), so projecting a city's buildings does not parse the whole network
the way ``sumolib.net.readNet`` does.
"""

from __future__ import annotations

import gzip
import xml.parsers.expat
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputFileError

__all__ = ["NetProjection"]


class _Found(Exception):
    """Stops the expat parser once the <location> element is read."""


@dataclass(frozen=True)
class NetProjection:
    """The projection of one SUMO network.

    Attributes
    ----------
    net : str, the ``.net.xml`` (or ``.net.xml.gz``) it was read from (for messages)
    proj_parameter : str, the PROJ string of ``<location projParameter>``; ``"!"`` (netconvert's
        "no projection") or ``""`` when the network has none
    net_offset : (2,) tuple of float [m], added to the projected coordinates
    problem : str, why the network could not be read ("" when it was); see :meth:`of_sumo`
    """

    net: str
    proj_parameter: str
    net_offset: tuple[float, float] = (0.0, 0.0)
    problem: str = ""

    @property
    def usable(self) -> bool:
        """Whether the network can project lon/lat (it has a real ``projParameter``)."""
        return not self.problem and self.proj_parameter.strip() not in ("", "!")

    @classmethod
    def of_sumo(cls, net: Path | None = None, sumocfg: Path | None = None) -> "NetProjection":
        """The projection of a scenario's network: ``net``, else the ``net-file`` of the
        ``.sumocfg`` ``sumocfg``. Never raises: a network that cannot be read gives an unusable
        projection whose :attr:`problem` says why (reported only when lon/lat inputs need it;
        the traffic stage reports a bad network itself)."""
        from ..sumofiles import sumocfg_net_file

        if net is None:
            if sumocfg is None:
                return cls(net="(no network)", proj_parameter="", problem="no network given")
            try:
                net = sumocfg_net_file(Path(sumocfg))
            except InputFileError as exc:
                return cls(net=str(sumocfg), proj_parameter="", problem=str(exc))
        try:
            return cls.from_net(net)
        except InputFileError as exc:
            return cls(net=str(net), proj_parameter="", problem=str(exc))

    def key(self) -> tuple[str, float, float]:
        """What the projected coordinates depend on (for cache keys)."""
        return (self.proj_parameter, *self.net_offset)

    @classmethod
    def from_net(cls, path: str | Path) -> "NetProjection":
        """Read the ``<location>`` element of a SUMO network.

        Raises
        ------
        InputFileError
            the file is missing, not XML, or has no ``<location>`` element (naming the file)
        """
        path = Path(path)
        if not path.is_file():
            raise InputFileError(f"{path}: network file not found (needed for its projection)")
        found: dict[str, str] = {}

        def start(name: str, attrs: dict[str, str]) -> None:
            if name == "location":
                found.update(attrs)
                raise _Found
            if name in ("edge", "junction"):  # <location> precedes them in every SUMO net
                raise _Found

        parser = xml.parsers.expat.ParserCreate()
        parser.StartElementHandler = start
        opener = gzip.open if path.name.lower().endswith(".gz") else open
        try:
            with opener(path, "rb") as fh:
                parser.ParseFile(fh)
        except _Found:
            pass
        except xml.parsers.expat.ExpatError as exc:
            raise InputFileError(f"{path}: malformed network XML: {exc}") from None
        except (OSError, EOFError) as exc:
            raise InputFileError(f"{path}: cannot read: {exc}") from None
        if not found:
            raise InputFileError(f"{path}: no <location> element: not a SUMO network, or one "
                                 "without a projection")
        try:
            offset = tuple(float(v) for v in found.get("netOffset", "0,0").split(","))
            if len(offset) != 2 or not all(np.isfinite(offset)):
                raise ValueError("expected two finite numbers")
        except ValueError as exc:
            raise InputFileError(f"{path}: <location netOffset={found.get('netOffset')!r}>: "
                                 f"{exc}") from None
        return cls(net=str(path), proj_parameter=found.get("projParameter", ""),
                   net_offset=(offset[0], offset[1]))

    def lonlat_to_xy(self, lonlat: np.ndarray) -> np.ndarray:
        """Project WGS84 longitude / latitude to network coordinates.

        Parameters
        ----------
        lonlat : (N, 2) float [deg], longitude, latitude

        Returns
        -------
        (N, 2) float64 [m], network x (east), y (north); equal to sumolib's
        ``convertLonLat2XY`` of the same network

        Raises
        ------
        InputFileError
            the network has no projection (``projParameter="!"``), or PROJ rejects it
        """
        if self.problem:
            raise InputFileError(self.problem)
        if not self.usable:
            raise InputFileError(
                f"{self.net}: the network has no geo projection (projParameter="
                f"{self.proj_parameter!r}); build it with a projection (netconvert --proj.utm, "
                "or from OSM) or convert the lon/lat inputs to network coordinates"
            )
        lonlat = np.asarray(lonlat, dtype=np.float64).reshape(-1, 2)
        x, y = self._proj()(lonlat[:, 0], lonlat[:, 1])
        out = np.column_stack([np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)])
        if not np.isfinite(out).all():
            bad = lonlat[~np.isfinite(out).all(axis=1)][0]
            raise InputFileError(f"{self.net}: cannot project lon/lat {bad.tolist()} with "
                                 f"{self.proj_parameter!r}")
        return out + np.asarray(self.net_offset, dtype=np.float64)

    def _proj(self):
        cached = self.__dict__.get("_proj_cache")
        if cached is not None:
            return cached
        try:
            import pyproj
        except ImportError as exc:  # pragma: no cover - a dependency of the package
            raise InputFileError(f"{self.net}: projecting lon/lat needs pyproj "
                                 f"(pip install pyproj): {exc}") from None
        try:
            proj = pyproj.Proj(projparams=self.proj_parameter)  # as sumolib.net.Net.getGeoProj
        except pyproj.exceptions.CRSError as exc:
            raise InputFileError(f"{self.net}: invalid projParameter "
                                 f"{self.proj_parameter!r}: {exc}") from None
        object.__setattr__(self, "_proj_cache", proj)
        return proj
