"""Plain arithmetic on one 3-vector: for a single vector a tuple of floats is several times
faster than a numpy array (numpy pays its call overhead on three numbers). Batches use numpy.

- :data:`Vec3` -- a 3-vector as a tuple of floats.
- :func:`dot`, :func:`cross`, :func:`norm`, :func:`sub`, :func:`neg`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

__all__ = ["Vec3", "dot", "cross", "norm", "sub", "neg"]

Vec3 = tuple[float, float, float]


def dot(u: Sequence[float], v: Sequence[float]) -> float:
    """The scalar product."""
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def cross(u: Sequence[float], v: Sequence[float]) -> Vec3:
    """The vector product."""
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def norm(u: Sequence[float]) -> float:
    """The Euclidean length."""
    return math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])


def sub(u: Sequence[float], v: Sequence[float]) -> Vec3:
    """``u - v``."""
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


def neg(u: Sequence[float]) -> Vec3:
    """``-u``."""
    return (-u[0], -u[1], -u[2])
