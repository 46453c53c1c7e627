"""TCSE: the cooperative filter composed with reflective mapping, its feedback and the wake-up."""

from .config import FeedbackConfig, MappingConfig, RelockConfig, TcseConfig, WakeupConfig
from .tcse import Tcse

__all__ = ["Tcse", "TcseConfig", "MappingConfig", "FeedbackConfig", "WakeupConfig", "RelockConfig"]
