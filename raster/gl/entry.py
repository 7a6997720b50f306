"""How a GL entry point runs: the current context, GL's error rules, PyOpenGL's raise.

``@gl_function()`` turns ``impl(ctx, *args)`` into the public ``glName(*args)``:

1. the current context is looked up (``NoContext`` if there is none);
2. between ``glBegin`` and ``glEnd`` a call GL does not allow there records
   ``GL_INVALID_OPERATION`` and does nothing else;
3. ``impl`` validates its arguments before it changes anything and raises
   :class:`Invalid` with GL's code to reject the call, so a rejected call
   leaves the context as it was;
4. afterwards, as PyOpenGL does by calling ``glGetError`` after each call, a
   recorded error is taken (cleared) and raised as :class:`GLError` -- except
   between ``glBegin`` and ``glEnd`` (PyOpenGL's checker is off there, so the
   error surfaces at ``glEnd``) and after GLU calls (``check=False``: PyOpenGL
   does not check them, so an error they record surfaces at the next GL call).

Every call also counts as a possible change of the state a queued draw
depends on (``ctx.state_serial`` goes up), so the context can reuse its
draw key while nothing but matrices and draws happened; entry points that
change neither the key's state nor anything it reads say so with
``keeps_draw_state=True`` (the matrix calls, whose effect the context sees
by the identity of the matrices on top; the draw calls).
"""

from __future__ import annotations

import functools
import inspect
import operator

from . import context as _context
from .constants import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .errors import GLError, NoContext

__all__ = ["Invalid", "gl_function", "enum", "lookup", "current", "raise_pending"]


class Invalid(Exception):
    """Raised inside an entry point to reject the call with GL error ``code``."""

    def __init__(self, code: int, result=None):
        super().__init__(code)
        self.code = code
        self.result = result


def current():
    ctx = _context._current
    if ctx is None:
        raise NoContext("no raster.gl context is current: use `with raster.gl.Context(w, h):`")
    return ctx


def raise_pending(ctx, operation, args, result=None):
    """Raise the recorded error as PyOpenGL's checker would after ``operation``."""
    if ctx.error and ctx.checking and ctx.error_checking:
        raise GLError(ctx.take_error(), result, cArguments=args, baseOperation=operation,
                      pyArgs=args, cArgs=args)


def gl_function(*, in_begin: bool = False, check: bool = True, name: str | None = None,
                keeps_draw_state: bool = False):
    """Make ``impl(ctx, *args)`` a GL entry point (see the module docstring)."""
    bump = not keeps_draw_state

    def deco(impl):
        def wrapper(*args, **kwargs):
            ctx = _context._current
            if ctx is None:
                raise NoContext(f"{wrapper.__name__}: no raster.gl context is current")
            if bump:
                ctx.state_serial += 1
            if ctx.in_begin and not in_begin:
                ctx.record(GL_INVALID_OPERATION)
                result = None
            else:
                try:
                    result = impl(ctx, *args, **kwargs)
                except Invalid as e:
                    ctx.record(e.code)
                    result = e.result
            if check and ctx.error and ctx.checking and ctx.error_checking:
                raise GLError(ctx.take_error(), result, cArguments=args, baseOperation=wrapper,
                              pyArgs=args, cArgs=args)
            return result

        functools.update_wrapper(wrapper, impl)
        del wrapper.__wrapped__
        wrapper.__name__ = wrapper.__qualname__ = name or impl.__name__
        params = list(inspect.signature(impl).parameters.values())[1:]
        wrapper.__signature__ = inspect.Signature(params)
        return wrapper

    return deco


def enum(value) -> int:
    """A GL enumerant argument as an int (TypeError for non-integers, as ctypes gives)."""
    return operator.index(value)


def lookup(table, value, code: int = GL_INVALID_ENUM):
    """``table[value]`` for an enumerant, or reject the call with ``code``."""
    value = enum(value)
    if value not in table:
        raise Invalid(code)
    return value


def non_negative(*values) -> None:
    for v in values:
        if v < 0:
            raise Invalid(GL_INVALID_VALUE)
