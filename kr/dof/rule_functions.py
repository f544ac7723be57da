"""The vector functions the assembly rule sets call, registered for the rule engine.

Glossary: ``u``, ``v`` directions and ``p``, ``q`` points as 3-tuples; ``a`` an axis
direction; ``tol`` a :class:`~kr.geometry.tolerance.Tolerance`.

- :func:`rule_functions` -- a :class:`~rules.functions.FunctionRegistry` holding the
  generic functions of ``rules`` plus: ``cross dot neg norm unit add sub scale``
  (vector algebra), ``parallel perpendicular`` (directions, sign ignored),
  ``on_line(p, q, a)``, ``coaxial(p1, a1, p2, a2)``, ``foot(p, a)`` (the point of the
  line nearest the origin), ``closest(p, q, a)`` (the point of line (q, a) nearest p),
  ``close(x, y)`` and ``zero(x)`` (numbers within the linear tolerance).

The predicates implement exactly the definitions of :mod:`kr.geometry.tolerance` (sine of the
angle at most ``tol.angular``; distances at most ``tol.linear``), in scalar arithmetic:
rule tests run on every match, and on 3-vectors numpy's per-call cost dwarfs the
arithmetic (measured: ``parallel`` 2 us here against 70 us for ``is_parallel``).
``tests/kr/dof/test_rule_functions.py`` checks, as a law, that every predicate agrees
with its :mod:`kr.geometry.tolerance` counterpart.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.vec3 import Vec3
from kr.geometry.vec3 import cross as _cross
from kr.geometry.vec3 import dot as _dot
from kr.geometry.vec3 import norm as _norm
from kr.geometry.vec3 import sub as _sub
from rules import FunctionRegistry, generic_functions

__all__ = ["rule_functions", "Vec3"]

def rule_functions(tol: Tolerance = DEFAULT) -> FunctionRegistry:
    """The registry for assembly rule sets, with predicates under tolerance ``tol``."""
    angular = tol.angular
    linear = tol.linear

    def unit(u: Sequence[float]) -> Vec3:
        """u scaled to length 1 (a zero vector is refused)."""
        n = _norm(u)
        if n <= linear:
            raise ValueError(f"expected a non-zero vector, got {tuple(u)!r}")
        return (u[0] / n, u[1] / n, u[2] / n)

    def cross(u: Sequence[float], v: Sequence[float]) -> Vec3:
        """the cross product u x v"""
        return _cross(u, v)

    def dot(u: Sequence[float], v: Sequence[float]) -> float:
        """the dot product u . v"""
        return _dot(u, v)

    def neg(u: Sequence[float]) -> Vec3:
        """-u"""
        return (-u[0], -u[1], -u[2])

    def norm(u: Sequence[float]) -> float:
        """the length of u"""
        return _norm(u)

    def add(u: Sequence[float], v: Sequence[float]) -> Vec3:
        """u + v"""
        return (u[0] + v[0], u[1] + v[1], u[2] + v[2])

    def sub(u: Sequence[float], v: Sequence[float]) -> Vec3:
        """u - v"""
        return _sub(u, v)

    def scale(u: Sequence[float], s: float) -> Vec3:
        """s times u"""
        return (u[0] * s, u[1] * s, u[2] * s)

    # The predicates run on every match: each is written out in one function (a call per
    # norm, cross and dot cost as much as the arithmetic), with the very operations, in
    # the very order, of the composed helpers above, so that they round alike.

    def parallel(u: Sequence[float], v: Sequence[float]) -> bool:
        """are u and v parallel or anti-parallel?"""
        u0, u1, u2, v0, v1, v2 = u[0], u[1], u[2], v[0], v[1], v[2]
        nu = math.sqrt(u0 * u0 + u1 * u1 + u2 * u2)
        nv = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
        if nu == 0.0 or nv == 0.0:
            raise ValueError("direction vectors must not be zero")
        c0, c1, c2 = u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0
        return math.sqrt(c0 * c0 + c1 * c1 + c2 * c2) / (nu * nv) <= angular

    def perpendicular(u: Sequence[float], v: Sequence[float]) -> bool:
        """are u and v at right angles?"""
        u0, u1, u2, v0, v1, v2 = u[0], u[1], u[2], v[0], v[1], v[2]
        nu = math.sqrt(u0 * u0 + u1 * u1 + u2 * u2)
        nv = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
        if nu == 0.0 or nv == 0.0:
            raise ValueError("direction vectors must not be zero")
        return abs((u0 * v0 + u1 * v1 + u2 * v2) / (nu * nv)) <= angular

    def distance(p: Sequence[float], q: Sequence[float], a: Sequence[float]) -> float:
        a0, a1, a2 = a[0], a[1], a[2]
        n = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
        if n <= linear:
            raise ValueError(f"expected a non-zero vector, got {tuple(a)!r}")
        d0, d1, d2 = a0 / n, a1 / n, a2 / n
        w0, w1, w2 = p[0] - q[0], p[1] - q[1], p[2] - q[2]
        t = w0 * d0 + w1 * d1 + w2 * d2
        x, y, z = w0 - t * d0, w1 - t * d1, w2 - t * d2
        return math.sqrt(x * x + y * y + z * z)

    def on_line(p: Sequence[float], q: Sequence[float], a: Sequence[float]) -> bool:
        """is point p on the line through q along a?"""
        return distance(p, q, a) <= linear

    def coaxial(p1: Sequence[float], a1: Sequence[float], p2: Sequence[float], a2: Sequence[float]) -> bool:
        """are the lines (p1, a1) and (p2, a2) the same line?"""
        return parallel(a1, a2) and distance(p2, p1, a1) <= linear

    def closest(p: Sequence[float], q: Sequence[float], a: Sequence[float]) -> Vec3:
        """the point of the line through q along a nearest to p"""
        d = unit(a)
        t = _dot(_sub(p, q), d)
        return (q[0] + t * d[0], q[1] + t * d[1], q[2] + t * d[2])

    def foot(p: Sequence[float], a: Sequence[float]) -> Vec3:
        """the point of the line through p along a nearest to the origin"""
        return closest((0.0, 0.0, 0.0), p, a)

    def close(x: float, y: float) -> bool:
        """are the numbers x and y within the linear tolerance?"""
        return abs(x - y) <= linear

    def zero(x: float) -> bool:
        """is the number x within the linear tolerance of 0?"""
        return abs(x) <= linear

    registry = generic_functions()
    for function in (
        unit, cross, dot, neg, norm, add, sub, scale, parallel, perpendicular,
        on_line, coaxial, closest, foot, close, zero,
    ):
        registry.register(function.__name__, function)
    return registry
