"""Measurement model: traced paths and vehicle states -> noisy ToA/AoA, odometry, GNSS, truth."""

from .model import ChunkRecords, GnssConfig, MeasurementInputError, MeasurementModel, StepRecords

__all__ = ["ChunkRecords", "GnssConfig", "MeasurementInputError", "MeasurementModel", "StepRecords"]
