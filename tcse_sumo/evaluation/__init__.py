"""Evaluation against SUMO ground truth."""

from .map_metrics import gospa, map_metrics, plane_of_polygon
from .metrics import (
    ERRORS,
    ErrorStats,
    Metrics,
    common_rows,
    compute_metrics,
    path_coverage,
    match_estimates,
    read_errors,
    summary_row,
    write_errors,
    write_metrics,
)

__all__ = ["gospa", "map_metrics", "plane_of_polygon", "ErrorStats", "Metrics", "common_rows", "compute_metrics", "path_coverage", "match_estimates",
           "write_metrics", "ERRORS", "write_errors", "read_errors", "summary_row"]
