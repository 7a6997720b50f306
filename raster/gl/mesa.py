"""Mesa's OSMesa as the reference renderer: the other side of every comparison.

A *scene* is a module-level (so picklable) function

    def scene(GL, GLU, width, height, *args): ...

that issues fixed-function GL calls through the two modules it is handed
(PyOpenGL's ``OpenGL.GL`` and ``OpenGL.GLU`` here, ``raster.gl`` on our side),
so one function draws the same picture on both.  Before it is called the
context is fresh (default GL state) and the viewport covers the whole window;
the scene may set its own.

Mesa reads ``GALLIUM_DRIVER`` and ``LP_NUM_THREADS`` once, when a process
makes its first context, so each (driver, threads) configuration gets a
worker process of its own ("spawn" start, the variables set before the child
imports OpenGL).  Workers are kept in a pool, reused by later calls, and shut
down at interpreter exit (or by :func:`shutdown`).  Every :func:`render` gets
a new context, so no GL state leaks from one scene into the next.

    render(scene, w, h, driver="llvmpipe", threads=2, args=())
        -> MesaImage(color (h, w, 4) uint8, depth (h, w) float32), top-down
    time_frames(scene, w, h, frames=20, warmup=3, ..., setup=None)
        -> FrameTimes, a list of seconds per frame (+ peak memory)
    available(driver="llvmpipe") -> bool;  unavailable_reason(driver) -> str
    renderer(driver, threads) -> GL_RENDERER string

Rows of both arrays run top-down (row 0 is the top of the image), as
raster's scene API returns them; the OSMesa buffer and ``glReadPixels`` are
bottom-up (GL's window origin is bottom-left), and are flipped here.  Depth
is the window depth in [0, 1] as ``glReadPixels(GL_DEPTH_COMPONENT,
GL_FLOAT)`` reports it from the 24-bit buffer (steps of 1 / (2**24 - 1)).

An exception in a scene (or a GL error PyOpenGL raises) comes back as
:class:`MesaError` in the caller, carrying the worker's traceback text.
"""

from __future__ import annotations

import atexit
import multiprocessing
import os
import shutil
import tempfile
import threading
import traceback
from typing import Any, Callable, NamedTuple

import numpy as np

__all__ = [
    "MesaError",
    "MesaImage",
    "FrameTimes",
    "render",
    "time_frames",
    "renderer",
    "available",
    "unavailable_reason",
    "shutdown",
    "DEPTH_STEP",
]

#: One step of Mesa's 24-bit depth buffer, as GL_FLOAT read-back shows it.
DEPTH_STEP = 1.0 / (2**24 - 1)

#: Seconds a worker may take to answer one request before it is declared hung.
TIMEOUT = 600.0

_DRIVERS = ("llvmpipe", "softpipe")


class MesaError(RuntimeError):
    """A scene or Mesa itself failed in the worker; the message holds its traceback."""


class MesaImage(NamedTuple):
    color: np.ndarray  # (h, w, 4) uint8, RGBA, row 0 = top
    depth: np.ndarray  # (h, w) float32 in [0, 1], row 0 = top


class FrameTimes(list):
    """Per-frame seconds (a plain list of floats) plus what the worker measured.

    ``renderer``: GL_RENDERER.  ``rss_before``: resident bytes of the worker
    before ``setup`` ran.  ``peak_rss``: the worker's peak resident bytes
    during setup and the frames (Linux VmHWM, reset just before setup via
    /proc/self/clear_refs; where that reset is refused it is the peak over the
    worker's whole life, as ``ru_maxrss``, and ``peak_is_lifetime`` is True).
    """

    renderer: str = ""
    rss_before: int = 0
    peak_rss: int = 0
    peak_is_lifetime: bool = False


# --------------------------------------------------------------------------
# The worker process: everything below until "the parent side" runs in it.


def _worker_env(driver: str, threads: int, cache_dir: str) -> dict[str, str]:
    env = {
        "PYOPENGL_PLATFORM": "osmesa",
        "GALLIUM_DRIVER": driver,
        "LP_NUM_THREADS": str(int(threads)),
    }
    # Respect a cache directory the user chose; otherwise keep Mesa out of ~/.cache.
    if not os.environ.get("MESA_SHADER_CACHE_DIR"):
        env["MESA_SHADER_CACHE_DIR"] = cache_dir
    return env


def _status_bytes(field: str) -> int:
    """A ``kB`` field of /proc/self/status (VmRSS, VmHWM) in bytes, 0 if absent."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def _reset_peak_rss() -> bool:
    """Reset VmHWM to the current RSS (Linux >= 4.0); False where refused."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


class _Context:
    """A fresh OSMesa RGBA8 + 24-bit depth context, made current on a numpy buffer."""

    def __init__(self, GL, osmesa, width: int, height: int):
        self.GL, self.osmesa = GL, osmesa
        self.width, self.height = width, height
        self.ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
        if not self.ctx:
            raise MesaError("OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, None) failed")
        # The buffer Mesa draws into; bottom-up rows (GL's window origin).
        self.buf = np.zeros((height, width, 4), np.uint8)
        if not osmesa.OSMesaMakeCurrent(self.ctx, self.buf, GL.GL_UNSIGNED_BYTE, width, height):
            osmesa.OSMesaDestroyContext(self.ctx)
            raise MesaError(f"OSMesaMakeCurrent failed for a {width}x{height} buffer")
        GL.glViewport(0, 0, width, height)

    def read(self) -> MesaImage:
        GL = self.GL
        GL.glFinish()
        depth = np.empty((self.height, self.width), np.float32)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        GL.glReadPixels(0, 0, self.width, self.height, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, depth)
        return MesaImage(np.ascontiguousarray(self.buf[::-1]), np.ascontiguousarray(depth[::-1]))

    def close(self):
        self.osmesa.OSMesaDestroyContext(self.ctx)


def _do_render(mods, scene, width, height, args):
    GL, GLU, osmesa = mods
    ctx = _Context(GL, osmesa, width, height)
    try:
        scene(GL, GLU, width, height, *args)
        return ctx.read()
    finally:
        ctx.close()


def _do_time(mods, scene, width, height, args, frames, warmup, setup):
    import time

    GL, GLU, osmesa = mods
    out = FrameTimes()
    out.rss_before = _status_bytes("VmRSS")
    out.peak_is_lifetime = not _reset_peak_rss()
    ctx = _Context(GL, osmesa, width, height)
    try:
        out.renderer = GL.glGetString(GL.GL_RENDERER).decode()
        kwargs = {}
        if setup is not None:
            kwargs["prepared"] = setup(GL, GLU, width, height, *args)
        for i in range(warmup + frames):
            t0 = time.perf_counter()
            scene(GL, GLU, width, height, *args, **kwargs)
            GL.glFinish()
            dt = time.perf_counter() - t0
            if i >= warmup:
                out.append(dt)
        out.peak_rss = _status_bytes("VmHWM")
        if not out.peak_rss:  # no /proc: fall back to the lifetime peak
            import resource

            out.peak_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
            out.peak_is_lifetime = True
    finally:
        ctx.close()
    return out


def _do_renderer(mods):
    GL, _GLU, osmesa = mods
    ctx = _Context(GL, osmesa, 1, 1)
    try:
        return GL.glGetString(GL.GL_RENDERER).decode()
    finally:
        ctx.close()


def _worker_main(conn, env):
    # The environment is also set by the parent around start(); setting it
    # again here guards against a parent that changed it in between.  Nothing
    # of OpenGL may be imported before this line.
    os.environ.update(env)
    try:
        from OpenGL import GL, GLU, osmesa

        mods = (GL, GLU, osmesa)
        import_error = None
    except BaseException:  # noqa: BLE001 - reported to the parent
        mods, import_error = None, traceback.format_exc()
    while True:
        try:
            request = conn.recv()
        except (EOFError, OSError):
            return
        op = request[0]
        if op == "stop":
            conn.send(("ok", None))
            return
        if import_error is not None:
            conn.send(("error", "importing PyOpenGL's OSMesa platform failed:\n" + import_error))
            continue
        try:
            if op == "render":
                result = _do_render(mods, *request[1:])
            elif op == "time":
                result = _do_time(mods, *request[1:])
            elif op == "renderer":
                result = _do_renderer(mods)
            else:
                raise ValueError(f"unknown request {op!r}")
            reply = ("ok", result)
        except BaseException:  # noqa: BLE001 - reported to the parent
            reply = ("error", traceback.format_exc())
        try:
            conn.send(reply)
        except Exception:  # noqa: BLE001 - e.g. an unpicklable result
            conn.send(("error", traceback.format_exc()))


# --------------------------------------------------------------------------
# The parent side: the pool of workers, one per (driver, threads).

_pool: dict[tuple[str, int], "_Worker"] = {}
_pool_lock = threading.Lock()
_env_lock = threading.Lock()
_cache_dir: str | None = None
_availability: dict[str, str] = {}  # driver -> "" (available) or the reason not


def _shared_cache_dir() -> str:
    global _cache_dir
    if _cache_dir is None:
        _cache_dir = tempfile.mkdtemp(prefix="raster-mesa-shader-cache-")
    return _cache_dir


class _Worker:
    def __init__(self, driver: str, threads: int):
        self.key = (driver, threads)
        self.lock = threading.Lock()
        env = _worker_env(driver, threads, _shared_cache_dir())
        mp = multiprocessing.get_context("spawn")
        self.conn, child_conn = mp.Pipe()
        self.process = mp.Process(
            target=_worker_main,
            args=(child_conn, env),
            name=f"mesa-{driver}-{threads}",
            daemon=True,
        )
        # The spawned interpreter inherits os.environ as it is at start(), and
        # may import the parent's __main__ (which may import OpenGL) before
        # _worker_main runs: so the variables must be in place already then.
        with _env_lock:
            saved = {k: os.environ.get(k) for k in env}
            os.environ.update(env)
            try:
                self.process.start()
            finally:
                for k, v in saved.items():
                    if v is None:
                        os.environ.pop(k, None)
                    else:
                        os.environ[k] = v
        child_conn.close()

    def call(self, *request, timeout: float = TIMEOUT):
        with self.lock:
            try:
                self.conn.send(request)
            except (BrokenPipeError, OSError) as e:
                raise MesaError(f"Mesa worker {self.key} is gone: {e}") from None
            waited = 0.0
            while not self.conn.poll(1.0):
                waited += 1.0
                if not self.process.is_alive():
                    raise MesaError(
                        f"Mesa worker {self.key} died (exit code {self.process.exitcode}) "
                        f"while handling {request[0]!r}"
                    )
                if waited >= timeout:
                    self.kill()
                    raise MesaError(f"Mesa worker {self.key} took over {timeout:.0f} s; killed")
            try:
                status, payload = self.conn.recv()
            except (EOFError, OSError) as e:
                raise MesaError(f"Mesa worker {self.key} died while answering: {e}") from None
        if status == "error":
            raise MesaError(f"in the Mesa worker ({self.key[0]}, {self.key[1]} threads):\n{payload}")
        return payload

    def alive(self) -> bool:
        return self.process.is_alive()

    def stop(self):
        if self.process.is_alive():
            try:
                with self.lock:
                    self.conn.send(("stop",))
                    if self.conn.poll(5.0):
                        self.conn.recv()
            except (OSError, EOFError):
                pass
            self.process.join(5.0)
        self.kill()

    def kill(self):
        if self.process.is_alive():
            self.process.terminate()
            self.process.join(5.0)
        self.conn.close()


def _worker(driver: str, threads: int) -> _Worker:
    if driver not in _DRIVERS:
        raise ValueError(f"driver must be one of {_DRIVERS}, got {driver!r}")
    if int(threads) != threads or threads < 0:
        raise ValueError(f"threads must be a non-negative integer, got {threads!r}")
    key = (driver, int(threads))
    with _pool_lock:
        w = _pool.get(key)
        if w is None or not w.alive():
            w = _pool[key] = _Worker(*key)
        return w


def _call(driver, threads, *request):
    w = _worker(driver, threads)
    try:
        return w.call(*request)
    except MesaError:
        # A dead worker is replaced on the next call; a scene error leaves it alive.
        if not w.alive():
            with _pool_lock:
                if _pool.get(w.key) is w:
                    del _pool[w.key]
        raise


def _check_size(width, height):
    for name, v in (("width", width), ("height", height)):
        if int(v) != v or v < 1:
            raise ValueError(f"{name} must be a positive integer, got {v!r}")
    return int(width), int(height)


def render(
    scene: Callable[..., Any],
    width: int,
    height: int,
    driver: str = "llvmpipe",
    threads: int = 2,
    args: tuple = (),
) -> MesaImage:
    """Draw ``scene(GL, GLU, width, height, *args)`` on Mesa; colour and depth, top-down.

    ``scene`` and ``args`` are pickled to the worker: the function must be
    defined at module level in an importable module.
    """
    width, height = _check_size(width, height)
    return _call(driver, threads, "render", scene, width, height, tuple(args))


def time_frames(
    scene: Callable[..., Any],
    width: int,
    height: int,
    frames: int = 20,
    warmup: int = 3,
    driver: str = "llvmpipe",
    threads: int = 2,
    args: tuple = (),
    setup: Callable[..., Any] | None = None,
) -> FrameTimes:
    """Seconds per frame of ``scene`` on Mesa, measured inside the worker.

    One context serves the whole run.  If ``setup`` is given, it runs once
    first as ``setup(GL, GLU, width, height, *args)`` (upload arrays, build
    geometry) and each frame then calls ``scene(GL, GLU, width, height, *args,
    prepared=<what setup returned>)``; without it, ``scene`` is called as in
    :func:`render`.  A frame is the scene call plus ``glFinish``; ``warmup``
    frames (shader compilation) run first and are not reported.  The result
    is a list of ``frames`` floats that also carries the worker's memory use
    (see :class:`FrameTimes`).
    """
    width, height = _check_size(width, height)
    if frames < 1 or warmup < 0:
        raise ValueError(f"need frames >= 1 and warmup >= 0, got {frames}, {warmup}")
    return _call(
        driver, threads, "time", scene, width, height, tuple(args), int(frames), int(warmup), setup
    )


def multisample_target(GL, width: int, height: int, samples: int):
    """A bound multisample framebuffer object (RGBA8, 24-bit depth) on Mesa; None on raster.gl.

    OSMesa has no multisample visual (GL_SAMPLE_BUFFERS is 0), so a scene
    multisamples on Mesa by drawing into one of these and blitting it to the
    window (``resolve_target``); raster.gl's context is made with the sample
    count instead and has no framebuffer objects.
    """
    if not hasattr(GL, "glRenderbufferStorageMultisample"):
        return None
    target = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
    color, depth = GL.glGenRenderbuffers(2)
    for rb, fmt, attachment in ((color, GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                                (depth, GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, samples, fmt, width, height)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, rb)
    return target


def resolve_target(GL, target, width: int, height: int) -> None:
    """Blit (resolve) a ``multisample_target`` into the window and bind the window again."""
    if target is None:
        return
    GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, target)
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, 0)
    GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)


def renderer(driver: str = "llvmpipe", threads: int = 2) -> str:
    """GL_RENDERER of that configuration's worker, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'."""
    return _call(driver, threads, "renderer")


def unavailable_reason(driver: str = "llvmpipe") -> str:
    """Why OSMesa with ``driver`` cannot make a context here; '' when it can."""
    if driver not in _availability:
        try:
            got = renderer(driver, 2)
            expected = "llvmpipe" if driver == "llvmpipe" else "softpipe"
            _availability[driver] = (
                "" if expected in got else f"asked for {driver}, Mesa gave {got!r}"
            )
        except MesaError as e:
            _availability[driver] = str(e)
        except Exception as e:  # noqa: BLE001 - e.g. the worker could not be spawned
            _availability[driver] = f"{type(e).__name__}: {e}"
    return _availability[driver]


def available(driver: str = "llvmpipe") -> bool:
    """Whether OSMesa (libosmesa6 + PyOpenGL) can make a ``driver`` context here."""
    return unavailable_reason(driver) == ""


def shutdown():
    """Stop every worker (also done at exit); later calls start new ones."""
    global _cache_dir
    with _pool_lock:
        workers = list(_pool.values())
        _pool.clear()
    for w in workers:
        w.stop()
    if _cache_dir is not None:
        shutil.rmtree(_cache_dir, ignore_errors=True)
        _cache_dir = None


atexit.register(shutdown)
