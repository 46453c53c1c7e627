"""Generators of scenario files: seeded families of layouts to develop and judge methods on."""

from .streets import StreetBuilding, StreetLayout, StreetRanges, sample_street, write_street

__all__ = ["StreetBuilding", "StreetLayout", "StreetRanges", "sample_street", "write_street"]
