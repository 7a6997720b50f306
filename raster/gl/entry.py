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


def _raise_recorded(ctx, result, args, operation) -> None:
    """After a checked call: raise the recorded error as PyOpenGL's checker does, if it is on."""
    if ctx.checking and ctx.error_checking:
        raise GLError(ctx.take_error(), result, cArguments=args, baseOperation=operation,
                      pyArgs=args, cArgs=args)


def _refused(ctx, e: Invalid, check: bool, args, operation):
    """A call its ``impl`` rejected: GL's error recorded (and raised, if checked), its result."""
    ctx.record(e.code)
    if check:
        _raise_recorded(ctx, e.result, args, operation)
    return e.result


def gl_function(*, in_begin: bool = False, check: bool = True, name: str | None = None,
                keeps_draw_state: bool = False):
    """Make ``impl(ctx, *args)`` a GL entry point (see the module docstring).

    An ``impl`` whose parameters are all plain positional ones (most: GL's C entry points,
    which PyOpenGL calls positionally too) gets a wrapper that calls it with those
    arguments spelled out: ``impl(ctx, *args, **kwargs)`` cost about 0.2 us a call, as
    much as a glPushMatrix's work.  It takes no keywords (PyOpenGL's C entry points take
    none either); a call with another argument count (the TypeError), between glBegin
    and glEnd or without a context goes through the general wrapper.
    """
    bump = 0 if keeps_draw_state else 1

    def deco(impl):
        params = list(inspect.signature(impl).parameters.values())[1:]
        plain = all(p.kind is p.POSITIONAL_OR_KEYWORD and p.default is p.empty for p in params)
        arity = len(params) if plain else -1

        def general(*args, **kwargs):
            ctx = _context._current
            if ctx is None:
                raise NoContext(f"{public.__name__}: no raster.gl context is current")
            ctx.state_serial += bump
            if ctx.in_begin and not in_begin:
                ctx.record(GL_INVALID_OPERATION)
                result = None
            else:
                try:
                    result = impl(ctx, *args, **kwargs)
                except Invalid as e:
                    return _refused(ctx, e, check, args, public)
            if check and ctx.error:
                _raise_recorded(ctx, result, args, public)
            return result

        def positional(*args):
            ctx = _context._current
            if ctx is None or ctx.in_begin or len(args) != arity:
                return general(*args)
            ctx.state_serial += bump
            try:
                if arity == 0:
                    result = impl(ctx)
                elif arity == 3:
                    result = impl(ctx, args[0], args[1], args[2])
                elif arity == 4:
                    result = impl(ctx, args[0], args[1], args[2], args[3])
                elif arity == 1:
                    result = impl(ctx, args[0])
                elif arity == 2:
                    result = impl(ctx, args[0], args[1])
                else:
                    result = impl(ctx, *args)
            except Invalid as e:
                return _refused(ctx, e, check, args, public)
            if check and ctx.error:
                _raise_recorded(ctx, result, args, public)
            return result

        public = positional if plain else general
        functools.update_wrapper(public, impl)
        del public.__wrapped__
        public.__name__ = public.__qualname__ = name or impl.__name__
        public.__signature__ = inspect.Signature(params)
        return public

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
