"""tcse_sumo: Team Channel-SLAM Evolution as a SUMO co-simulation."""

__version__ = "0.1.0"
