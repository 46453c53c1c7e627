"""Measurement model: traced paths and vehicle states -> noisy ToA/AoA, odometry, GNSS, truth."""

from .model import GnssConfig, MeasurementInputError, MeasurementModel, StepRecords

__all__ = ["GnssConfig", "MeasurementInputError", "MeasurementModel", "StepRecords"]
