"""The cooperative particle filter (Secs. II-III): state containers and one module per role."""

from .config import CoopSlamConfig
from .coop_slam import ChannelSlam, CoopSlam, CoopSlamFilter

__all__ = ["CoopSlam", "ChannelSlam", "CoopSlamFilter", "CoopSlamConfig"]
