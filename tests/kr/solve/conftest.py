"""The solver's tests draw their random assemblies from :mod:`tests.kr.generated` (the planner's tests share them)."""

from tests.kr.generated import HOLE_DEPTH, PIN_RADIUS, Generated, assemblies, grids, plate_stacks, towers

__all__ = ["Generated", "towers", "plate_stacks", "grids", "assemblies", "PIN_RADIUS", "HOLE_DEPTH"]
