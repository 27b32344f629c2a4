"""Worker processes that die with their parent.

A spawned worker (a sweep's job, a multi-start's, a TaskSplit's or DesignPool's) is a separate
process: killed with SIGKILL, the parent cannot stop it, and it would finish its job, write into a
run folder nobody watches and then idle forever (~720 MB each), with multiprocessing's resource
tracker waiting on it. So each worker calls `die_with_parent(parent pid)` first (`run`, the entry of
TaskSplit's and DesignPool's workers, and the sweep pool's initializer; `import legopt` does not
import JAX, so a child gets there in a fraction of a second): on Linux the kernel kills
it when its parent dies (prctl PR_SET_PDEATHSIG), and everywhere a watchdog thread ends it when
it is re-parented (its parent id changes). The resource tracker ends by itself once the last
process holding its pipe is gone.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time

PR_SET_PDEATHSIG = 1  # linux/prctl.h


def die_with_parent(parent: int, poll_s: float = 1.0) -> None:
    """End this process when `parent` (the pid that spawned it, passed by the parent: a child that
    was re-parented before it got here, to init or a subreaper, must not take that for its parent)
    is no longer its parent."""
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):
            pass  # the watchdog below still holds
    if os.getppid() != parent:  # the parent died before the line above (this child was still importing)
        os._exit(1)

    def watch():
        while os.getppid() == parent:
            time.sleep(poll_s)
        os._exit(1)

    threading.Thread(target=watch, name="legopt-parent-watch", daemon=True).start()


def run(parent: int, conn, target: str, payload: bytes) -> None:
    """A worker process's entry: die_with_parent first, then `target` ("module:function") on the
    connection and the pickled arguments. The arguments travel pickled so that the child reaches this
    line before it imports JAX (seconds on a loaded machine): a parent killed meanwhile takes it along."""
    die_with_parent(parent)
    import importlib
    import pickle

    module, _, name = target.partition(":")
    getattr(importlib.import_module(module), name)(conn, *pickle.loads(payload))
