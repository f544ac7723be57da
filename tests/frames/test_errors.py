"""Tests of frames.errors: one tree, built-in bases, plain one-line messages."""

from __future__ import annotations

import pytest

from frames import errors

ALL_ERRORS = [getattr(errors, name) for name in errors.__all__]

BUILTIN_BASES = [
    (errors.UnknownFrameError, KeyError),
    (errors.UnknownSlotError, KeyError),
    (errors.UnknownDemonError, KeyError),
    (errors.DuplicateNameError, ValueError),
    (errors.InvalidValueError, ValueError),
    (errors.AkoCycleError, ValueError),
    (errors.InheritanceOrderError, ValueError),
    (errors.RequireError, ValueError),
    (errors.DemonRecursionError, RecursionError),
    (errors.FrameInUseError, ValueError),
    (errors.ValueCountError, LookupError),
    (errors.DataError, ValueError),
]


@pytest.mark.parametrize("cls", ALL_ERRORS, ids=[cls.__name__ for cls in ALL_ERRORS])
def test_every_error_is_a_frame_error_with_a_docstring(cls: type) -> None:
    """Every class derives from FrameError and says when it is raised."""
    assert issubclass(cls, errors.FrameError)
    assert cls.__doc__ and cls.__doc__.strip()


@pytest.mark.parametrize(("cls", "base"), BUILTIN_BASES, ids=[cls.__name__ for cls, _ in BUILTIN_BASES])
def test_builtin_base(cls: type, base: type) -> None:
    """Errors with a built-in meaning can be caught as that built-in."""
    with pytest.raises(base, match="^x.y: expected 1, got 2$"):
        raise cls("x.y: expected 1, got 2")


def test_key_error_message_is_not_quoted() -> None:
    """str() of a KeyError subclass is the plain message the CLI prints."""
    assert str(errors.UnknownFrameError("expected a frame, got 'B9'")) == "expected a frame, got 'B9'"


def test_several_problems_are_one_per_line() -> None:
    """Several arguments become several lines."""
    assert str(errors.DataError("a: one", "b: two")).splitlines() == ["a: one", "b: two"]
