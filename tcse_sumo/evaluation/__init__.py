"""Evaluation against SUMO ground truth."""

from .metrics import ErrorStats, Metrics, compute_metrics, match_estimates, write_metrics

__all__ = ["ErrorStats", "Metrics", "compute_metrics", "match_estimates", "write_metrics"]
