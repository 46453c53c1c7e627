"""Image-source ray tracing: every receiver position becomes its multipath geometry."""

from .image_source import ImageSourceTracer, RadioConfig, free_space_gain_db
from .paths import KIND_CODES, KIND_NAMES, PathTable
from .stations import (
    COVERAGE_BINS,
    StationTracers,
    coverage_shares,
    receiver_counts,
    trace_stations,
)

__all__ = [
    "ImageSourceTracer",
    "RadioConfig",
    "free_space_gain_db",
    "PathTable",
    "StationTracers",
    "COVERAGE_BINS",
    "coverage_shares",
    "receiver_counts",
    "trace_stations",
    "KIND_NAMES",
    "KIND_CODES",
]
