"""The installed versions are the ones CI tested: every package of requirements.lock that applies to
this platform is installed at exactly its locked version (`make` installs from the lock; `make lock`
refreshes it)."""

import importlib.metadata
import re
from pathlib import Path

from packaging.markers import Marker
from packaging.utils import canonicalize_name

LOCK = Path(__file__).parent.parent / "requirements.lock"


def locked() -> dict[str, str]:
    """name → version of the lock's requirements whose environment markers hold here."""
    out = {}
    for line in LOCK.read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9._-]+)==([^\s;\\]+)\s*(?:;\s*([^\\]+?))?\s*\\?$", line)
        if m and (m.group(3) is None or Marker(m.group(3)).evaluate()):
            out[canonicalize_name(m.group(1))] = m.group(2)
    return out


def test_installed_versions_equal_the_lock():
    want = locked()
    assert {"jax", "jaxlib", "numpy", "scipy", "mujoco", "pytest"} <= set(want)
    have = {canonicalize_name(d.metadata["Name"]): d.version for d in importlib.metadata.distributions()}
    wrong = {n: (v, have.get(n)) for n, v in want.items() if have.get(n) != v}
    assert not wrong, f"installed versions differ from requirements.lock (locked, installed): {wrong}"
