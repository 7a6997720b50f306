"""GL's error codes and the exceptions ``raster.gl`` raises, shaped like PyOpenGL's.

PyOpenGL checks ``glGetError`` after every GL call (not between ``glBegin``
and ``glEnd``, and not after GLU calls) and raises ``OpenGL.error.GLError``
with the code; ``raster.gl`` does the same through :class:`GLError`, with the
same attributes (``err``, ``description``, ``baseOperation``, ``pyArgs``,
``cArgs``, ``cArguments``, ``result``).
"""

from __future__ import annotations

from .constants import (
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_NO_ERROR,
    GL_OUT_OF_MEMORY,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
)

__all__ = ["Error", "GLError", "NoContext", "gluErrorString"]

# gluErrorString's text for GL's codes (what PyOpenGL puts in ``description``).
_DESCRIPTIONS = {
    GL_NO_ERROR: b"no error",
    GL_INVALID_ENUM: b"invalid enumerant",
    GL_INVALID_VALUE: b"invalid value",
    GL_INVALID_OPERATION: b"invalid operation",
    GL_STACK_OVERFLOW: b"stack overflow",
    GL_STACK_UNDERFLOW: b"stack underflow",
    GL_OUT_OF_MEMORY: b"out of memory",
}


def gluErrorString(error):
    """The text of a GL error code as bytes, as GLU gives it (None if unknown)."""
    return _DESCRIPTIONS.get(int(error))


class Error(Exception):
    """Base class of the exceptions raised by ``raster.gl`` (as ``OpenGL.error.Error``)."""


class NoContext(Error):
    """A GL call was made with no current ``raster.gl.Context``."""


class GLError(Error):
    """A GL error recorded by a call, raised after it as PyOpenGL's error checking does.

    ``err`` is the GL code (e.g. ``GL_INVALID_ENUM`` = 1280), ``description``
    its GLU text (``b'invalid enumerant'``), ``baseOperation`` the function
    called (its ``__name__`` is the GL name), ``pyArgs``/``cArgs``/
    ``cArguments`` the arguments it was given.
    """

    DISPLAY_ORDER = ("err", "description", "baseOperation", "pyArgs", "cArgs", "cArguments", "result")

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None,
                 pyArgs=None, cArgs=None, description=None):
        super().__init__(err)
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        if description is None and err is not None:
            description = gluErrorString(err)
        self.description = description

    def _operation_name(self):
        return getattr(self.baseOperation, "__name__", repr(self.baseOperation))

    def __str__(self):
        lines = []
        for prop in self.DISPLAY_ORDER:
            value = getattr(self, prop)
            if value is None:
                continue
            shown = self._operation_name() if prop == "baseOperation" else repr(value)
            lines.append(f"{prop} = {shown}")
        return "GLError(\n\t" + ",\n\t".join(lines) + "\n)"

    def __repr__(self):
        parts = [f"err={self.err}"]
        if self.description is not None:
            parts.append(f"description = {self.description!r}")
        if self.baseOperation is not None:
            parts.append(f"baseOperation = {self._operation_name()}")
        return "GLError( " + ", ".join(parts) + " )"
