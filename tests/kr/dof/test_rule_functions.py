"""Tests of kr.dof.rule_functions: vector algebra, and predicates that agree with kr.geometry.tolerance."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kr.dof.rule_functions import rule_functions
from kr.geometry.tolerance import (
    DEFAULT,
    Tolerance,
    distance_point_to_line,
    is_coaxial,
    is_parallel,
    is_perpendicular,
    is_point_on_line,
)

F = {name: function.call for name, function in rule_functions().items()}
# a loose tolerance, so that generated cases fall on both sides of each threshold
LOOSE = Tolerance(linear=1e-2, angular=1e-2)
G = {name: function.call for name, function in rule_functions(LOOSE).items()}

_coord = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
_vec = st.tuples(_coord, _coord, _coord)
_dir = _vec.filter(lambda v: math.sqrt(sum(x * x for x in v)) > 0.1)
_small = st.floats(-0.03, 0.03, allow_nan=False)


def test_registry_has_the_documented_functions() -> None:
    """The registry holds the generic functions plus the vector ones, each with a description."""
    registry = rule_functions()
    for name in ("cross", "dot", "neg", "norm", "unit", "add", "sub", "scale", "parallel", "perpendicular",
                 "on_line", "coaxial", "closest", "foot", "close", "zero", "abs", "min", "is_null"):
        assert name in registry
        assert registry[name].description
    assert registry["coaxial"].accepts(4) and not registry["coaxial"].accepts(3)


@settings(max_examples=50)
@given(_vec, _vec, st.floats(-5, 5))
def test_vector_algebra_matches_numpy(u: tuple, v: tuple, s: float) -> None:
    """cross, dot, add, sub, scale, neg and norm are the usual vector operations."""
    a, b = np.asarray(u), np.asarray(v)
    assert F["cross"](u, v) == pytest.approx(tuple(np.cross(a, b)), abs=1e-9)
    assert F["dot"](u, v) == pytest.approx(float(a @ b), abs=1e-9)
    assert F["add"](u, v) == pytest.approx(tuple(a + b))
    assert F["sub"](u, v) == pytest.approx(tuple(a - b))
    assert F["scale"](u, s) == pytest.approx(tuple(a * s))
    assert F["neg"](u) == pytest.approx(tuple(-a))
    assert F["norm"](u) == pytest.approx(float(np.linalg.norm(a)))


def test_unit_refuses_a_zero_vector() -> None:
    """unit() of a vector shorter than the linear tolerance is an error, as in kr.geometry.tolerance."""
    assert F["unit"]((0, 3, 4)) == pytest.approx((0, 0.6, 0.8))
    with pytest.raises(ValueError, match="non-zero vector"):
        F["unit"]((0, 0, 1e-9))


def _sin(u: tuple, v: tuple) -> float:
    a, b = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    return float(np.linalg.norm(np.cross(a / np.linalg.norm(a), b / np.linalg.norm(b))))


def _cos(u: tuple, v: tuple) -> float:
    a, b = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    return float(np.dot(a / np.linalg.norm(a), b / np.linalg.norm(b)))


def _clear(value: float, threshold: float) -> bool:
    """Not within rounding of the threshold (there the two computations may round apart)."""
    return abs(value - threshold) > 1e-9 * max(1.0, threshold)


@settings(max_examples=150)
@given(_dir, _small, _small, _small, st.booleans(), st.sampled_from([DEFAULT, LOOSE]))
def test_direction_predicates_agree_with_the_tolerance_policy(
    u: tuple, dx: float, dy: float, dz: float, flip: bool, tol: Tolerance
) -> None:
    """parallel and perpendicular decide exactly as kr.geometry.tolerance does (law), near parallel
    and near perpendicular directions included."""
    functions = {name: f.call for name, f in rule_functions(tol).items()}
    sign = -1.0 if flip else 1.0
    near_parallel = tuple(sign * x + d for x, d in zip(u, (dx, dy, dz), strict=True))
    helper = (1.0, 0.0, 0.0) if abs(u[0]) < 0.9 * math.sqrt(sum(x * x for x in u)) else (0.0, 1.0, 0.0)
    normal = tuple(np.cross(u, helper))
    near_perpendicular = tuple(x + d for x, d in zip(normal, (dx, dy, dz), strict=True))
    for v in (near_parallel, near_perpendicular):
        assume(math.sqrt(sum(x * x for x in v)) > 1e-3)
        assume(_clear(_sin(u, v), tol.angular) and _clear(abs(_cos(u, v)), tol.angular))
        assert functions["parallel"](u, v) == is_parallel(u, v, tol)
        assert functions["perpendicular"](u, v) == is_perpendicular(u, v, tol)


@settings(max_examples=150)
@given(_vec, _dir, st.floats(-5, 5), _small, _small, _small, st.sampled_from([DEFAULT, LOOSE]))
def test_axis_predicates_agree_with_the_tolerance_policy(
    q: tuple, a: tuple, t: float, dx: float, dy: float, dz: float, tol: Tolerance
) -> None:
    """on_line and coaxial decide exactly as kr.geometry.tolerance does (law), points near the line included."""
    functions = {name: f.call for name, f in rule_functions(tol).items()}
    d = np.asarray(a) / np.linalg.norm(a)
    p = tuple(np.asarray(q) + t * d + np.asarray((dx, dy, dz)) / 3.0)
    assume(_clear(distance_point_to_line(p, q, a), tol.linear))
    assert functions["on_line"](p, q, a) == is_point_on_line(p, q, a, tol)
    b = tuple(np.asarray(a) + np.asarray((dz, dx, dy)) / 10.0)
    assume(_clear(_sin(a, b), tol.angular))
    assert functions["coaxial"](q, a, p, b) == is_coaxial(q, a, p, b, tol)


@settings(max_examples=50)
@given(_vec, _vec, _dir)
def test_closest_and_foot_are_the_nearest_points_of_the_line(p: tuple, q: tuple, a: tuple) -> None:
    """closest(p, q, a) lies on the line and p - closest is normal to it; foot is closest to the origin."""
    c = np.asarray(F["closest"](p, q, a))
    assert distance_point_to_line(c, q, a) < 1e-9
    assert abs(float(np.dot(np.asarray(p) - c, a))) < 1e-8
    f = np.asarray(F["foot"](q, a))
    assert abs(float(np.dot(f, a))) < 1e-8
    assert distance_point_to_line(f, q, a) < 1e-9


def test_close_and_zero_use_the_linear_tolerance() -> None:
    """close and zero compare numbers within tol.linear."""
    assert F["close"](1.5, 1.5 + 0.5e-6) and not F["close"](1.5, 1.5 + 2e-6)
    assert F["zero"](-1e-7) and not F["zero"](1e-5)
    assert G["close"](1.5, 1.505) and not G["zero"](0.02)


# The predicates as first written, composed of helpers: the written-out ones must round alike,
# so that no rule run changes its answer with them (on threshold cases too).
def _norm(u: tuple) -> float:
    return math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])


def _cross(u: tuple, v: tuple) -> tuple:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _composed_distance(p: tuple, q: tuple, a: tuple) -> float:
    n = _norm(a)
    d = (a[0] / n, a[1] / n, a[2] / n)
    w = (p[0] - q[0], p[1] - q[1], p[2] - q[2])
    t = w[0] * d[0] + w[1] * d[1] + w[2] * d[2]
    return _norm((w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]))


@settings(max_examples=200)
@given(_vec, _dir, _dir, st.floats(1e-9, 1e-1), st.floats(1e-9, 1e-1))
def test_written_out_predicates_decide_as_the_composed_formulas(
    p: tuple, u: tuple, v: tuple, angular: float, linear: float
) -> None:
    """parallel, perpendicular, on_line and coaxial compute the very values of norm, cross and dot
    composed, so they decide alike even at the threshold (the threshold set to the value itself)."""
    sin = _norm(_cross(u, v)) / (_norm(u) * _norm(v))
    cos = abs((u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (_norm(u) * _norm(v)))
    distance = _composed_distance(p, (0.0, 0.0, 0.0), u)
    for tol in (Tolerance(linear=linear, angular=angular), Tolerance(linear=max(distance, 1e-12), angular=sin or 1e-12),
                Tolerance(linear=linear, angular=cos or 1e-12)):
        functions = {name: f.call for name, f in rule_functions(tol).items()}
        assert functions["parallel"](u, v) == (sin <= tol.angular)
        assert functions["perpendicular"](u, v) == (cos <= tol.angular)
        if _norm(u) <= tol.linear:  # a direction shorter than the linear tolerance has no unit vector
            with pytest.raises(ValueError, match="non-zero"):
                functions["on_line"](p, (0.0, 0.0, 0.0), u)
            continue
        assert functions["on_line"](p, (0.0, 0.0, 0.0), u) == (distance <= tol.linear)
        assert functions["coaxial"]((0.0, 0.0, 0.0), u, p, v) == (sin <= tol.angular and distance <= tol.linear)


def test_the_predicates_refuse_zero_directions() -> None:
    """A zero direction is an error, not an answer, in every predicate."""
    for name, args in (("parallel", ((0, 0, 0), (1, 0, 0))), ("perpendicular", ((1, 0, 0), (0, 0, 0))),
                       ("on_line", ((1, 2, 3), (0, 0, 0), (0, 0, 0))), ("coaxial", ((0, 0, 0), (0, 0, 0), (1, 0, 0), (1, 0, 0)))):
        with pytest.raises(ValueError, match="zero"):
            F[name](*args)
