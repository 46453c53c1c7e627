"""Buildings and reflecting surfaces: loaders, planar surface extraction and the Embree scene."""

from .loaders import (
    MESH_SUFFIXES,
    SUPPORTED_SUFFIXES,
    Building,
    BuildingsConfig,
    extrude_footprint,
    load_buildings,
    load_buildings_all,
)
from .scene import Scene, load_scene
from .surfaces import SurfaceIndex, SurfaceSet, extract_surfaces, plane_basis

__all__ = [
    "MESH_SUFFIXES",
    "SUPPORTED_SUFFIXES",
    "Building",
    "BuildingsConfig",
    "extrude_footprint",
    "load_buildings",
    "load_buildings_all",
    "Scene",
    "load_scene",
    "SurfaceSet",
    "SurfaceIndex",
    "extract_surfaces",
    "plane_basis",
]
